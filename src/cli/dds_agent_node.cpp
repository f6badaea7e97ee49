// `linecrew agent-node SCENARIO --uav ID`: one UAV's Agent Behavior Manager (the installed
// mission tree) flying the simulator's kinematics and battery in real time (× --time-scale),
// talking to the planner node over Cyclone DDS. World faults (battery drops, failures, link
// drop-outs...) come as JSON lines on standard input with --faults-stdin (the launcher).
#include <poll.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "dds_common.hpp"
#include "linecrew/dds/agent_node.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/link_gate.hpp"
#include "linecrew/dds/mission_clock.hpp"
#include "linecrew/dds/simulated_uav.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"

namespace linecrew::cli {
namespace {

struct AgentArgs {
  std::string scenario;
  std::string uav;
  NodeOptions node;
  std::string state;
  bool faults_stdin = false;
  bool quiet = false;
};

/// Complete lines from standard input without blocking; false once it is closed.
class LineReader {
 public:
  bool read(std::vector<std::string>& lines) {
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    while (::poll(&fd, 1, 0) > 0 && (fd.revents & (POLLIN | POLLHUP))) {
      char chunk[4096];
      const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
    for (std::size_t nl; (nl = buffer_.find('\n')) != std::string::npos; buffer_.erase(0, nl + 1))
      if (nl > 0) lines.push_back(buffer_.substr(0, nl));
    return true;
  }

 private:
  std::string buffer_;
};

// The UAV's own memory, kept across restarts of its software: where it is in its plan and
// its body (the simulated UAV does not restart with the process). Written atomically.
struct OnBoard {
  std::string path;
  std::string uav;

  void load(dds::AgentNode& node, dds::SimulatedUav& body) const {
    if (path.empty() || !std::filesystem::exists(path)) return;
    try {
      const nlohmann::json json = io::read_json_file(path);
      const io::JsonCursor c(json);
      c.expect_object();
      if (c.at("uav").as_id() != uav) c.at("uav").fail("the state of another UAV");
      node.resume_from({c.at("plan_version").unsigned_integer(),
                        static_cast<std::size_t>(c.at("next_step").integer(0, 1 << 30))});
      body.restore_state(c.at("body").value());
    } catch (const io::InputError& e) {
      throw FileInputError{path, e};
    }
  }
  void save(const dds::AgentNode& node, const dds::SimulatedUav& body) const {
    const dds::ResumePoint p = node.progress();
    io::write_json_file(path, {{"uav", uav},
                               {"plan_version", p.plan_version},
                               {"next_step", p.next_step},
                               {"body", body.state_json()}});
  }
};

/// What the node says on standard output as the mission goes.
class AgentLog {
 public:
  AgentLog(std::string uav, bool quiet) : uav_(std::move(uav)), quiet_(quiet) {}
  void after_step(dds::AgentNode& node, double now) {
    if (quiet_) return;
    const auto& manager = node.agent().manager();
    if (manager.plan_version() != version_) {
      version_ = manager.plan_version();
      std::printf("t=%.1f %s: queue v%" PRIu64 " (%zu steps)\n", now, uav_.c_str(), version_,
                  manager.queue().steps.size());
    }
    for (const auto& o : node.last_outcomes())
      std::printf("t=%.1f %s: v%" PRIu64 " step %d %s %s %s%s%s\n", now, uav_.c_str(),
                  o.plan_version, o.step_index, std::string(model::to_string(o.step_kind)).c_str(),
                  o.task.c_str(), std::string(agent::to_string(o.outcome)).c_str(),
                  o.reason.empty() ? "" : ": ", o.reason.c_str());
    if (manager.awaiting_plan() != awaiting_) {
      awaiting_ = manager.awaiting_plan();
      if (awaiting_)
        std::printf("t=%.1f %s: planner heard again: awaiting a plan\n", now, uav_.c_str());
    }
    if (manager.emergency() != emergency_) {
      emergency_ = manager.emergency();
      std::printf("t=%.1f %s: %s\n", now, uav_.c_str(),
                  emergency_ ? "emergency protocol" : "emergency over, new plan");
    }
    std::fflush(stdout);
  }

