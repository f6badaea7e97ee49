#pragma once
/// \file The simulator's adapter for the behavior-tree Agent Behavior Manager.

#include <string>
#include <string_view>
#include <vector>

#include "linecrew/agent/agent.hpp"
#include "linecrew/agent/agent_config.hpp"
#include "linecrew/sim/agent_port.hpp"
#include "linecrew/sim/sim_config.hpp"

namespace linecrew::sim {

/// The agent settings the simulator uses for `uav` of `scenario`: capacity, thresholds,
/// watchdog (SimConfig::agent_timeout), pause_after, beacon period, home station, every station
/// (the agent lands at the nearest one on its own), tool depots, tool handling time, speed, and
/// the battery with the planner's battery model (the landing-margin checks; the model pointer
/// is the one of `config.mission.planner_options`, user-owned or the static default).
agent::AgentConfig behavior_tree_agent_config(const model::Uav& uav,
                                              const model::Scenario& scenario,
                                              const SimConfig& config);

/// Drives an agent::AgentBehaviorManager (the mission tree) as a simulator AgentPort.
///
/// The one translation: the emergency protocol reports the step it interrupts and every
/// remaining execute step as failures; to the simulator those are halts (the work was taken
/// away, not failed at the controller), as PlanFollower reports them, so they do not count
/// against the task's retry limit.
class BehaviorTreeAgent final : public AgentPort {
 public:
  BehaviorTreeAgent(agent::AgentConfig config, agent::Controller& controller);

  void receive(const agent::TaskQueue& queue) override;
  void receive(const agent::PlannerBeacon& beacon) override;
  void tick(double now) override;
  agent::Beacon beacon(double now) override;
  void take_outcomes(std::vector<agent::TaskOutcome>& out) override;
  /// "emergency", "idle" (no step to run), else the root status of the tree in lower case.
  std::string_view status() const override;

  agent::AgentBehaviorManager& manager() { return manager_; }

 private:
  agent::AgentBehaviorManager manager_;
  bt::Status root_ = bt::Status::Idle;
  std::vector<agent::TaskOutcome> outcomes_;
};

}  // namespace linecrew::sim
