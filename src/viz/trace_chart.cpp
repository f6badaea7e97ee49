// Simulator trace → execution Gantt chart and flown paths.
#include "linecrew/viz/trace_chart.hpp"
#include "linecrew/check/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <map>
#include <optional>
#include <string_view>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/io/limits.hpp"
#include "linecrew/model/problem.hpp"
#include "svg_util.hpp"

namespace linecrew::viz {
namespace {

using nlohmann::json;

// Trace numbers are derived (clock, positions, charge): the plan bound of io::limits applies,
// so time axes and pictures only ever see representable values.
constexpr double kMaxTraceNumber = io::limits::kMaxPlanTime;
constexpr const char* kTraceBoundReason = "must be within +-1e15";

[[noreturn]] void fail(std::size_t line, const std::string& pointer, const std::string& reason) {
  throw io::InputError("line " + std::to_string(line) + ": " + pointer, reason);
}

const json& member(const json& j, std::size_t line, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) fail(line, std::string("/") + key, "missing");
  return *it;
}

double number(const json& j, std::size_t line, const char* key) {
  const json& v = member(j, line, key);
  if (!v.is_number()) fail(line, std::string("/") + key, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(line, std::string("/") + key, "must be finite");
  if (std::fabs(d) > kMaxTraceNumber) fail(line, std::string("/") + key, kTraceBoundReason);
  return d;
}

std::string string(const json& j, std::size_t line, const char* key) {
  const json& v = member(j, line, key);
  if (!v.is_string()) fail(line, std::string("/") + key, "must be a string");
  return v.get<std::string>();
}

std::string optional_string(const json& j, std::size_t line, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return {};
  if (!it->is_string()) fail(line, std::string("/") + key, "must be a string");
  return it->get<std::string>();
}

model::Vec3 position(const json& j, std::size_t line) {
  const json& pos = member(j, line, "pos");
  if (!pos.is_array() || pos.size() != 3) fail(line, "/pos", "must be an array of 3 numbers");
  model::Vec3 p = model::Vec3::Zero();
  for (std::size_t k = 0; k < 3; ++k) {
    if (!pos[k].is_number() || !std::isfinite(pos[k].get<double>())) {
      fail(line, "/pos/" + std::to_string(k), "must be a finite number");
    }
    if (std::fabs(pos[k].get<double>()) > kMaxTraceNumber)
      fail(line, "/pos/" + std::to_string(k), kTraceBoundReason);
    p[static_cast<Eigen::Index>(k)] = pos[k].get<double>();
  }
  return p;
}

TraceState parse_state(const json& j, std::size_t line, double t) {
  TraceState s;
  s.t = t;
  s.uav = string(j, line, "uav");
  s.pos = position(j, line);
  s.charge = number(j, line, "charge");
  const json& landed = member(j, line, "landed");
  if (!landed.is_boolean()) fail(line, "/landed", "must be a boolean");
  s.landed = landed.get<bool>();
  s.tool = optional_string(j, line, "tool");
  s.bt = optional_string(j, line, "bt");
  s.kind = optional_string(j, line, "kind");
  s.task = optional_string(j, line, "task");
  s.command = string(j, line, "command");
  s.active = optional_string(j, line, "active");
  return s;
}

std::optional<std::uint64_t> optional_count(const json& j, std::size_t line, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return std::nullopt;
  if (!it->is_number_unsigned()) {
    fail(line, std::string("/") + key, "must be a non-negative integer");
  }
  return it->get<std::uint64_t>();
}

std::optional<double> optional_number(const json& j, std::size_t line, const char* key) {
  if (!j.contains(key)) return std::nullopt;
  return number(j, line, key);
}

TraceReplan parse_replan(const json& j, std::size_t line, double t) {
  TraceReplan r;
  r.t = t;
  const json& v = member(j, line, "version");
  if (!v.is_number_unsigned()) fail(line, "/version", "must be a non-negative integer");
  r.version = v.get<std::uint64_t>();
  const json& triggers = member(j, line, "triggers");
  if (!triggers.is_array()) fail(line, "/triggers", "must be an array");
  for (std::size_t k = 0; k < triggers.size(); ++k) {
    if (!triggers[k].is_string()) fail(line, "/triggers/" + std::to_string(k), "must be a string");
    r.triggers.push_back(triggers[k].get<std::string>());
  }
  r.steps = optional_count(j, line, "steps");
  r.unassignable = optional_count(j, line, "unassignable");
  return r;
}

/// The summary of an `end` record; absent or odd members are left out (the viewer says so).
TraceEnd parse_end(const json& j, std::size_t line) {
  TraceEnd end;
  const auto it = j.find("summary");
  if (it == j.end()) return end;
  if (!it->is_object()) fail(line, "/summary", "must be an object");
  const json& s = *it;
  auto real = [&](const char* key) -> std::optional<double> {
    const auto m = s.find(key);
    if (m == s.end() || !m->is_number()) return std::nullopt;
    return m->get<double>();
  };
  end.mission_time = real("mission_time");
  end.energy_used = real("energy_used");
  end.distance = real("distance");
  if (const auto m = s.find("replans"); m != s.end() && m->is_number_unsigned()) {
    end.replans = m->get<std::uint64_t>();
  }
  const auto tasks = s.find("tasks");
  if (tasks == s.end() || !tasks->is_array()) return end;
  for (const json& task : *tasks) {
    if (!task.is_object()) continue;
    TraceTaskFate f;
    f.task = task.value("task", std::string());
    f.fate = task.value("fate", std::string());
    f.reason = task.value("reason", std::string());
    if (const auto at = task.find("finished_at"); at != task.end() && at->is_number()) {
      f.t = at->get<double>();
    }
    end.tasks.push_back(std::move(f));
  }
  return end;
}

/// Records that only the viewer's event log reads.
std::optional<TraceNote> parse_note(const json& j, std::size_t line, double t,
                                    const std::string& type) {
  TraceNote note;
  note.t = t;
  note.type = type;
  if (type == "event") {
    note.kind = string(j, line, "kind");
    for (const char* key : {"action", "uav", "worker"}) {
      if (j.contains(key)) note.subject = optional_string(j, line, key);
    }
  } else if (type == "uav_lost" || type == "uav_back" || type == "uav_reconnected") {
    note.subject = string(j, line, "uav");
  } else if (type == "battery_fault") {
    note.subject = string(j, line, "uav");
    const auto charge = optional_number(j, line, "charge");
    const auto planned = optional_number(j, line, "planned");
    if (charge && planned) {
      note.detail =
          "charge " + detail::num(*charge, 1) + ", plan expected " + detail::num(*planned, 1);
    }
  } else if (type == "outcome") {
    note.kind = optional_string(j, line, "outcome");
    if (note.kind == "success") return std::nullopt;  // task records tell what succeeded
    note.subject = optional_string(j, line, "uav");
    note.detail = optional_string(j, line, "task");
    const std::string reason = optional_string(j, line, "reason");
    if (!reason.empty()) note.detail += (note.detail.empty() ? "" : ": ") + reason;
  } else if (type == "violation") {
    note.detail = optional_string(j, line, "message");
  } else if (type == "image") {
    note.subject = optional_string(j, line, "uav");
    note.detail = optional_string(j, line, "task");
  } else {
    return std::nullopt;
  }
  return note;
}

/// Files one record of `type` into `data`.
void parse_record(const json& j, std::size_t line, double t, const std::string& type,
                  TraceData& data) {
  if (type == "state") {
    data.states.push_back(parse_state(j, line, t));
  } else if (type == "replan") {
    data.replans.push_back(parse_replan(j, line, t));
  } else if (type == "task") {
    data.fates.push_back(
        {t, string(j, line, "task"), string(j, line, "fate"), optional_string(j, line, "reason")});
  } else if (type == "beacon") {
    const auto version = optional_count(j, line, "version");
    data.beacons.push_back({t, string(j, line, "uav"), version.value_or(0)});
  } else if (type == "worker") {
    data.workers.push_back({t, string(j, line, "worker"), position(j, line)});
  } else if (type == "end") {
    data.has_end = true;
    data.end_time = t;
    data.end = parse_end(j, line);
  } else if (auto note = parse_note(j, line, t, type)) {
    data.notes.push_back(std::move(*note));
  }
}

bool is_work(BarKind k) {
  return k == BarKind::inspect || k == BarKind::monitor || k == BarKind::deliver;
}

/// Appends (t, c), dropping the previous point when it lies on the line from its predecessor.
void append_dropping_collinear(std::vector<std::pair<double, double>>& curve, double t, double c) {
  if (curve.size() >= 2) {
    const auto& a = curve[curve.size() - 2];
    const auto& b = curve.back();
    const double dt = t - a.first;
    if (dt > check::kTolerance) {
      const double expected = a.second + (c - a.second) * (b.first - a.first) / dt;
      if (std::fabs(expected - b.second) <= 1e-3) curve.pop_back();
    }
  }
  if (!curve.empty() && std::fabs(curve.back().first - t) <= check::kTolerance) {
    curve.back().second = c;
    return;
  }
  curve.emplace_back(t, c);
}

struct BarRef {
  std::size_t row;
  std::size_t bar;
};

}  // namespace

BarKind trace_activity(const TraceState& s, const TraceState* next) {
  const std::string_view c = s.command;
  if (c == "take_image") return BarKind::inspect;
  if (c == "monitor") return BarKind::monitor;
  if (c == "hand_over_tool") return BarKind::deliver;
  if (c == "pick_tool" || c == "drop_tool") return BarKind::tool;
  if (c == "land_and_charge") return BarKind::recharge;
  if (c == "go_to" && next && (next->pos - s.pos).norm() > 0.01) return BarKind::travel;
  return s.landed ? BarKind::wait : BarKind::hover;
}

TraceData parse_trace(std::istream& in) {
  TraceData data;
  std::string text;
  std::size_t line = 0;
  bool any = false;
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) fail(line, "/", "not valid JSON");
    if (!j.is_object()) fail(line, "/", "must be a JSON object");
    const double t = number(j, line, "t");
    const std::string type = string(j, line, "type");
    if (!any) data.first_time = data.end_time = t;
    any = true;
    data.end_time = std::max(data.end_time, t);
    parse_record(j, line, t, type, data);
  }
  if (in.bad()) throw io::InputError("", "cannot read the trace");
  if (!any) throw io::InputError("", "empty trace");
  return data;
}

