#pragma once
/// \file Messages between the High-Level Planner and the Agent Behavior Managers. Plain
/// values: the simulator passes them in memory; a middleware can carry them later.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/model/geometry.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/task.hpp"

namespace linecrew::agent {

/// One step of a UAV's queue, self-contained: the agent needs no world model.
struct QueuedStep {
  model::Step step;  ///< as planned (kind, task id, slot, offset, length, times)
  model::Vec3 place = model::Vec3::Zero();  ///< where it happens (slot viewpoint, station, depot)
  std::optional<model::Task> task;  ///< execute steps: the task (kind, waypoint, worker, tool)
  bool operator==(const QueuedStep&) const = default;
};

/// A UAV's task queue from plan `plan_version`. It replaces the previous queue atomically;
/// a queue whose version is older than the one held is ignored.
struct TaskQueue {
  std::string uav;
  std::uint64_t plan_version = 0;
  double sent_at = 0.0;
  std::vector<QueuedStep> steps;
  bool operator==(const TaskQueue&) const = default;
};

/// The planner's heartbeat; agents run a watchdog on it.
struct PlannerBeacon {
  double time = 0.0;
  std::uint64_t plan_version = 0;
  bool operator==(const PlannerBeacon&) const = default;
};

/// An agent's periodic report.
struct Beacon {
  std::string uav;
  double time = 0.0;
  std::uint64_t plan_version = 0;
  int current_step = -1;     ///< index into the queue, -1 when idle
  std::string current_task;  ///< task id of the current execute step, or empty
  std::string current_kind;  ///< step kind of the current step, or "idle"
  double progress = 0.0;     ///< seconds of work done on the current step
  std::string bt_status;     ///< root status of the mission tree
  double charge = 0.0;
  model::Vec3 position = model::Vec3::Zero();
  std::string tool;  ///< empty when none
  bool landed = false;
  bool emergency = false;      ///< the emergency protocol is active
  bool awaiting_plan = false;  ///< link back after an emergency: waiting for a new plan
  /// Consumption measured by the battery management system relative to the battery model
  /// (1: as modelled). Mission control plans a faulty UAV with it after a battery fault.
  double drain_factor = 1.0;
  bool operator==(const Beacon&) const = default;
};

/// How a step ended.
enum class OutcomeKind { success, failure, halted };

std::string_view to_string(OutcomeKind kind);

/// Sent when an execute step (or any step) ends, fails or is taken away.
struct TaskOutcome {
  std::string uav;
  double time = 0.0;
  std::uint64_t plan_version = 0;
  int step_index = -1;
  model::StepKind step_kind = model::StepKind::execute;
  std::string task;  ///< task id for execute steps
  int slot = 0;
  double offset = 0.0;     ///< work offset at which the step began
  double work_done = 0.0;  ///< seconds of work this step completed
  /// Work offset at which the agent's uninterrupted run of this work began, when it is below
  /// `offset`: the step continued work the agent was doing under an earlier queue (a plan made
  /// from its reported progress re-based the running step onto that progress). The work done
  /// is then [run_from, offset + work_done], so a planner that never saw the earlier queue (a
  /// restarted one) credits the whole run. Empty: the run began at `offset`.
  std::optional<double> run_from;
  OutcomeKind outcome = OutcomeKind::success;
  std::string reason;  ///< failure / halt reason
  bool operator==(const TaskOutcome&) const = default;
};

/// The outcome of step `index` of `queue` for `uav` at `now`: the step's identity (version,
/// index, kind, task, slot, offset) copied from the queue, the rest as given; `run_from` is
/// kept only when below the step's offset (else the step continues nothing). Every executor
/// reports through it.
TaskOutcome outcome_of(const TaskQueue& queue, std::size_t index, std::string uav, double now,
                       OutcomeKind kind, double work_done, std::string reason,
                       std::optional<double> run_from = std::nullopt);

/// Where a run of work goes on from when a new queue re-bases the running step onto
/// `new_offset`: the run began at offset `began` and has reached offset `reached`. When the new
/// offset lies within that work (1e-6 tolerance) the run continues and keeps `began`; else
/// (the plan counts work this UAV did not do, or asks for work again) nullopt: the run begins
/// anew at the new offset. Every executor re-bases through it.
std::optional<double> continued_run(double began, double reached, double new_offset);

}  // namespace linecrew::agent
