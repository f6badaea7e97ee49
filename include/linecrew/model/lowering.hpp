#pragma once
/// \file Lowering actions into tasks, as the design note prescribes.

#include <vector>

#include "linecrew/model/action.hpp"
#include "linecrew/model/task.hpp"
#include "linecrew/model/world.hpp"

namespace linecrew::model {

/// Lower one action:
///  - inspect: one single-UAV unsplit task per waypoint, ids `<action>/wp<i>`;
///  - monitor: one relay task `<action>/monitor` with crew N, viewpoints evenly spaced on a
///    circle of radius `standoff` around the worker, `height` above it;
///  - deliver: one single-UAV unsplit task `<action>/deliver` needing `deliver` and the tool.
/// Throws std::invalid_argument when the action names a worker the world lacks.
std::vector<Task> lower(const Action& action, const World& world);

}  // namespace linecrew::model
