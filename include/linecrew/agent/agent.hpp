#pragma once
/// \file The Agent Behavior Manager: one per UAV. Runs the mission tree on the BT engine,
/// executes the planner's task queue through a low-level Controller, watches battery and
/// planner link (emergency protocol) and reports beacons and task outcomes.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "linecrew/agent/agent_config.hpp"
#include "linecrew/agent/controller.hpp"
#include "linecrew/agent/messages.hpp"
#include "linecrew/bt/status.hpp"

namespace linecrew::bt {
class Tree;
}

namespace linecrew::agent {

/// Executes one UAV's task queue. Single-threaded and deterministic: time is whatever the
/// caller passes to tick(); nothing blocks. Messages received between ticks take effect at
/// the start of the next tick.
///
/// Construction loads the mission tree (config.tree_xml or the default) and throws
/// bt::LoadError when it does not load. The Controller must outlive the agent.
class AgentBehaviorManager {
 public:
  AgentBehaviorManager(AgentConfig config, Controller& controller);
  ~AgentBehaviorManager();
  AgentBehaviorManager(AgentBehaviorManager&&) noexcept;
  AgentBehaviorManager& operator=(AgentBehaviorManager&&) noexcept;

  /// Queues a new task queue; applied at the next tick. Ignored when its plan version is not
  /// newer than the one held (stale) or it is addressed to another UAV. Counts as planner
  /// contact for the watchdog.
  void receive(const TaskQueue& queue);
  /// Planner heartbeat (feeds the watchdog at the next tick).
  void receive(const PlannerBeacon& beacon);

  /// One step of the agent at time `now` (non-decreasing): applies messages, runs the
  /// emergency checks, ticks the mission tree once. Returns the tree's root status.
  bt::Status tick(double now);

  /// The agent's state as a beacon (plain value).
  Beacon beacon(double now) const;
  /// A beacon when one is due: the first call, then every beacon_period, and at once after
  /// the emergency protocol starts or the link returns after it.
  std::optional<Beacon> poll_beacon(double now);
  /// Outcomes produced since the last call, in order.
  std::vector<TaskOutcome> take_outcomes();

  /// True from the start of the emergency protocol until a newer plan is applied.
  bool emergency() const;
  /// True after an emergency once the planner link is up: the agent waits for a new plan.
  bool awaiting_plan() const;
  /// Plan version of the queue held (0 before the first one).
  std::uint64_t plan_version() const;
  /// The queue held (steps already done included; emptied by the emergency protocol).
  const TaskQueue& queue() const;
  /// Index of the current step in queue().steps, or nullopt when idle.
  std::optional<std::size_t> current_step() const;
  /// The mission tree (e.g. to attach a bt::Observer).
  bt::Tree& tree();
  const AgentConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace linecrew::agent
