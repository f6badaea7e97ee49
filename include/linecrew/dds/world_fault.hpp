#pragma once
/// \file Faults of the simulated world that reach an agent node from outside (the launcher
/// replays an events file): charge drops, drain, permanent failure, a failing task command,
/// a link drop-out, a walking worker. One JSON object per line on the node's standard input.
///
/// ```json
/// {"kind": "battery_drop", "amount": 150}
/// {"kind": "drain_factor", "factor": 1.5}
/// {"kind": "uav_failure"}
/// {"kind": "task_failure", "places": [[10, 0, 18]], "reason": "camera"}
/// {"kind": "comm_dropout", "until": 452}
/// {"kind": "worker_move", "worker": "W1", "path": [[10, 0, 18]], "speed": 1.2}
/// ```

#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/model/geometry.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/events.hpp"

namespace linecrew::dds {

/// The next task command near one of `places` (any task command when empty) fails.
struct TaskCommandFailure {
  std::vector<model::Vec3> places;
  std::string reason = "controller failure";
  bool operator==(const TaskCommandFailure&) const = default;
};

/// One fault for one UAV's simulated world (a sim event with the UAV implied, task places
/// resolved).
using WorldFault = std::variant<sim::BatteryDrop, sim::DrainFactor, sim::UavFailure,
                                TaskCommandFailure, sim::CommDropout, sim::WorkerMove>;

/// Parse one line's object; errors are io::InputError with the field's pointer.
WorldFault world_fault_from_json(const nlohmann::json& json);
nlohmann::json to_json(const WorldFault& fault);

/// The fault an event means for UAV `uav`'s node, if any: world events of that UAV (a task
/// failure with the places of its task's slots in `scenario`, after the crew's new actions in
/// `extra_actions`), and every worker move. Crew events are not world faults (nullopt).
std::optional<WorldFault> world_fault_for(const sim::Event& event, const std::string& uav,
                                          const model::Scenario& scenario,
                                          const std::vector<model::Action>& extra_actions);

}  // namespace linecrew::dds
