#pragma once
/// \file What the crew asks of mission control: new, updated and cancelled actions, and where
/// its workers are.

#include <string>
#include <variant>

#include "linecrew/model/action.hpp"
#include "linecrew/model/geometry.hpp"

namespace linecrew::mission {

/// The crew asks for something new (the action's arrival time becomes at least the time it is
/// received). An id already in use is refused (MissionRecord RequestRefused), except for an
/// identical copy, which is a duplicate and ignored.
struct NewAction {
  model::Action action;
  bool operator==(const NewAction&) const = default;
};
/// The crew changes an action: its unfinished tasks are replaced by the new lowering, finished
/// work is kept, tasks the new definition drops are cancelled. An unknown id is a new action.
struct UpdateAction {
  model::Action action;
  bool operator==(const UpdateAction&) const = default;
};
/// The crew cancels an action: its unfinished tasks are cancelled. An action with no open task
/// (unknown, already cancelled or finished) is ignored with a RequestRefused record.
struct CancelAction {
  std::string action;
  bool operator==(const CancelAction&) const = default;
};

/// One crew gesture.
using CrewRequest = std::variant<NewAction, UpdateAction, CancelAction>;

/// Where a worker is now (the crew's position report). Tasks about the worker (monitor,
/// deliver) are planned at the worker's latest reported position; until a report arrives, at
/// the scenario's position.
struct WorkerReport {
  std::string worker;
  model::Vec3 position = model::Vec3::Zero();
  bool operator==(const WorkerReport&) const = default;
};

}  // namespace linecrew::mission