GanttChart gantt_from_trace(const model::Scenario& scenario, const TraceData& trace) {
  std::map<std::string, model::Task> tasks;
  try {
    for (auto& task : model::lower_tasks(scenario)) tasks.emplace(task.id, std::move(task));
  } catch (const std::invalid_argument&) {
    // A scenario that does not lower (bad worker reference): labels fall back to task ids.
  }
  std::map<std::string, double> done_at;
  for (const auto& f : trace.fates) {
    if (f.fate == "done") done_at.emplace(f.task, f.t);
  }

  GanttChart chart;
  chart.title = (scenario.name.empty() ? std::string("mission") : scenario.name) + " - execution";
  std::map<std::string, std::vector<const TraceState*>> by_uav;
  std::vector<std::string> order;
  for (const auto& uav : scenario.uavs) order.push_back(uav.id);
  for (const auto& s : trace.states) {
    auto& v = by_uav[s.uav];
    if (v.empty() && std::find(order.begin(), order.end(), s.uav) == order.end()) {
      order.push_back(s.uav);
    }
    v.push_back(&s);
  }

  // Sampling period: the smallest gap between one UAV's samples (drives matching tolerances).
  double period = std::numeric_limits<double>::infinity();
  for (const auto& [id, samples] : by_uav) {
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const double d = samples[i]->t - samples[i - 1]->t;
      if (d > check::kTolerance) period = std::min(period, d);
    }
  }
  if (!std::isfinite(period)) period = 1.0;
  const double match_tol = 1.5 * period;

  for (const auto& id : order) {
    GanttRow row;
    row.uav = id;
    row.type = "?";
    for (const auto& uav : scenario.uavs) {
      if (uav.id != id) continue;
      row.type = uav.type;
      row.capacity = uav.battery.capacity;
      row.reserve = uav.battery.reserve;
    }
    const auto it = by_uav.find(id);
    if (it != by_uav.end()) {
      const auto& samples = it->second;
      std::vector<std::pair<double, double>> curve;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const TraceState& s = *samples[i];
        append_dropping_collinear(curve, s.t, s.charge);
        if (s.bt == "failed") break;  // the UAV is down: nothing more to draw
        const TraceState* next = i + 1 < samples.size() ? samples[i + 1] : nullptr;
        const double end = next ? next->t : trace.end_time;
        const BarKind kind = trace_activity(s, next);
        std::string task = is_work(kind) ? s.task : std::string();
        if (!row.bars.empty()) {
          GanttBar& last = row.bars.back();
          if (last.kind == kind && last.task == task &&
              std::fabs(last.end - s.t) <= check::kTolerance) {
            last.end = std::max(last.end, end);
            continue;
          }
        }
        GanttBar bar;
        bar.start = s.t;
        bar.end = std::max(s.t, end);
        bar.kind = kind;
        bar.task = task;
        if (is_work(kind)) {
          const auto t = tasks.find(task);
          bar.label = t != tasks.end() && !t->second.action_id.empty() ? t->second.action_id : task;
        } else if (kind == BarKind::tool) {
          // A pick shows the tool once it is carried; a drop while it still is.
          std::string tool = s.tool;
          for (std::size_t k = i + 1; tool.empty() && k < samples.size(); ++k) {
            if (samples[k]->command != s.command) {
              tool = samples[k]->tool;
              break;
            }
          }
          bar.label = (s.command == "pick_tool" ? "+" : "-") + tool;
        }
        row.bars.push_back(std::move(bar));
      }
      std::erase_if(row.bars,
                    [](const GanttBar& b) { return b.end - b.start <= check::kTolerance; });
      if (curve.size() >= 2) row.charge = std::move(curve);
    }
    chart.rows.push_back(std::move(row));
  }

  // Slots, relays and synchronised starts, per task across rows.
  std::map<std::string, std::vector<BarRef>> by_task;
  for (std::size_t r = 0; r < chart.rows.size(); ++r) {
    for (std::size_t b = 0; b < chart.rows[r].bars.size(); ++b) {
      const GanttBar& bar = chart.rows[r].bars[b];
      if (!bar.task.empty()) by_task[bar.task].push_back({r, b});
    }
  }
  auto bar_of = [&](const BarRef& ref) -> GanttBar& { return chart.rows[ref.row].bars[ref.bar]; };
  for (auto& [task_id, refs] : by_task) {
    std::stable_sort(refs.begin(), refs.end(), [&](const BarRef& a, const BarRef& b) {
      return bar_of(a).start < bar_of(b).start;
    });
    const auto t = tasks.find(task_id);
    const bool relay = t != tasks.end() && t->second.split == model::SplitPolicy::relay;
    const int crew = t != tasks.end() ? std::max(1, t->second.crew_size) : 1;
    const auto done = done_at.find(task_id);
    const double finished =
        done != done_at.end() ? done->second : std::numeric_limits<double>::infinity();
    std::vector<bool> handed(refs.size(), false);
    for (std::size_t k = 0; k < refs.size(); ++k) {
      GanttBar& bar = bar_of(refs[k]);
      // Same UAV resuming the work keeps its slot.
      std::optional<int> slot;
      for (std::size_t p = 0; p < k && !slot; ++p) {
        if (refs[p].row == refs[k].row) slot = bar_of(refs[p]).slot;
      }
      if (!slot && relay) {
        std::optional<std::size_t> from;
        double best = match_tol;
        for (std::size_t p = 0; p < k; ++p) {
          const GanttBar& prev = bar_of(refs[p]);
          const double d = std::fabs(prev.end - bar.start);
          if (handed[p] || refs[p].row == refs[k].row || prev.end >= finished - match_tol) continue;
          if (d <= best) {
            best = d;
            from = p;
          }
        }
        if (from) {
          handed[*from] = true;
          bar_of(refs[*from]).relay_out = true;
          bar.relay_in = true;
          slot = bar_of(refs[*from]).slot;
        }
      }
      if (!slot) {
        // The smallest slot no overlapping bar of the task holds.
        for (int s = 0; s < std::max(crew, static_cast<int>(refs.size())) && !slot; ++s) {
          bool used = false;
          for (std::size_t p = 0; p < k; ++p) {
            const GanttBar& prev = bar_of(refs[p]);
            used = used || (prev.slot == s && prev.end > bar.start + match_tol);
          }
          if (!used) slot = s;
        }
      }
      bar.slot = slot.value_or(0);
    }
    if (crew > 1) {
      // Bars (not take-overs) starting within the tolerance of each other start together.
      std::size_t k = 0;
      while (k < refs.size()) {
        std::vector<std::size_t> group;
        const double start = bar_of(refs[k]).start;
        std::size_t e = k;
        for (; e < refs.size() && bar_of(refs[e]).start <= start + match_tol; ++e) {
          if (!bar_of(refs[e]).relay_in) group.push_back(e);
        }
        if (group.size() >= 2) {
          for (const std::size_t g : group) {
            bar_of(refs[g]).sync_group = task_id + "@" + detail::num(start);
          }
        }
        k = e;
      }
    }
  }

  for (const auto& r : trace.replans) {
    std::string label = "v" + std::to_string(r.version);
    for (std::size_t k = 0; k < r.triggers.size(); ++k) label += (k ? "," : " ") + r.triggers[k];
    chart.markers.emplace_back(r.t, std::move(label));
  }

  fit_time_axis(chart, std::min(scenario.start_time, trace.first_time), trace.end_time);
  return chart;
}

