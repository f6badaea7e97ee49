// Mission summary: JSON and a human-readable digest.
#include "linecrew/mission/summary.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "linecrew/io/terminal_text.hpp"

namespace linecrew::mission {

namespace {

/// Every number of a summary is derived from bounded inputs and so finite: a NaN or infinity is
/// a defect, refused (std::logic_error naming the field) rather than printed as null or nan.
void require_finite(const Summary& s) {
  const auto check = [](double value, const std::string& field) {
    if (!std::isfinite(value))
      throw std::logic_error("summary: non-finite " + field + " (" + std::to_string(value) + ")");
  };
  check(s.start_time, "start_time");
  check(s.end_time, "end_time");
  check(s.mission_time, "mission_time");
  check(s.energy_used, "energy_used");
  check(s.distance, "distance");
  check(s.waiting, "waiting");
  for (const auto& t : s.tasks) {
    check(t.finished_at, "finished_at of " + t.task);
    check(t.monitor_gap, "monitor_gap of " + t.task);
  }
  for (const auto& u : s.uavs) {
    for (const auto& [value, name] :
         {std::pair{u.energy_used, "energy_used"}, std::pair{u.fault_energy, "fault_energy"},
          std::pair{u.distance, "distance"}, std::pair{u.min_charge, "min_charge"},
          std::pair{u.hover_wait, "hover_wait"}, std::pair{u.landed_wait, "landed_wait"}})
      check(value, std::string(name) + " of " + u.uav);
  }
}

}  // namespace

nlohmann::json to_json(const Summary& s) {
  require_finite(s);
  using nlohmann::json;
  json tasks = json::array();
  for (const auto& t : s.tasks) {
    json j = {{"task", t.task}, {"action", t.action}, {"fate", std::string(to_string(t.fate))}};
    if (!t.reason.empty()) j["reason"] = t.reason;
    if (t.fate == TaskFate::done) j["finished_at"] = t.finished_at;
    if (t.images) j["images"] = t.images;
    if (t.failures) j["failures"] = t.failures;
    if (t.monitor_gap > 0.0) j["monitor_gap"] = t.monitor_gap;
    tasks.push_back(std::move(j));
  }
  json uavs = json::array();
  for (const auto& u : s.uavs) {
    uavs.push_back({{"uav", u.uav},
                    {"energy_used", u.energy_used},
                    {"fault_energy", u.fault_energy},
                    {"distance", u.distance},
                    {"min_charge", u.min_charge},
                    {"hover_wait", u.hover_wait},
                    {"landed_wait", u.landed_wait},
                    {"lost", u.lost},
                    {"failed", u.failed},
                    {"depleted", u.depleted},
                    {"faulted", u.faulted}});
  }
  json triggers = json::object();
  for (const auto& [name, count] : s.triggers) triggers[name] = count;
  return {{"start_time", s.start_time},
          {"end_time", s.end_time},
          {"mission_time", s.mission_time},
          {"steps", s.steps},
          {"tasks_done", s.tasks_done},
          {"tasks_failed", s.tasks_failed},
          {"tasks_unassignable", s.tasks_unassignable},
          {"tasks_cancelled", s.tasks_cancelled},
          {"tasks", tasks},
          {"uavs", uavs},
          {"energy_used", s.energy_used},
          {"distance", s.distance},
          {"waiting", s.waiting},
          {"replans", s.replans},
          {"triggers", triggers},
          {"plan_violations", s.plan_violations},
          {"messages", s.messages},
          {"messages_dropped", s.messages_dropped},
          {"timed_out", s.timed_out}};
}

std::string format_summary(const Summary& s) {
  require_finite(s);
  std::ostringstream out;
  out << "mission time " << s.mission_time << " s (stopped at " << s.end_time - s.start_time << " s"
      << (s.timed_out ? ", time limit" : "") << ")\n";
  out << "tasks: " << s.tasks_done << " done, " << s.tasks_failed << " failed, "
      << s.tasks_unassignable << " unassignable, " << s.tasks_cancelled << " cancelled\n";
  for (const auto& t : s.tasks)
    if (t.fate != TaskFate::done)
      out << "  " << io::terminal_safe(t.task) << ": " << to_string(t.fate) << " ("
          << io::terminal_safe(t.reason) << ")\n";
  out << "energy " << s.energy_used << ", distance " << s.distance << " m, waiting " << s.waiting
      << " s\n";
  out << "replans " << s.replans << ":";
  for (const auto& [name, count] : s.triggers) out << " " << name << "=" << count;
  out << "\n";
  for (const auto& u : s.uavs) {
    out << "  " << io::terminal_safe(u.uav) << ": min charge " << u.min_charge << ", distance "
        << u.distance << " m" << (u.failed ? ", failed" : "") << (u.lost ? ", lost" : "") << "\n";
  }
  return out.str();
}

}  // namespace linecrew::mission
