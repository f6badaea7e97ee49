#pragma once
/// \file JSON reading and writing of scenarios, plans and fleet states, with pointer-precise
/// errors. Schemas are shipped in schemas/ (installed to share/linecrew/schemas).

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/model/fleet_state.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"

namespace linecrew::io {

/// Parse a scenario. Throws InputError naming the JSON pointer for wrong types, missing
/// fields, unknown fields, unknown references, non-finite or out-of-range numbers, duplicate ids.
model::Scenario scenario_from_json(const nlohmann::json& json);
nlohmann::json to_json(const model::Scenario& scenario);
/// Check a scenario built in code exactly as scenario_from_json checks a file (it is written
/// with to_json and read back through the loader, so the bounds of io/limits.hpp and every
/// other rule exist once). Throws InputError naming the field's pointer, e.g.
/// "/uavs/1/speed: must be finite". Library entry points that take a Scenario call it.
void check_scenario(const model::Scenario& scenario);

/// Parse a plan (derived fields written by to_json, under "timeline", are accepted and ignored).
model::Plan plan_from_json(const nlohmann::json& json);
nlohmann::json to_json(const model::Plan& plan);
/// A plan with its derived timeline (per step: arrival, hover, charges) for people and pictures.
nlohmann::json to_json_with_timeline(const model::Problem& problem, const model::Plan& plan);

model::FleetState fleet_state_from_json(const nlohmann::json& json);
nlohmann::json to_json(const model::FleetState& state);
/// Cross-check a fleet state against a problem (known UAVs, tasks and tools, charge within
/// capacity, slot within crew). Throws InputError with pointers into the state's JSON.
void check_fleet_state(const model::Problem& problem, const model::FleetState& state);

model::Action action_from_json(const nlohmann::json& json, const std::string& pointer = "");
/// The worker and tool `action` names exist in `world` (a worker for monitor and deliver, a
/// depot keeping the tool for deliver); throws InputError at `<pointer>/worker` or
/// `<pointer>/tool`. The scenario loader checks its actions so; event timelines their added and
/// updated ones.
void check_action_references(const model::World& world, const model::Action& action,
                             const std::string& pointer);
nlohmann::json to_json(const model::Action& action);
model::Task task_from_json(const nlohmann::json& json, const std::string& pointer = "");
nlohmann::json to_json(const model::Task& task);

/// Parse text; syntax errors become InputError with pointer "" and the parser's position.
nlohmann::json parse_json_text(const std::string& text);
/// Open an input file for reading; InputError with pointer "" and reason "is a directory, not
/// a file" or "cannot open: <system reason>" otherwise (the caller names the path).
std::ifstream open_input_file(const std::filesystem::path& path);
/// Read a file; a missing file, a directory or a syntax error is an InputError whose reason
/// starts with the path.
nlohmann::json read_json_file(const std::filesystem::path& path);
/// Write with 2-space indentation and a trailing newline (stable bytes: keys sorted by nlohmann),
/// atomically through io::Output ("-" is standard output); throws io::OutputError.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& json);

model::Scenario load_scenario(const std::filesystem::path& path);
model::Plan load_plan(const std::filesystem::path& path);
model::FleetState load_fleet_state(const std::filesystem::path& path);

}  // namespace linecrew::io
