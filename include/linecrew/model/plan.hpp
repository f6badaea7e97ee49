#pragma once
/// \file Plans: an ordered list of steps per UAV, plus the tasks left out and why.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace linecrew::model {

/// The kinds of plan step.
enum class StepKind { execute, recharge, pick_tool, drop_tool, wait };

std::string_view to_string(StepKind kind);

/// One step of a UAV's plan. The UAV travels (straight line, cruise speed) from where the
/// previous step left it to the step's place, hovers until `start`, then does the step until
/// `end`. Places: execute → the task's slot position; recharge → the station; pick/drop → the
/// tool's depot; wait → the station when one is named (landed, free), else where it is (hovering).
///
/// Travel begins right after the previous step ends, except after a recharge or a landed wait:
/// then the UAV stays landed and leaves just in time (see docs/model.md).
struct Step {
  StepKind kind = StepKind::wait;
  std::string task;     ///< execute: task id
  int slot = 0;         ///< execute: crew slot (viewpoint index)
  double offset = 0.0;  ///< execute: seconds of the task's work done before this fragment
  double length = 0.0;  ///< execute: seconds of this fragment (work, plus overhead if any)
  std::string station;  ///< recharge: station id; wait: station to wait landed at (optional)
  std::string tool;     ///< pick_tool / drop_tool: tool id
  double start = 0.0;   ///< absolute time the step itself begins (after travel and hover)
  double end = 0.0;     ///< absolute time it ends
  bool operator==(const Step&) const = default;
};

/// The steps of one UAV, in order.
struct UavPlan {
  std::string uav;
  std::vector<Step> steps;
  bool operator==(const UavPlan&) const = default;
};

/// Why a task is not in a plan.
enum class UnassignableReason {
  no_capable_uav,
  out_of_range,
  tool_missing,
  crew_unavailable,
  cancelled,
  time_limit,  ///< the planner's time limit stopped it before this task was tried
  other
};

std::string_view to_string(UnassignableReason reason);

/// A task a planner could not place, with the reason. Never silently dropped.
struct Unassignable {
  std::string task;
  UnassignableReason reason = UnassignableReason::other;
  std::string detail;  ///< human-readable explanation
  bool operator==(const Unassignable&) const = default;
};

/// A whole plan. `version` increases with every replan so agents can ignore stale queues.
struct Plan {
  std::uint64_t version = 1;
  double start_time = 0.0;    ///< time of the fleet state it was planned from
  std::vector<UavPlan> uavs;  ///< at most one entry per UAV; UAVs absent do nothing
  std::vector<Unassignable> unassignable;
  bool operator==(const Plan&) const = default;

  const UavPlan* find(const std::string& uav) const;
};

}  // namespace linecrew::model
