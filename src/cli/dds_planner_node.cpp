// `linecrew planner-node SCENARIO`: mission control and the planner over Cyclone DDS. Waits for
// the agents, plans, prints replans and task fates as they happen, and at the end writes the
// same summary as `linecrew simulate` (and, with -o, a JSON-lines trace of mission control's
// records). A planner started among agents that already fly (a restart) rebuilds the fleet
// state from their beacons and the outcomes their writers replay.
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "dds_common.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/mission_clock.hpp"
#include "linecrew/dds/planner_node.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/output.hpp"
#include "linecrew/sim/sim_config.hpp"
#include "linecrew/sim/trace.hpp"
#include "linecrew/sim/trace_records.hpp"

namespace linecrew::cli {
namespace {

struct PlannerArgs {
  std::string scenario;
  NodeOptions node;
  std::string trace;
  std::string summary_file;
  bool summary_json = false;
  double watchdog = 5.0;
  double heartbeat = 0.25;
  double wait_agents = 10.0;
  double max_time = 4.0 * 3600.0;
  bool exit_when_done = false;
  bool quiet = false;
  bool repair = false;
};

/// One line per replan, task fate, watchdog change, battery fault and refusal.
void print_record(const mission::MissionRecord& record) {
  std::visit(
      [](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, mission::PlanMade>) {
          std::string triggers;
          for (const auto t : r.replan.triggers)
            triggers += " " + std::string(mission::to_string(t));
          std::printf("t=%.1f plan v%" PRIu64 ":%s (%zu steps, %zu unassignable)\n", r.replan.time,
                      r.replan.version, triggers.c_str(), r.steps, r.replan.unassignable);
        } else if constexpr (std::is_same_v<T, mission::TaskClosed>) {
          std::printf("t=%.1f task %s %s%s%s\n", r.time, r.task.c_str(),
                      std::string(mission::to_string(r.fate)).c_str(), r.reason.empty() ? "" : ": ",
                      r.reason.c_str());
        } else if constexpr (std::is_same_v<T, mission::UavWatch>) {
          std::printf("t=%.1f %s %s\n", r.time, r.uav.c_str(),
                      std::string(mission::to_string(r.change)).c_str());
        } else if constexpr (std::is_same_v<T, mission::BatteryFault>) {
          std::printf("t=%.1f %s battery fault (charge %.1f, planned %.1f)\n", r.time,
                      r.uav.c_str(), r.charge, r.planned);
        } else if constexpr (std::is_same_v<T, mission::RequestRefused>) {
          std::printf("t=%.1f refused %s %s: %s\n", r.time, r.what.c_str(), r.target.c_str(),
                      r.reason.c_str());
        }
      },
      record);
}

/// Before the first plan: listen until every UAV has been heard (or the wait is over). Agents
/// that already hold a plan mean this planner restarts a running mission.
struct Startup {
  dds::Inbox heard;
  bool restart = false;
  double mission_time = 0.0;  // the agents' clock, on a restart
};

Startup listen_for_agents(dds::Transport& transport, const model::Scenario& scenario,
                          double wait_seconds, bool quiet) {
  Startup s;
  s.mission_time = scenario.start_time;
  std::set<std::string> heard;
  if (!quiet) std::printf("planner: waiting for %zu agents\n", scenario.uavs.size());
  const double until = wall_seconds() + wait_seconds;
  while (!stop_requested() && heard.size() < scenario.uavs.size() && wall_seconds() < until) {
    transport.wait(std::chrono::milliseconds(20));
    transport.poll(s.heard);
    for (const auto& b : s.heard.beacons) heard.insert(b.uav);
  }
  transport.wait(std::chrono::milliseconds(200));  // replayed outcomes follow discovery closely
  transport.poll(s.heard);
  for (const auto& b : s.heard.beacons) {
    s.restart = s.restart || b.plan_version > 0;
    s.mission_time = std::max(s.mission_time, b.time);
  }
  s.restart = s.restart || !s.heard.outcomes.empty();
  if (!quiet)
    std::printf("planner: %zu of %zu agents heard%s\n", heard.size(), scenario.uavs.size(),
                s.restart ? "; they fly a plan already: resuming the mission" : "");
  return s;
}

dds::PlannerNodeConfig node_config(const PlannerArgs& a, bool restart) {
  const sim::SimConfig world;  // the agents' settings (beacon period, pause_after, control)
  dds::PlannerNodeConfig c;
  c.mission.watchdog_timeout = a.watchdog;
  c.mission.watchdog_period = world.beacon_period;
  c.mission.unconfirmed_window = world.pause_after + world.beacon_period + world.control_period;
  // A restart waits for reports from every UAV before planning, as mission control's start-up.
  c.mission.startup_wait = restart ? 2.0 * world.beacon_period : 0.0;
  c.mission.scenario_checked = true;  // read_scenario_file loaded it through the loader
  c.mission.repair = a.repair;
  // Plans keep one agent control tick above every reserve, as in the simulator.
  c.mission.planner_options.control_period = world.control_period;
  c.heartbeat_period = a.heartbeat;
  c.status_period = world.beacon_period;
  return c;
}

void write_outputs(const PlannerArgs& a, const mission::Summary& summary) {
  const std::string text =
      a.summary_json ? mission::to_json(summary).dump(2) + "\n" : mission::format_summary(summary);
  std::fflush(stdout);
  io::write_output(a.summary_file.empty() ? "-" : a.summary_file, text);
}

int run_planner_node(const PlannerArgs& a) {
  const model::Scenario scenario = read_scenario_file(a.scenario);
  // Outputs open before any work: a bad path fails now, not after the mission.
  std::unique_ptr<io::Output> trace_file;
  if (!a.trace.empty()) trace_file = std::make_unique<io::Output>(a.trace);
  std::ostream* trace = trace_file ? &trace_file->stream() : nullptr;
  if (!a.summary_file.empty()) io::Output(a.summary_file);  // checked, nothing written yet
  install_stop_signals();
  dds::CycloneTransport transport(dds::Endpoints::planner(), {a.node.domain, ""});
  const Startup startup = listen_for_agents(transport, scenario, a.wait_agents, a.quiet);
  dds::PlannerNode node(scenario, node_config(a, startup.restart), transport);
  dds::MissionClock clock(scenario.start_time, a.node.time_scale);
  clock.sync(startup.mission_time, wall_seconds());
  const double control_period = sim::SimConfig{}.control_period;
  double now = clock.now(wall_seconds());
  node.receive(startup.heard, now);
  dds::Inbox inbox;
  double next_tick = now;
  bool timed_out = false;
  while (!stop_requested()) {
    now = clock.now(wall_seconds());
    inbox.clear();
    transport.poll(inbox);
    node.receive(inbox, now);
    if (now + 1e-9 >= next_tick) {
      node.step(now);
      next_tick = std::max(next_tick + control_period, now);
    }
    for (const auto& record : node.take_records()) {
      if (!a.quiet) print_record(record);
      if (trace) *trace << sim::trace_line(record) << '\n';
    }
    std::fflush(stdout);
    if (a.exit_when_done && node.control().has_plan() && !node.control().work_left()) break;
    if (now >= scenario.start_time + a.max_time) {
      timed_out = node.control().work_left();
      break;
    }
    const double sleep = clock.wall_at(next_tick, wall_seconds()) - wall_seconds();
    if (sleep > 0) transport.wait(std::chrono::nanoseconds(static_cast<std::int64_t>(sleep * 1e9)));
  }
  node.step(now);  // the last status and records
  for (const auto& record : node.take_records())
    if (trace) *trace << sim::trace_line(record) << '\n';
  mission::Summary summary = node.control().summary(now);
  summary.messages = node.messages();
  summary.timed_out = timed_out;
  if (trace) {
    *trace << std::move(sim::TraceLine(now, "end").raw("summary", mission::to_json(summary).dump()))
                  .finish()
           << '\n';
    trace_file->commit();
  }
  if (!a.quiet)
    std::printf("planner: %" PRIu64 " duplicate outcomes and %" PRIu64
                " duplicate crew requests ignored\n",
                node.duplicate_outcomes(), node.duplicate_requests());
  write_outputs(a, summary);
  return summary.tasks_failed > 0 || summary.timed_out ? kInfeasible : kOk;
}

}  // namespace

