// `linecrew generate`: a seeded random scenario (mixed capabilities, coalition and relay
// tasks, tight batteries) for tests and benchmarks.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"

namespace linecrew::cli {

void add_generate_command(CLI::App& app, int& exit_code) {
  struct Args {
    planner::GeneratorOptions options;
    bool loose = false;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a random scenario (same seed, same file)");
  cmd->add_option("--uavs", args->options.uavs, "number of UAVs")->check(positive());
  cmd->add_option("--tasks", args->options.tasks, "number of lowered tasks")->check(positive());
  cmd->add_option("--seed", args->options.seed, "random seed");
  cmd->add_option("--arrival-spread", args->options.arrival_spread,
                  "actions arrive in [0, S] seconds");
  cmd->add_flag("--loose-batteries", args->loose, "large batteries (fewer recharges)");
  cmd->add_option("-o,--output", args->output, "write here instead of stdout");
  cmd->callback([args, &exit_code] {
    args->options.tight_batteries = !args->loose;
    const nlohmann::json json = io::to_json(planner::generate_scenario(args->options));
    if (args->output.empty()) {
      std::cout << json.dump(2) << "\n";
    } else {
      io::write_json_file(args->output, json);
    }
    exit_code = kOk;
  });
}

}  // namespace linecrew::cli