GanttChart gantt_from_trace(const model::Scenario& scenario, std::istream& trace_jsonl) {
  return gantt_from_trace(scenario, parse_trace(trace_jsonl));
}

MapOverlay paths_from_trace(const model::Scenario& scenario, const TraceData& trace) {
  MapOverlay overlay;
  std::vector<std::string> order;
  for (const auto& uav : scenario.uavs) order.push_back(uav.id);
  for (const auto& s : trace.states) {
    if (std::find(order.begin(), order.end(), s.uav) == order.end()) order.push_back(s.uav);
  }
  for (const auto& id : order) {
    UavPath path;
    path.uav = id;
    for (const auto& s : trace.states) {
      if (s.uav != id) continue;
      auto& pts = path.points;
      if (!pts.empty() && (pts.back() - s.pos).norm() <= 0.01) continue;  // duplicate
      if (pts.size() >= 2) {
        // Drop the last point when it lies on the segment from its predecessor to this one.
        const model::Vec3& a = pts[pts.size() - 2];
        const model::Vec3& b = pts.back();
        const model::Vec3 ab = b - a;
        const model::Vec3 ac = s.pos - a;
        const double len = ac.norm();
        if (len > 0.01 && ab.dot(ac) >= 0.0 && ab.norm() <= len &&
            ab.cross(ac).norm() / len <= 0.05) {
          pts.pop_back();
        }
      }
      pts.push_back(s.pos);
    }
    if (!path.points.empty()) overlay.paths.push_back(std::move(path));
  }
  return overlay;
}

MapOverlay paths_from_trace(const model::Scenario& scenario, std::istream& trace_jsonl) {
  return paths_from_trace(scenario, parse_trace(trace_jsonl));
}

}  // namespace linecrew::viz
