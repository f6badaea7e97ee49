// `linecrew generate`: a seeded random scenario for tests and benchmarks — the standard family
// (mixed capabilities, coalition and relay tasks, tight batteries) or `--family long` (jobs of
// 0.35 to 2.5 batteries).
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
    std::string family = "standard";
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a random scenario (same seed, same file)");
  cmd->add_option("--uavs", args->options.uavs, "number of UAVs")->check(positive());
  cmd->add_option("--tasks", args->options.tasks, "number of lowered tasks")->check(positive());
  cmd->add_option("--seed", args->options.seed, "random seed");
  cmd->add_option("--arrival-spread", args->options.arrival_spread,
                  "actions arrive in [0, S] seconds");
  cmd->add_flag("--loose-batteries", args->loose, "large batteries (fewer recharges; standard)");
  cmd->add_option("--family", args->family,
                  "standard: the paper's site; long: 420-3000 s jobs on 1200 s batteries")
      ->check(CLI::IsMember({"standard", "long"}))
      ->capture_default_str();
  cmd->add_option("--fragment-overhead", args->options.fragment_overhead,
                  "long: fragment_overhead of fragment tasks, seconds")
      ->check(non_negative());
  cmd->add_option("--min-fragment", args->options.min_fragment,
                  "long: min_fragment of fragment tasks, seconds")
      ->check(non_negative());
  cmd->add_option("-o,--output", args->output, "write here instead of stdout");
  cmd->callback([args, &exit_code] {
    args->options.tight_batteries = !args->loose;
    args->options.family =
        planner::scenario_family_from_string(args->family).value_or(args->options.family);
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
