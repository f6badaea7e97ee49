#pragma once
/// \file The events of a simulated mission: the crew's gestures, faults and worker moves,
/// on one timeline.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "linecrew/mission/crew_request.hpp"
#include "linecrew/model/action.hpp"
#include "linecrew/model/geometry.hpp"

namespace linecrew::sim {

/// The crew's gestures are mission control's crew requests (docs/mission.md).
using NewAction = mission::NewAction;
using UpdateAction = mission::UpdateAction;
using CancelAction = mission::CancelAction;
/// A UAV's charge drops at once by `amount` energy units.
struct BatteryDrop {
  std::string uav;
  double amount = 0.0;
  bool operator==(const BatteryDrop&) const = default;
};
/// A UAV's consumption is multiplied by `factor` from now on (factors compose).
struct DrainFactor {
  std::string uav;
  double factor = 1.0;
  bool operator==(const DrainFactor&) const = default;
};
/// A UAV's link is down from the event time until `until`: no message passes either way.
struct CommDropout {
  std::string uav;
  double until = 0.0;
  bool operator==(const CommDropout&) const = default;
};
/// A UAV fails for good: it stops, lands where it is and never talks again.
struct UavFailure {
  std::string uav;
  bool operator==(const UavFailure&) const = default;
};
/// The next task command of `uav` (take image, monitor, hand-over; for `task` only, when
/// named) fails at the controller with `reason`.
struct TaskFailure {
  std::string uav;
  std::string task;  ///< empty: whichever task command runs next
  std::string reason = "controller failure";
  bool operator==(const TaskFailure&) const = default;
};
/// A worker walks along `path` (from where they are) at `speed` m/s.
struct WorkerMove {
  std::string worker;
  std::vector<model::Vec3> path;
  double speed = 1.0;
  bool operator==(const WorkerMove&) const = default;
};

/// Kinds of event, in the order of the variant.
enum class EventKind {
  new_action,
  update_action,
  cancel_action,
  battery_drop,
  drain_factor,
  comm_dropout,
  uav_failure,
  task_failure,
  worker_move
};

std::string_view to_string(EventKind kind);

/// One event at an absolute mission time.
struct Event {
  double time = 0.0;
  std::variant<NewAction, UpdateAction, CancelAction, BatteryDrop, DrainFactor, CommDropout,
               UavFailure, TaskFailure, WorkerMove>
      body;
  bool operator==(const Event&) const = default;

  EventKind kind() const { return static_cast<EventKind>(body.index()); }
};

/// A mission's events, applied in time order (ties: in list order).
struct EventTimeline {
  std::vector<Event> events;
  bool operator==(const EventTimeline&) const = default;

  /// Stable sort by time, so equal times keep their declaration order.
  void sort();
};

}  // namespace linecrew::sim
