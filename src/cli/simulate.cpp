// `linecrew simulate`: run a mission in the deterministic simulator, write its trace and
// summary. A progress line is shown on a terminal for long runs.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/io/json_reader.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "linecrew/sim/simulator.hpp"

namespace linecrew::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string events;
  bool random_faults = false;
  std::uint64_t seed = 1;
  double fault_horizon = 600.0;
  double dt = 0.1;
  double max_time = sim::SimConfig{}.max_time;
  std::string output;
  bool summary = false;
  std::string agent = "bt";
  std::string trace_level = "full";
  bool repair = false;
};

/// Steps a run may take (max_time / dt): beyond this the step counter and the clock are still
/// exact, but such a run would not end in any useful time.
constexpr double kMaxSteps = 1e9;

/// The events file (pointers into it), then the seeded random faults of --random-faults.
sim::EventTimeline read_events(const SimulateArgs& args, const model::Scenario& scenario) {
  sim::EventTimeline events;
  if (!args.events.empty()) {
    const nlohmann::json json = read_json_input(args.events);
    try {
      events = sim::events_from_json(json, scenario);
    } catch (const io::InputError& e) {
      throw FileInputError{args.events, e};
    }
  }
  if (args.random_faults) {
    sim::FaultOptions faults;
    faults.seed = args.seed;
    faults.horizon = args.fault_horizon;
    const sim::EventTimeline generated = sim::generate_faults(scenario, faults);
    events.events.insert(events.events.end(), generated.events.begin(), generated.events.end());
    try {
      sim::check_event_references(scenario, events);
    } catch (const io::InputError& e) {
      throw std::invalid_argument(
          "--random-faults: a generated event clashes with the events "
          "file or the scenario: " +
          std::string(e.what()));
    }
    events.sort();
  }
  return events;
}

sim::SimConfig sim_config(const SimulateArgs& args) {
  if (args.max_time / args.dt > kMaxSteps) {
    throw std::invalid_argument("--max-time / --dt: " + io::format_number(args.max_time) +
                                " s in steps of " + io::format_number(args.dt) + " s is " +
                                io::format_number(std::ceil(args.max_time / args.dt)) +
                                " steps (at most " + io::format_bound(kMaxSteps) + ")");
  }
  sim::SimConfig config;
  config.seed = args.seed;
  config.dt = args.dt;
  config.max_time = args.max_time;
  config.agent = sim::parse_agent_kind(args.agent).value_or(sim::AgentKind::behavior_tree);
  config.control_period = std::max(config.control_period, args.dt);
  config.trace_level = sim::parse_trace_level(args.trace_level).value_or(sim::TraceLevel::full);
  config.mission.repair = args.repair;
  return config;
}

int exit_code_of(const sim::Summary& summary) {
  // As `plan`: work that was asked for and not done (failed, unassignable, cut by the time
  // limit) is a "no". Cancelled work was withdrawn by the operator.
  const bool all_done =
      summary.tasks_failed == 0 && summary.tasks_unassignable == 0 && !summary.timed_out;
  return all_done ? int{kOk} : int{kInfeasible};
}

int run_simulate(const SimulateArgs& args) {
  sim::SimConfig config = sim_config(args);
  const model::Scenario scenario = read_scenario_file(args.scenario);
  config.mission.scenario_checked = true;  // the loader just checked it
  const sim::EventTimeline events = read_events(args, scenario);
  // Outputs are opened before the run, so a bad -o fails at once.
  std::optional<io::Output> trace_file;
  std::unique_ptr<sim::StreamTraceSink> sink;
  if (!args.output.empty()) {
    trace_file.emplace(args.output);
    sink = std::make_unique<sim::StreamTraceSink>(trace_file->stream());
  }
  io::Output out("-");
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
  if (trace_file) trace_file->commit();
  out.write(args.summary ? sim::to_json(summary).dump(2) + "\n" : sim::format_summary(summary));
  out.commit();
  return exit_code_of(summary);
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run a mission (planner + agents) in the simulator; exit 1 when some task failed, was "
      "unassignable or was cut by --max-time");
  cmd->add_option("scenario", args->scenario, "scenario JSON")->required();
  cmd->add_option("--events", args->events, "event timeline JSON (schemas/events.schema.json)");
  CLI::Option* faults = cmd->add_flag(
      "--random-faults", args->random_faults,
      "add a seeded random fault timeline (sim::generate_faults: a battery drop, a short and a "
      "long drop-out, a task failure, a new inspect action) to --events");
  cmd->add_option("--seed", args->seed, "seed of --random-faults (same seed, same faults)")
      ->transform(decimal())
      ->needs(faults)
      ->capture_default_str();
  cmd->add_option("--fault-horizon", args->fault_horizon,
                  "--random-faults happen in the first S seconds of the mission")
      ->needs(faults)
      ->check(number_in(2.0, kMaxOptionSeconds))
      ->capture_default_str();
  cmd->add_option("--dt", args->dt, "world step, seconds")
      ->check(number_in(0.001, 10.0))
      ->capture_default_str();
  cmd->add_option("--max-time", args->max_time,
                  "mission clock limit, seconds after the scenario start; open work is then "
                  "reported failed and the summary says timed out")
      ->check(number_in(1.0, kMaxOptionSeconds))
      ->capture_default_str();
  cmd->add_option("--agent", args->agent,
                  "on-board agent: bt (behavior-tree Agent Behavior Manager) or follower "
                  "(minimal plan follower)")
      ->check(CLI::IsMember({"bt", "follower"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "write the JSON-lines trace here");
  cmd->add_option("--trace-level", args->trace_level,
                  "full (every record, beacon and periodic state line) or compact (no beacon "
                  "lines; a UAV's state line when it changes); docs/sim.md, \"Trace\"")
      ->check(CLI::IsMember({"full", "compact"}))
      ->capture_default_str();
  cmd->add_flag("--summary", args->summary, "print the summary as JSON on stdout");
  cmd->add_flag("--repair", args->repair,
                "replans after finished tasks, new actions or one lost UAV keep the plan in force "
                "(re-timed, new work inserted) and fall back to a full replan only when it no "
                "longer fits: much faster for big fleets (docs/mission.md, \"The triggers\")");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] { return run_simulate(*args); });
  });
}

}  // namespace linecrew::cli
