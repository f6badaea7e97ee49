#pragma once
/// \file JSON reading and writing of event timelines (schemas/events.schema.json). Errors are
/// io::InputError naming the JSON pointer of the offending field.
///
/// ```json
/// {"events": [
///   {"time": 120, "kind": "new_action", "action": {...action as in a scenario...}},
///   {"time": 300, "kind": "cancel_action", "action": "A2"},
///   {"time": 200, "kind": "battery_drop", "uav": "U1", "amount": 30},
///   {"time": 200, "kind": "drain_factor", "uav": "U1", "factor": 1.5},
///   {"time": 400, "kind": "comm_dropout", "uav": "U2", "until": 460},
///   {"time": 500, "kind": "uav_failure", "uav": "U3"},
///   {"time": 50,  "kind": "task_failure", "uav": "U1", "task": "A1/wp2", "reason": "camera"},
///   {"time": 80,  "kind": "worker_move", "worker": "W1", "path": [[10,0,0]], "speed": 1.2}
/// ]}
/// ```

#include <filesystem>

#include <nlohmann/json.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/events.hpp"

namespace linecrew::sim {

/// Parse a timeline (sorted by time on return). Unknown fields, wrong types, negative times,
/// a drop-out ending before it starts, factors <= 0 are InputErrors.
EventTimeline events_from_json(const nlohmann::json& json);
/// The same, and every reference checked against `scenario` (check_event_references) with
/// pointers into `json` as written (before sorting).
EventTimeline events_from_json(const nlohmann::json& json, const model::Scenario& scenario);
nlohmann::json to_json(const EventTimeline& timeline);
/// Read and parse a file; a missing file or bad JSON is an InputError mentioning the path.
EventTimeline load_events(const std::filesystem::path& path);
/// load_events, references checked against `scenario`.
EventTimeline load_events(const std::filesystem::path& path, const model::Scenario& scenario);

/// Throws io::InputError (pointer `/events/K/<field>`, K indexing `timeline.events`) when an
/// event names a UAV, worker or task the scenario does not have, cancels or updates an action
/// that neither the scenario nor an earlier new_action event declares, or adds an action whose
/// id is taken. Nothing is silently ignored at run time.
void check_event_references(const model::Scenario& scenario, const EventTimeline& timeline);

}  // namespace linecrew::sim
