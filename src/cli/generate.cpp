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
  cmd->add_option("--uavs", args->options.uavs, "number of UAVs")
      ->transform(decimal())
      ->check(whole_number_in(1, 10000));
  cmd->add_option("--tasks", args->options.tasks, "number of lowered tasks")
      ->transform(decimal())
      ->check(whole_number_in(1, 1000000));
  cmd->add_option("--seed", args->options.seed, "random seed")->transform(decimal());
  cmd->add_option("--arrival-spread", args->options.arrival_spread,
                  "actions arrive in [0, S] seconds")
      ->check(number_in(0.0, kMaxOptionSeconds));
  cmd->add_flag("--loose-batteries", args->loose, "large batteries (fewer recharges; standard)");
  cmd->add_option("--family", args->family,
                  "standard: the paper's site; long: 420-3000 s jobs on 1200 s batteries")
      ->check(CLI::IsMember({"standard", "long"}))
      ->capture_default_str();
  cmd->add_option("--fragment-overhead", args->options.fragment_overhead,
                  "long: fragment_overhead of fragment tasks, seconds")
      ->check(number_in(0.0, kMaxOptionSeconds));
  cmd->add_option("--min-fragment", args->options.min_fragment,
                  "long: min_fragment of fragment tasks, seconds")
      ->check(number_in(0.0, kMaxOptionSeconds));
  cmd->add_option("-o,--output", args->output, "write here instead of stdout");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      io::Output out(args->output);  // opened first: a bad path fails before generating
      args->options.tight_batteries = !args->loose;
      args->options.family =
          planner::scenario_family_from_string(args->family).value_or(args->options.family);
      out.write(io::to_json(planner::generate_scenario(args->options)).dump(2) + "\n");
      out.commit();
      return int{kOk};
    });
  });
}

}  // namespace linecrew::cli
