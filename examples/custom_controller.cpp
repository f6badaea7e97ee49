// Plugging your own low-level controller into the Agent Behavior Manager.
//
// The agent never talks to an autopilot directly: it issues one Command at a time through
// the agent::Controller interface (start / poll / cancel / sensors) and never blocks. Here
// the "autopilot" teleports and prints what it is asked to do; a real one (MAVLink, ROS,
// the simulator) implements the same four functions.
//
// The program runs a 3-step queue (inspect a waypoint, monitor a worker, recharge) to
// completion and prints the outcomes the agent reports back to the planner.
#include <cstdio>
#include <optional>
#include <string>

#include "linecrew/agent/agent.hpp"

namespace {

using linecrew::agent::Command;
using linecrew::agent::CommandKind;
using linecrew::agent::CommandState;
using linecrew::agent::CommandStatus;
using linecrew::model::Vec3;

/// Finishes every command on the next poll, except monitor and hold, which run until the
/// agent cancels them (the agent decides when a monitoring fragment is over).
class TeleportingController final : public linecrew::agent::Controller {
 public:
  void start(const Command& command) override {
    std::printf("  controller: start %-15s target (%.0f, %.0f, %.0f) %s%s\n",
                std::string(to_string(command.kind)).c_str(), command.target.x(),
                command.target.y(), command.target.z(), command.worker.c_str(),
                command.station.c_str());
    current_ = command;
  }
  CommandState poll() override {
    if (!current_) return {CommandStatus::idle, {}};
    if (current_->kind == CommandKind::monitor || current_->kind == CommandKind::hold) {
      return {CommandStatus::running, {}};
    }
    // The command's effect happens at once.
    switch (current_->kind) {
      case CommandKind::go_to:
        sensors_.position = current_->target;
        sensors_.landed = false;
        break;
      case CommandKind::land_and_charge:
        sensors_.landed = true;
        sensors_.charge = 100.0;
        break;
      default:
        break;
    }
    current_.reset();
    return {CommandStatus::succeeded, {}};
  }
  void cancel() override {
    if (current_)
      std::printf("  controller: cancel %s\n", std::string(to_string(current_->kind)).c_str());
    current_.reset();
  }
  linecrew::agent::Sensors sensors() const override { return sensors_; }

  linecrew::agent::Sensors sensors_{Vec3::Zero(), 60.0, false, {}, true};

 private:
  std::optional<Command> current_;
};

linecrew::agent::QueuedStep execute_step(const std::string& id, linecrew::model::TaskKind kind,
                                         Vec3 place, double start, double end) {
  linecrew::agent::QueuedStep q;
  q.step.kind = linecrew::model::StepKind::execute;
  q.step.task = id;
  q.step.start = start;
  q.step.end = end;
  q.step.length = end - start;
  q.place = place;
  linecrew::model::Task task;
  task.id = id;
  task.kind = kind;
  task.position = place;
  task.duration = end - start;
  task.worker = kind == linecrew::model::TaskKind::monitor ? "W1" : "";
  q.task = task;
  return q;
}

}  // namespace

int main() {
  TeleportingController controller;

  linecrew::agent::AgentConfig config;
  config.uav_id = "U1";
  config.capacity = 100.0;
  config.critical_charge = 10.0;
  config.enough_charge = 20.0;
  config.watchdog_timeout = 0.0;  // no planner beacons in this example
  config.home_station = "S1";
  linecrew::agent::AgentBehaviorManager agent(config, controller);

  // What a planner would send: inspect, monitor worker W1 from t=5 to t=8, recharge at S1.
  linecrew::agent::TaskQueue queue;
  queue.uav = "U1";
  queue.plan_version = 1;
  queue.steps.push_back(
      execute_step("inspect-1", linecrew::model::TaskKind::inspect, Vec3(30, 0, 10), 0, 2));
  queue.steps.push_back(
      execute_step("monitor-1", linecrew::model::TaskKind::monitor, Vec3(0, 40, 10), 5, 8));
  linecrew::agent::QueuedStep recharge;
  recharge.step.kind = linecrew::model::StepKind::recharge;
  recharge.step.station = "S1";
  recharge.place = Vec3::Zero();
  queue.steps.push_back(recharge);
  agent.receive(queue);

  // Injected time: one tick per simulated second; no wall clock, so this finishes at once.
  int done = 0;
  for (double t = 0.0; t <= 30.0 && done < 3; t += 1.0) {
    agent.tick(t);
    for (const auto& outcome : agent.take_outcomes()) {
      std::printf("t=%4.1f outcome: step %d (%s %s) %s, %.1f s of work\n", t, outcome.step_index,
                  std::string(to_string(outcome.step_kind)).c_str(), outcome.task.c_str(),
                  std::string(to_string(outcome.outcome)).c_str(), outcome.work_done);
      ++done;
    }
  }
  const auto beacon = agent.beacon(30.0);
  std::printf("final: %s, charge %.0f, landed %s\n", beacon.current_kind.c_str(), beacon.charge,
              beacon.landed ? "yes" : "no");
  return done == 3 ? 0 : 1;
}
