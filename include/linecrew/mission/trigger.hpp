#pragma once
/// \file Why mission control plans again: the paper's replan triggers and the ones added since.

#include <string_view>

namespace linecrew::mission {

/// Why a plan was made (`initial` is the first plan). A replan lists every trigger pending
/// when it was made, in the order they arose.
enum class Trigger {
  initial,
  task_finished,     ///< an outcome completed a task (MissionConfig::replan_on_task_finished)
  task_failed,       ///< a controller failure outcome (retried up to MissionConfig::retry_limit)
  new_action,        ///< crew request: a new action
  action_updated,    ///< crew request: an action changed
  action_cancelled,  ///< crew request: an action cancelled
  uav_lost,          ///< watchdog: no beacon for longer than MissionConfig::watchdog_timeout
  uav_back,          ///< a lost UAV is heard again, or an agent back from its own emergency
  battery_fault,     ///< reported charge short of the plan, the plan's rest would cross reserve
  work_released  ///< a lost UAV's unconfirmed work is released (MissionConfig::unconfirmed_hold)
};

/// "initial", "task_finished", ... (the names used in traces and summaries).
std::string_view to_string(Trigger trigger);

}  // namespace linecrew::mission
