#pragma once
/// \file What a mission achieved: every requested task's fate, energy, distance,
/// replans by trigger, waiting and minimum charges.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/mission/records.hpp"

namespace linecrew::mission {

/// One requested task's end.
struct TaskReport {
  std::string task;
  std::string action;
  TaskFate fate = TaskFate::done;
  std::string reason;        ///< failed / unassignable / cancelled: why
  double finished_at = 0.0;  ///< done: completion time
  int images = 0;            ///< inspect tasks: images taken at its waypoint
  int failures = 0;          ///< controller failures seen
  double monitor_gap =
      0.0;  ///< monitor tasks: slot-seconds with a viewpoint unmanned after the start
};

/// Per-UAV figures. MissionControl::summary fills `uav`, `lost`, and from the beacons it heard
/// `min_charge` (lowest charge reported), `energy_used` (Σ charge decreases between consecutive
/// beacons) and `distance` (Σ straight lines between their positions); the simulator replaces
/// these with what its world measured and fills the rest.
struct UavReport {
  std::string uav;
  double energy_used = 0.0;   ///< consumed (faults' drops not included)
  double fault_energy = 0.0;  ///< removed by injected drops
  double distance = 0.0;      ///< metres flown
  double min_charge = 0.0;    ///< lowest charge reached
  double hover_wait = 0.0;    ///< seconds holding airborne
  double landed_wait = 0.0;   ///< seconds holding landed
  bool lost = false;          ///< lost at the end of the mission
  bool failed = false;        ///< failed permanently (fault or depleted battery)
  bool depleted = false;
  bool faulted = false;  ///< received an injected battery fault
};

/// The whole mission. MissionControl::summary fills the task and plan parts and the beacons'
/// energy and distance; a driver adds what it measured (the simulator: steps, energy,
/// distance, waiting, messages).
struct Summary {
  double start_time = 0.0;
  double end_time = 0.0;      ///< when the simulation stopped
  double mission_time = 0.0;  ///< last task completion − start (0 when none done)
  std::uint64_t steps = 0;
  int tasks_done = 0, tasks_failed = 0, tasks_unassignable = 0, tasks_cancelled = 0;
  std::vector<TaskReport> tasks;  ///< in the order tasks were requested
  std::vector<UavReport> uavs;
  double energy_used = 0.0;
  double distance = 0.0;
  double waiting = 0.0;                 ///< Σ hover_wait + landed_wait
  int replans = 0;                      ///< plans made after the first
  std::map<std::string, int> triggers;  ///< trigger → count (a replan may have several)
  int plan_violations = 0;     ///< validator findings on plans (when SimConfig asks to check)
  std::uint64_t messages = 0;  ///< messages delivered (queues, beacons, outcomes)
  std::uint64_t messages_dropped = 0;
  bool timed_out = false;  ///< stopped by max_time with work left
};

/// The summary as JSON (the `end` line of a trace, `--summary`). A non-finite number in it is a
/// defect: std::logic_error naming the field, never a null, nan or inf in the output.
nlohmann::json to_json(const Summary& summary);
/// A few human-readable lines; ids pass through io::terminal_safe (no raw control characters).
/// Refuses a non-finite number as to_json does.
std::string format_summary(const Summary& summary);

}  // namespace linecrew::mission
