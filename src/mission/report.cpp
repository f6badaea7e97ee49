// Mission control's summary: every requested task's fate, replans and triggers.
#include <algorithm>
#include <cmath>

#include "mission_state.hpp"

namespace linecrew::mission {
namespace {

double round6(double v) {
  return std::round(v * 1e6) / 1e6;
}

TaskReport report_of(const TaskStatus& t, std::string_view unfinished, Summary& s) {
  TaskReport report;
  report.task = t.task.id;
  report.action = t.task.action_id;
  report.failures = t.failures;
  switch (t.state) {
    case TaskState::done:
      report.fate = TaskFate::done;
      report.finished_at = round6(t.finished_at);
      ++s.tasks_done;
      break;
    case TaskState::failed:
      report.fate = TaskFate::failed;
      report.reason = t.reason;
      ++s.tasks_failed;
      break;
    case TaskState::cancelled:
      report.fate = TaskFate::cancelled;
      report.reason = t.reason;
      ++s.tasks_cancelled;
      break;
    case TaskState::open:
      if (t.unassignable) {
        report.fate = TaskFate::unassignable;
        report.reason = t.unassignable_reason;
        ++s.tasks_unassignable;
      } else {
        report.fate = TaskFate::failed;
        report.reason = std::string(unfinished);
        ++s.tasks_failed;
      }
      break;
  }
  return report;
}

}  // namespace

Summary MissionControl::summary(double now, std::string_view unfinished_reason) const {
  const Impl& m = *impl_;
  Summary s;
  s.start_time = m.scenario.start_time;
  s.end_time = round6(now);
  double last = m.scenario.start_time;
  bool any = false;
  for (const auto& t : m.tasks) {
    s.tasks.push_back(report_of(t, unfinished_reason, s));
    if (t.state == TaskState::done) {
      last = std::max(last, t.finished_at);
      any = true;
    }
  }
  s.mission_time = any ? round6(last - m.scenario.start_time) : 0.0;
  s.replans = m.replans.empty() ? 0 : static_cast<int>(m.replans.size()) - 1;
  for (const auto& r : m.replans)
    for (Trigger t : r.triggers) ++s.triggers[std::string(to_string(t))];
  s.plan_violations = m.plan_violations;
  for (std::size_t i = 0; i < m.uavs.size(); ++i) {
    UavReport u;
    u.uav = m.scenario.uavs[i].id;
    u.lost = lost(i);
    u.min_charge = m.uavs[i].min_charge;
    u.energy_used = m.uavs[i].energy_used;
    u.distance = m.uavs[i].distance;
    s.energy_used += u.energy_used;
    s.distance += u.distance;
    s.uavs.push_back(std::move(u));
  }
  return s;
}

}  // namespace linecrew::mission