 private:
  std::string uav_;
  bool quiet_;
  std::uint64_t version_ = 0;
  bool emergency_ = false;
  bool awaiting_ = false;
};

void apply_fault(const std::string& line, dds::SimulatedUav& uav, dds::LinkGate& link) {
  try {
    const dds::WorldFault fault = dds::world_fault_from_json(io::parse_json_text(line));
    if (const auto* cut = std::get_if<sim::CommDropout>(&fault)) {
      link.cut_until(cut->until);
    } else {
      uav.apply(fault);
      if (std::holds_alternative<sim::UavFailure>(fault) || uav.body().depleted)
        link.cut_until(std::numeric_limits<double>::infinity());  // it never talks again
    }
  } catch (const io::InputError& e) {
    std::cerr << "error: fault on standard input: " << e.what() << '\n';
  }
}

int run_agent_node(const AgentArgs& a) {
  const model::Scenario scenario = read_scenario_file(a.scenario);
  const sim::SimConfig world;  // the simulator's agent and world settings
  const agent::AgentConfig config = dds::agent_node_config(scenario, a.uav, world);
  dds::SimulatedUav uav(scenario, a.uav, world.mission.planner_options.battery_model(),
                        world.arrival_tolerance, world.dt);
  dds::CycloneTransport transport(dds::Endpoints::agent(a.uav), {a.node.domain, ""});
  dds::LinkGate link(transport);
  dds::AgentNode node(config, uav.controller(), link);
  node.set_beacon_completion([&](agent::Beacon& b) { b.drain_factor = uav.body().drain_factor; });
  const OnBoard memory{a.state, a.uav};
  memory.load(node, uav);
  if (!uav.body().alive) link.cut_until(std::numeric_limits<double>::infinity());
  dds::ResumePoint saved = node.progress();
  double next_save = 0.0;
  dds::MissionClock clock(scenario.start_time, a.node.time_scale);
  AgentLog log(a.uav, a.quiet);
  LineReader faults;
  dds::Inbox inbox;
  double next_tick = scenario.start_time, next_idle_beacon = 0.0;
  install_stop_signals();
  while (!stop_requested()) {
    const double wall = wall_seconds();
    inbox.clear();
    link.poll(inbox);
    for (const auto& pb : inbox.planner_beacons) clock.sync(pb.time, wall);
    for (const auto& text : inbox.rejected) std::cerr << "warning: " << text << '\n';
    std::vector<std::string> lines;
    if (a.faults_stdin && !faults.read(lines)) break;  // the launcher is gone
    for (const auto& line : lines) apply_fault(line, uav, link);
    node.receive(inbox);
    if (!clock.running()) {  // not heard the planner yet: say we are here, do nothing else
      if (wall >= next_idle_beacon) {
        node.send_beacon(clock.now(wall));
        next_idle_beacon = wall + config.beacon_period / a.node.time_scale;
      }
      link.wait(std::chrono::milliseconds(10));
      continue;
    }
    const double now = clock.now(wall);
    if (now + 1e-9 >= next_tick) {
      link.update(now);
      uav.advance_to(now);
      node.step(now);
      log.after_step(node, now);
      if (!a.state.empty() && (node.progress() != saved || wall >= next_save)) {
        memory.save(node, uav);  // at every step done, and a few times a second
        saved = node.progress();
        next_save = wall + 0.25;
      }
      next_tick = std::max(next_tick + world.control_period, now);
    }
    const double sleep = clock.wall_at(next_tick, wall) - wall_seconds();
    if (sleep > 0) link.wait(std::chrono::nanoseconds(static_cast<std::int64_t>(sleep * 1e9)));
  }
  // What the simulated UAV measured: mission control does not hear it, so it is said here.
  const sim::UavBody& b = uav.body();
  std::printf("%s: energy %g, distance %g m, waiting %g s, min charge %g%s\n", a.uav.c_str(),
              b.energy_used, b.distance, b.hover_wait + b.landed_wait, b.min_charge,
              b.alive ? "" : (b.depleted ? ", depleted" : ", failed"));
  return kOk;
}

}  // namespace

void add_agent_node_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AgentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "agent-node",
      "One UAV's Agent Behavior Manager over Cyclone DDS, flying simulated in real time");
  cmd->add_option("scenario", args->scenario, "scenario JSON")->required();
  cmd->add_option("--uav", args->uav, "the UAV this node is (its id in the scenario)")->required();
  add_node_options(*cmd, args->node);
  cmd->add_option("--state", args->state,
                  "the UAV's memory across restarts (JSON: steps done, its body); a restarted "
                  "node resumes from it");
  cmd->add_flag("--faults-stdin", args->faults_stdin,
                "read world faults as JSON lines on standard input; stop when it closes");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress lines");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      try {
        return run_agent_node(*args);
      } catch (const dds::TransportError& e) {
        std::cerr << "error: DDS: " << e.what() << " (check CYCLONEDDS_URI and --domain)\n";
        return static_cast<int>(kBadInput);
      }
    });
  });
}

}  // namespace linecrew::cli
