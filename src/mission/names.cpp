// Names of mission control's enumerations (traces, summaries, logs) and record times.
#include <variant>

#include "linecrew/mission/records.hpp"

namespace linecrew::mission {

std::string_view to_string(Trigger trigger) {
  static constexpr std::string_view names[] = {
      "initial",          "task_finished", "task_failed", "new_action",    "action_updated",
      "action_cancelled", "uav_lost",      "uav_back",    "battery_fault", "work_released"};
  return names[static_cast<int>(trigger)];
}

std::string_view to_string(TaskFate fate) {
  static constexpr std::string_view names[] = {"done", "failed", "unassignable", "cancelled"};
  return names[static_cast<int>(fate)];
}

std::string_view to_string(OutcomeUse use) {
  static constexpr std::string_view names[] = {
      "counted", "duplicate", "stale", "closed_task", "not_execute", "unknown_task", "bad_slot"};
  return names[static_cast<int>(use)];
}

std::string_view to_string(UavChange change) {
  static constexpr std::string_view names[] = {"uav_lost", "uav_back", "uav_reconnected"};
  return names[static_cast<int>(change)];
}

double record_time(const MissionRecord& record) {
  return std::visit(
      [](const auto& r) {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, PlanMade>) {
          return r.replan.time;
        } else {
          return r.time;
        }
      },
      record);
}

}  // namespace linecrew::mission
