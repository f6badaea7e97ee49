// `linecrew simulate`: run a mission in the deterministic simulator, write its trace and
// summary. A progress line is shown on a terminal for long runs.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/simulator.hpp"

namespace linecrew::cli {

void add_simulate_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string scenario;
    std::string events;
    std::uint64_t seed = 1;
    double dt = 0.1;
    std::string output;
    bool summary = false;
    std::string agent = "bt";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "Run a mission (planner + agents) in the simulator");
  cmd->add_option("scenario", args->scenario, "scenario JSON")->required();
  cmd->add_option("--events", args->events, "event timeline JSON (schemas/events.schema.json)");
  cmd->add_option("--seed", args->seed, "seed of the simulator's randomness");
  cmd->add_option("--dt", args->dt, "world step, seconds")->check(positive());
  cmd->add_option("--agent", args->agent,
                  "on-board agent: bt (behavior-tree Agent Behavior Manager) or follower "
                  "(minimal plan follower)")
      ->check(CLI::IsMember({"bt", "follower"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "write the JSON-lines trace here");
  cmd->add_flag("--summary", args->summary, "print the summary as JSON on stdout");
  cmd->callback([args, &exit_code] {
    model::Scenario scenario;
    sim::EventTimeline events;
    try {
      scenario = read_scenario_file(args->scenario);
    } catch (const FileInputError& e) {
      print_input_error(std::cerr, e);
      exit_code = kBadInput;
      return;
    }
    if (!args->events.empty()) {
      try {
        events = sim::load_events(args->events, scenario);
      } catch (const io::InputError& e) {
        print_input_error(std::cerr, FileInputError{args->events, e});
        exit_code = kBadInput;
        return;
      }
    }
    sim::SimConfig config;
    config.seed = args->seed;
    config.dt = args->dt;
    config.agent = sim::parse_agent_kind(args->agent).value_or(sim::AgentKind::behavior_tree);
    config.control_period = std::max(config.control_period, args->dt);
    std::ofstream trace_file;
    std::unique_ptr<sim::StreamTraceSink> sink;
    if (!args->output.empty()) {
      trace_file.open(args->output, std::ios::binary);
      if (!trace_file) {
        std::cerr << "error: cannot write " << args->output << "\n";
        exit_code = kBadInput;
        return;
      }
      sink = std::make_unique<sim::StreamTraceSink>(trace_file);
    }
    try {
      sim::Simulator simulator(scenario, events, config, nullptr, sink.get());
      const bool tty = isatty(fileno(stderr)) != 0;
      if (tty) {
        simulator.on_progress([](double now, double max_time) {
          std::fprintf(stderr, "\rsimulated %.0f s (limit %.0f s)", now, max_time);
          std::fflush(stderr);
        });
      }
      const sim::Summary& summary = simulator.run();
      if (tty) std::fprintf(stderr, "\r\033[K");
      if (args->summary) {
        std::cout << sim::to_json(summary).dump(2) << "\n";
      } else {
        std::cout << sim::format_summary(summary);
      }
      exit_code = summary.tasks_failed > 0 || summary.timed_out ? kInfeasible : kOk;
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: " << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace linecrew::cli