void add_planner_node_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlannerArgs>();
  CLI::App* cmd =
      app.add_subcommand("planner-node", "Mission control and the planner over Cyclone DDS");
  cmd->add_option("scenario", args->scenario, "scenario JSON")->required();
  add_node_options(*cmd, args->node);
  cmd->add_option("-o,--output", args->trace, "write a JSON-lines trace of the mission here");
  cmd->add_option("--summary-file", args->summary_file,
                  "write the summary here instead of standard output");
  cmd->add_flag("--summary", args->summary_json, "print the summary as JSON on stdout");
  cmd->add_option("--watchdog", args->watchdog,
                  "beacon silence (mission s) after which a UAV is lost")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--heartbeat", args->heartbeat,
                  "mission seconds between planner beacons (best-effort; the agents' watchdog "
                  "and clock follow them)")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--wait-agents", args->wait_agents,
                  "wall seconds to wait for every agent before the first plan")
      ->check(non_negative())
      ->capture_default_str();
  cmd->add_option("--max-time", args->max_time, "stop this many mission seconds after the start")
      ->check(positive());
  cmd->add_flag("--exit-when-done", args->exit_when_done,
                "stop once no work is left (else run until SIGINT / SIGTERM)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress lines");
  cmd->add_flag("--repair", args->repair,
                "replans after finished tasks, new actions or one lost UAV keep the plan in force "
                "and fall back to a full replan only when it no longer fits, as `simulate "
                "--repair` (docs/mission.md, \"The triggers\")");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      try {
        return run_planner_node(*args);
      } catch (const dds::TransportError& e) {
        std::cerr << "error: DDS: " << e.what() << " (check CYCLONEDDS_URI and --domain)\n";
        return static_cast<int>(kBadInput);
      }
    });
  });
}

}  // namespace linecrew::cli
