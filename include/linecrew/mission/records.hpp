#pragma once
/// \file What mission control says, in the order it says it: queues to send, messages heard,
/// task fates, watchdog changes, battery faults, plans. A driver drains them with
/// MissionControl::take_records() after each call; sim::trace_line() writes one trace line per
/// record.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/mission/trigger.hpp"

namespace linecrew::mission {

/// How a requested task ended. Every task the crew asked for ends in exactly one of these.
enum class TaskFate { done, failed, unassignable, cancelled };

std::string_view to_string(TaskFate fate);

/// One plan made during the mission.
struct ReplanRecord {
  double time = 0.0;
  std::uint64_t version = 0;
  std::vector<Trigger> triggers;
  std::size_t unassignable = 0;
  std::size_t violations = 0;  ///< validator findings (MissionConfig::validate_plans)
  bool repaired = false;       ///< planner::repair kept the previous plan (MissionConfig::repair)
  bool operator==(const ReplanRecord&) const = default;
};

/// Send `queue` to `queue.uav` (reliably; it replaces the UAV's queue). Issued only to UAVs
/// whose queue changed, to a UAV that asked for a plan (back from lost or from its own
/// emergency), and again to a UAV whose beacons show it missed its latest queue.
struct QueueIssued {
  double time = 0.0;
  agent::TaskQueue queue;
  bool operator==(const QueueIssued&) const = default;
};

/// A beacon was taken into the fleet state.
struct BeaconHeard {
  double time = 0.0;
  agent::Beacon beacon;
  bool operator==(const BeaconHeard&) const = default;
};

/// What became of a received outcome.
enum class OutcomeUse {
  counted,       ///< credited (work, failure or fate)
  duplicate,     ///< the same outcome was received before: counted once
  stale,         ///< older plan version than an outcome already counted from that UAV
  closed_task,   ///< its task is already done, failed or cancelled
  not_execute,   ///< not an execute step (travel, recharge, tools): nothing to credit
  unknown_task,  ///< no such task (yet): kept, and counted if the task is requested later
  bad_slot       ///< slot outside the task's crew
};

std::string_view to_string(OutcomeUse use);

/// An outcome was received.
struct OutcomeHeard {
  double time = 0.0;  ///< when it was received (the outcome's own time is when it was sent)
  agent::TaskOutcome outcome;
  OutcomeUse use = OutcomeUse::counted;
  bool operator==(const OutcomeHeard&) const = default;
};

/// A requested task reached its fate (done, failed, cancelled). `unassignable` is not a record:
/// it is the plan's verdict and may change at the next plan (see Summary).
struct TaskClosed {
  double time = 0.0;  ///< when mission control learnt it (records are in time order)
  std::string task;
  TaskFate fate = TaskFate::done;
  std::string reason;        ///< failed / cancelled: why
  double finished_at = 0.0;  ///< done: when the last outcome says the work ended
  bool operator==(const TaskClosed&) const = default;
};

/// A watchdog change.
enum class UavChange {
  lost,        ///< silent for longer than the watchdog timeout ("uav_lost")
  back,        ///< a lost UAV heard again ("uav_back")
  reconnected  ///< never declared lost, but back from its own emergency asking for a plan
};

std::string_view to_string(UavChange change);

struct UavWatch {
  double time = 0.0;
  std::string uav;
  UavChange change = UavChange::lost;
  bool operator==(const UavWatch&) const = default;
};

/// The battery trigger fired for `uav`.
struct BatteryFault {
  double time = 0.0;
  std::string uav;
  double charge = 0.0;   ///< reported
  double planned = 0.0;  ///< what the plan expected at this time
  bool operator==(const BatteryFault&) const = default;
};

/// A plan was made (after it, the QueueIssued records of that plan follow).
struct PlanMade {
  ReplanRecord replan;
  std::size_t steps = 0;   ///< steps over all UAVs
  double objective = 0.0;  ///< check::evaluate's objective, as the planner reported it
  bool operator==(const PlanMade&) const = default;
};

/// A validator finding on a plan just made (MissionConfig::validate_plans).
struct PlanViolation {
  double time = 0.0;
  std::string message;
  bool operator==(const PlanViolation&) const = default;
};

/// A crew request or message that changed nothing, and why (never dropped in silence).
struct RequestRefused {
  double time = 0.0;
  std::string what;    ///< "new_action", "cancel_action", "beacon", ...
  std::string target;  ///< action id, UAV id, worker id
  std::string reason;
  bool operator==(const RequestRefused&) const = default;
};

/// One record.
using MissionRecord = std::variant<QueueIssued, BeaconHeard, OutcomeHeard, TaskClosed, UavWatch,
                                   BatteryFault, PlanMade, PlanViolation, RequestRefused>;

/// The record's time.
double record_time(const MissionRecord& record);

}  // namespace linecrew::mission
