// Plan and fleet-state JSON, plus text and file helpers. Plans are checked for shape only:
// whether the steps make sense against a problem is the validator's job (check/validator.hpp),
// so a wrong plan loads and gets a full violation report instead of a single input error.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "json_enums.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"
#include "linecrew/io/limits.hpp"
#include "linecrew/io/output.hpp"

namespace linecrew::io {

using detail::kStepKinds;
using detail::kUnassignableReasons;
using detail::parse_enum;
using detail::vec3_json;
using nlohmann::json;

namespace {

// Plan times are derived from inputs over many steps: a wider bound than input times.
double plan_time(const JsonCursor& c) {
  return c.number_in(-limits::kMaxPlanTime, limits::kMaxPlanTime);
}

model::Step parse_step(const JsonCursor& c) {
  c.expect_object();
  model::Step s;
  s.kind = parse_enum(c.at("kind"), kStepKinds, "step kind");
  // Only the fields of this kind are looked up: the others fail as unknown in finish().
  switch (s.kind) {
    case model::StepKind::execute:
      s.task = c.at("task").as_id();
      if (const auto v = c.find("slot")) s.slot = static_cast<int>(v->integer(0, INT32_MAX));
      if (const auto v = c.find("offset")) s.offset = v->non_negative(limits::kMaxPlanTime);
      s.length = c.at("length").non_negative(limits::kMaxPlanTime);
      break;
    case model::StepKind::recharge:
      s.station = c.at("station").as_id();
      break;
    case model::StepKind::pick_tool:
    case model::StepKind::drop_tool:
      s.tool = c.at("tool").as_id();
      break;
    case model::StepKind::wait:
      if (const auto v = c.find("station")) s.station = v->as_id();
      break;
  }
  s.start = plan_time(c.at("start"));
  s.end = plan_time(c.at("end"));
  c.has("timeline");  // derived data written by to_json_with_timeline: accepted, ignored
  c.finish();
  return s;
}

model::UavPlan parse_uav_plan(const JsonCursor& c) {
  c.expect_object();
  model::UavPlan p;
  p.uav = c.at("uav").as_id();
  for (const auto& step : c.array("steps")) p.steps.push_back(parse_step(step));
  c.finish();
  return p;
}

model::Unassignable parse_unassignable(const JsonCursor& c) {
  c.expect_object();
  model::Unassignable u;
  u.task = c.at("task").as_id();
  u.reason = parse_enum(c.at("reason"), kUnassignableReasons, "reason");
  u.detail = c.optional<std::string>("detail", "");
  c.finish();
  return u;
}

model::UavState parse_uav_state(const JsonCursor& c, double time) {
  c.expect_object();
  model::UavState s;
  s.uav = c.at("uav").as_id();
  s.position = c.at("position").position();
  s.charge = c.at("charge").non_negative(limits::kMaxEnergy);
  if (const auto v = c.find("tool")) s.tool = v->as_id();
  s.available = c.optional<bool>("available", true);
  s.landed = c.optional<bool>("landed", false);
  // Absent: ready now. A UAV cannot be ready before the state's time.
  s.ready_time = time;
  if (const auto v = c.find("ready_time")) {
    s.ready_time = v->time();
    if (s.ready_time < time) v->fail("must be >= time (" + format_number(time) + ")");
  }
  if (const auto v = c.find("current_task")) s.current_task = v->as_id();
  if (const auto v = c.find("current_slot")) {
    if (!s.current_task) v->fail("only allowed with current_task");
    s.current_slot = static_cast<int>(v->integer(0, INT32_MAX));
  }
  c.finish();
  return s;
}

model::TaskProgress parse_progress(const JsonCursor& c) {
  c.expect_object();
  model::TaskProgress p;
  p.task = c.at("task").as_id();
  if (const auto v = c.find("done")) p.done = v->duration();
  p.finished = c.optional<bool>("finished", false);
  c.finish();
  return p;
}

json step_json(const model::Step& s) {
  json j = {{"kind", std::string(model::to_string(s.kind))}, {"start", s.start}, {"end", s.end}};
  switch (s.kind) {
    case model::StepKind::execute:
      j["task"] = s.task;
      j["slot"] = s.slot;
      j["offset"] = s.offset;
      j["length"] = s.length;
      break;
    case model::StepKind::recharge:
      j["station"] = s.station;
      break;
    case model::StepKind::pick_tool:
    case model::StepKind::drop_tool:
      j["tool"] = s.tool;
      break;
    case model::StepKind::wait:
      if (!s.station.empty()) j["station"] = s.station;
      break;
  }
  return j;
}

// Where syntax errors point: 1-based line and column of byte offset `byte` (nlohmann reports
// the 1-based position of the offending character).
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  const std::size_t end = std::min(byte == 0 ? 0 : byte - 1, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

model::Plan plan_from_json(const json& value) {
  const JsonCursor c(value);
  c.expect_object();
  model::Plan p;
  if (const auto v = c.find("version")) p.version = v->unsigned_integer();
  if (const auto v = c.find("start_time")) p.start_time = plan_time(*v);
  for (const auto& item : c.array("uavs")) p.uavs.push_back(parse_uav_plan(item));
  for (const auto& item : c.optional_array("unassignable"))
    p.unassignable.push_back(parse_unassignable(item));
  c.finish();
  return p;
}

json to_json(const model::Plan& plan) {
  json uavs = json::array(), unassignable = json::array();
  for (const auto& u : plan.uavs) {
    json steps = json::array();
    for (const auto& s : u.steps) steps.push_back(step_json(s));
    uavs.push_back({{"uav", u.uav}, {"steps", steps}});
  }
  for (const auto& u : plan.unassignable) {
    unassignable.push_back({{"task", u.task},
                            {"reason", std::string(model::to_string(u.reason))},
                            {"detail", u.detail}});
  }
  return {{"version", plan.version},
          {"start_time", plan.start_time},
          {"uavs", uavs},
          {"unassignable", unassignable}};
}

model::FleetState fleet_state_from_json(const json& value) {
  const JsonCursor c(value);
  c.expect_object();
  model::FleetState s;
  s.time = c.at("time").time();
  IdRegistry uavs, tasks;
  for (const auto& item : c.array("uavs")) {
    s.uavs.push_back(parse_uav_state(item, s.time));
    const std::string uav_pointer = item.pointer();
    if (const std::string* first = uavs.where(s.uavs.back().uav)) {
      item.at("uav").fail("duplicate uav \"" + s.uavs.back().uav + "\" (first at " + *first + ")");
    }
    uavs.add(s.uavs.back().uav, uav_pointer);
  }
  for (const auto& item : c.optional_array("progress")) {
    s.progress.push_back(parse_progress(item));
    if (const std::string* first = tasks.where(s.progress.back().task)) {
      item.at("task").fail("duplicate task \"" + s.progress.back().task + "\" (first at " + *first +
                           ")");
    }
    tasks.add(s.progress.back().task, item.pointer());
  }
  c.finish();
  return s;
}

json to_json(const model::FleetState& state) {
  json uavs = json::array(), progress = json::array();
  for (const auto& u : state.uavs) {
    json j = {{"uav", u.uav},       {"position", vec3_json(u.position)},
              {"charge", u.charge}, {"available", u.available},
              {"landed", u.landed}, {"ready_time", u.ready_time}};
    if (u.tool) j["tool"] = *u.tool;
    if (u.current_task) {
      j["current_task"] = *u.current_task;
      j["current_slot"] = u.current_slot;
    }
    uavs.push_back(std::move(j));
  }
  for (const auto& p : state.progress) {
    progress.push_back({{"task", p.task}, {"done", p.done}, {"finished", p.finished}});
  }
  return {{"time", state.time}, {"uavs", uavs}, {"progress", progress}};
}

void check_fleet_state(const model::Problem& problem, const model::FleetState& state) {
  const json doc = to_json(state);  // only for pointers; indices match state's vectors
  const JsonCursor root(doc);
  const auto uavs = root.array("uavs");
  for (std::size_t i = 0; i < state.uavs.size(); ++i) {
    const model::UavState& u = state.uavs[i];
    const model::Uav* uav = problem.scenario.find_uav(u.uav);
    if (!uav) uavs[i].at("uav").fail("unknown uav \"" + u.uav + "\"");
    if (u.charge > uav->battery.capacity) {
      uavs[i].at("charge").fail("must be <= capacity (" + format_number(uav->battery.capacity) +
                                ")");
    }
    if (u.tool && !problem.scenario.world.depot_of_tool(*u.tool)) {
      uavs[i].at("tool").fail("unknown tool \"" + *u.tool + "\" (no depot keeps it)");
    }
    if (u.current_task) {
      const model::Task* task = problem.find_task(*u.current_task);
      if (!task) uavs[i].at("current_task").fail("unknown task \"" + *u.current_task + "\"");
      if (u.current_slot >= task->crew_size) {
        uavs[i]
            .at("current_slot")
            .fail("must be < crew_size (" + std::to_string(task->crew_size) + ")");
      }
    }
  }
  const auto progress = root.array("progress");
  for (std::size_t i = 0; i < state.progress.size(); ++i) {
    const model::TaskProgress& p = state.progress[i];
    const model::Task* task = problem.find_task(p.task);
    if (!task) progress[i].at("task").fail("unknown task \"" + p.task + "\"");
    // Work done beyond the task is no state a mission can reach (done >= duration - 1e-6
    // already counts as finished, check::work_finished).
    if (p.done > task->duration) {
      progress[i].at("done").fail("must be <= the task's duration (" +
                                  format_number(task->duration) + ")");
    }
  }
}

json parse_json_text(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line L, column C: ...";
    // keep the explanation after the position and state the position ourselves.
    std::string detail = e.what();
    const auto colon = detail.find(": ", detail.find("parse error"));
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
    throw InputError("", "syntax error at " + line_column(text, e.byte) + ": " + detail);
  } catch (const json::exception& e) {
    // E.g. out_of_range.406 for a number too large for a double (found by fuzzing); the
    // parser gives no position for these.
    std::string detail = e.what();
    const auto bracket = detail.find("] ");
    if (bracket != std::string::npos) detail = detail.substr(bracket + 2);
    throw InputError("", "invalid JSON: " + detail);
  }
}

std::ifstream open_input_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("", "is a directory, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw InputError("", error != 0 ? std::string("cannot open: ") + std::strerror(error)
                                    : std::string("cannot open"));
  }
  return in;
}

json read_json_file(const std::filesystem::path& path) {
  try {
    std::ifstream in = open_input_file(path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError("", "cannot read");
    return parse_json_text(buffer.str());
  } catch (const InputError& e) {
    throw InputError(e.pointer(), path.string() + ": " + e.reason());
  }
}

void write_json_file(const std::filesystem::path& path, const json& value) {
  write_output(path, value.dump(2) + '\n');
}

model::Scenario load_scenario(const std::filesystem::path& path) {
  return scenario_from_json(read_json_file(path));
}
model::Plan load_plan(const std::filesystem::path& path) {
  return plan_from_json(read_json_file(path));
}
model::FleetState load_fleet_state(const std::filesystem::path& path) {
  return fleet_state_from_json(read_json_file(path));
}

}  // namespace linecrew::io
