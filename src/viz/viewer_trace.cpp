// Viewer data of a simulator trace: per-UAV tracks from the state samples, plan versions from
// beacons, links from the watchdog records, workers, and the event log.
#include <algorithm>
#include <map>

#include "linecrew/viz/viewer_data.hpp"
#include "svg_util.hpp"
#include "viewer_tracks.hpp"

namespace linecrew::viz {
namespace {

using nlohmann::json;

/// The map symbol of a sample: agent emergencies and failures first, then the activity.
const char* uav_state(const TraceState& s, const TraceState* next) {
  if (s.bt == "failed") return "failed";
  if (s.bt == "emergency") return "emergency";
  const bool moving = next && (next->pos - s.pos).norm() > 0.01;
  switch (trace_activity(s, next)) {
    case BarKind::travel:
      return "flying";
    case BarKind::inspect:
    case BarKind::monitor:
    case BarKind::deliver:
    case BarKind::tool:
      return "working";
    case BarKind::recharge:
      // land_and_charge covers the flight to the station too.
      return s.landed ? "charging" : (moving ? "flying" : "hovering");
    case BarKind::hover:
      return "hovering";
    case BarKind::wait:
      return "landed";
  }
  return "hovering";
}

std::vector<std::string> uav_order(const model::Scenario& scenario, const TraceData& trace) {
  std::vector<std::string> order;
  for (const auto& uav : scenario.uavs) order.push_back(uav.id);
  for (const auto& s : trace.states) {
    if (std::find(order.begin(), order.end(), s.uav) == order.end()) order.push_back(s.uav);
  }
  return order;
}

std::vector<detail::UavTracks> trace_tracks(const model::Scenario& scenario,
                                            const TraceData& trace) {
  std::vector<detail::UavTracks> tracks;
  std::map<std::string, std::size_t> index;
  for (const auto& id : uav_order(scenario, trace)) {
    index.emplace(id, tracks.size());
    tracks.emplace_back().id = id;
  }
  std::vector<std::vector<const TraceState*>> samples(tracks.size());
  for (const auto& s : trace.states) samples[index.at(s.uav)].push_back(&s);
  for (std::size_t u = 0; u < tracks.size(); ++u) {
    detail::UavTracks& t = tracks[u];
    const auto& list = samples[u];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const TraceState& s = *list[i];
      const TraceState* next = i + 1 < list.size() ? list[i + 1] : nullptr;
      t.pos.add(s.t, {s.pos.x(), s.pos.y(), s.pos.z()});
      t.charge.add(s.t, {s.charge});
      t.state.set(s.t, detail::uav_state_index(uav_state(s, next)));
      t.step.set(s.t, s.kind.empty() ? std::string(s.bt == "failed" ? "none" : "idle") : s.kind);
      t.task.set(s.t, s.task);
      t.tool.set(s.t, s.tool);
      if (!s.bt.empty()) t.tree.set(s.t, s.bt);
      if (!s.active.empty()) t.active.set(s.t, s.active);
    }
  }
  for (const auto& b : trace.beacons) {
    if (const auto it = index.find(b.uav); it != index.end()) {
      tracks[it->second].version.set(b.t, b.version);
    }
  }
  for (auto& t : tracks) t.link.set(trace.first_time, "ok");
  for (const auto& n : trace.notes) {
    const auto it = index.find(n.subject);
    if (it == index.end()) continue;
    if (n.type == "uav_lost") tracks[it->second].link.set(n.t, "lost");
    if (n.type == "uav_back" || n.type == "uav_reconnected") tracks[it->second].link.set(n.t, "ok");
  }
  return tracks;
}

json worker_tracks(const model::Scenario& scenario, const TraceData& trace,
                   const ViewerOptions& options) {
  json workers = json::array();
  for (const auto& w : scenario.world.workers) {
    detail::Track<3> track;
    track.add(std::min(scenario.start_time, trace.first_time),
              {w.position.x(), w.position.y(), w.position.z()});
    for (const auto& r : trace.workers) {
      if (r.worker == w.id) track.add(r.t, {r.pos.x(), r.pos.y(), r.pos.z()});
    }
    const double p = options.position_tolerance;
    workers.push_back(
        {{"id", w.id},
         {"pos", detail::encode<3>(track, detail::simplify<3>(track, {p, p, p}), 2)}});
  }
  return workers;
}

bool is_crew_event(const std::string& kind) {
  return kind == "new_action" || kind == "update_action" || kind == "cancel_action" ||
         kind == "worker_move";
}

std::string crew_text(const TraceNote& n) {
  if (n.kind == "new_action") return "crew asks for " + n.subject;
  if (n.kind == "update_action") return "crew updates " + n.subject;
  if (n.kind == "cancel_action") return "crew cancels " + n.subject;
  return "worker " + n.subject + " starts walking";
}

/// The log line of a note, or nothing for notes the log leaves out (images).
std::optional<json> note_entry(const TraceNote& n) {
  if (n.type == "event") {
    if (is_crew_event(n.kind)) return detail::log_entry(n.t, "crew", "", crew_text(n));
    return detail::log_entry(
        n.t, "fault", n.subject,
        "fault injected: " + n.kind + (n.subject.empty() ? "" : " ") + n.subject);
  }
  if (n.type == "uav_lost") {
    return detail::log_entry(n.t, "fault", n.subject,
                             n.subject + " lost: no beacon within the watchdog timeout");
  }
  if (n.type == "uav_back") return detail::log_entry(n.t, "fault", n.subject, n.subject + " back");
  if (n.type == "uav_reconnected") {
    return detail::log_entry(n.t, "fault", n.subject, n.subject + " heard again");
  }
  if (n.type == "battery_fault") {
    return detail::log_entry(
        n.t, "fault", n.subject,
        "battery fault on " + n.subject + (n.detail.empty() ? "" : " (" + n.detail + ")"));
  }
  if (n.type == "outcome") {
    // A halted step was taken away by a replan or the agent's emergency protocol; a failed one
    // is a controller failure (a fault the retry limit counts).
    return detail::log_entry(
        n.t, n.kind == "failed" ? "fault" : "step", n.subject,
        n.subject + ": step " + n.kind + (n.detail.empty() ? "" : " - " + n.detail));
  }
  if (n.type == "violation")
    return detail::log_entry(n.t, "fault", "", "plan violation: " + n.detail);
  return std::nullopt;
}

std::string replan_text(const TraceReplan& r) {
  std::string text = "replan v" + std::to_string(r.version);
  for (std::size_t k = 0; k < r.triggers.size(); ++k) text += (k ? ", " : " (") + r.triggers[k];
  if (!r.triggers.empty()) text += ")";
  if (r.steps) text += ": " + std::to_string(*r.steps) + " steps";
  if (r.unassignable) text += ", " + std::to_string(*r.unassignable) + " unassignable";
  return text;
}

std::string fate_text(const TraceTaskFate& f) {
  return "task " + f.task + " " + f.fate + (f.reason.empty() ? "" : ": " + f.reason);
}

/// Crew requests, faults, replans, task fates and the end, in time order (at equal times:
/// events and faults, then fates, then the replans they caused).
json trace_log(const TraceData& trace) {
  std::vector<json> entries;
  for (const auto& n : trace.notes) {
    if (auto e = note_entry(n)) entries.push_back(std::move(*e));
  }
  for (const auto& f : trace.fates)
    entries.push_back(detail::log_entry(f.t, "task", "", fate_text(f)));
  for (const auto& r : trace.replans) {
    entries.push_back(detail::log_entry(r.t, "replan", "", replan_text(r)));
  }
  if (trace.end) {
    std::map<std::string, int> count;
    for (const auto& f : trace.end->tasks) {
      ++count[f.fate];
      if (f.fate == "unassignable") {
        entries.push_back(detail::log_entry(trace.end_time, "task", "", fate_text(f)));
      }
    }
    std::string text = "mission ends";
    const char* sep = ": ";
    for (const auto& [fate, n] : count) {
      text += sep + std::to_string(n) + " " + fate;
      sep = ", ";
    }
    entries.push_back(detail::log_entry(trace.end_time, "end", "", text));
  }
  std::stable_sort(entries.begin(), entries.end(), [](const json& a, const json& b) {
    return a[0].get<double>() < b[0].get<double>();
  });
  return entries;
}

json summary_of(const TraceData& trace) {
  if (!trace.end) return nullptr;
  json s = json::object();
  if (trace.end->mission_time) s["mission_time"] = detail::rounded(*trace.end->mission_time, 3);
  if (trace.end->energy_used) s["energy_used"] = detail::rounded(*trace.end->energy_used, 1);
  if (trace.end->distance) s["distance"] = detail::rounded(*trace.end->distance, 1);
  if (trace.end->replans) s["replans"] = *trace.end->replans;
  json fates = json::object();
  for (const auto& f : trace.end->tasks) fates[f.fate] = fates.value(f.fate, 0) + 1;
  s["tasks"] = fates;
  return s;
}

json missing_fields(const model::Scenario& scenario, const TraceData& trace) {
  json missing = json::array();
  if (!scenario.world.workers.empty() && trace.workers.empty()) {
    missing.push_back("worker positions over time (workers stay where the scenario puts them)");
  }
  const bool tree = std::any_of(trace.states.begin(), trace.states.end(),
                                [](const TraceState& s) { return !s.bt.empty(); });
  const bool active = std::any_of(trace.states.begin(), trace.states.end(),
                                  [](const TraceState& s) { return !s.active.empty(); });
  if (!tree) missing.push_back("mission-tree status");
  if (!active) missing.push_back("active mission-tree node");
  if (trace.beacons.empty()) missing.push_back("plan version per UAV (no beacon records)");
  if (!trace.end) missing.push_back("end summary (the trace has no end record)");
  return missing;
}

}  // namespace

json viewer_data(const model::Scenario& scenario, const TraceData& trace,
                 const ViewerOptions& options) {
  GanttChart chart = gantt_from_trace(scenario, trace);
  chart.title = detail::viewer_title(scenario, options) + " - execution";
  std::vector<model::Vec3> extent;
  for (const auto& s : trace.states) extent.push_back(s.pos);
  for (const auto& w : trace.workers) extent.push_back(w.pos);
  json data = detail::page_frame(scenario, chart, extent, options, "trace");
  detail::add_uav_tracks(data, scenario, trace_tracks(scenario, trace), trace.states.size(),
                         options);
  data["workers"] = worker_tracks(scenario, trace, options);
  data["events"] = trace_log(trace);
  data["summary"] = summary_of(trace);
  data["missing"] = missing_fields(scenario, trace);
  return data;
}

}  // namespace linecrew::viz
