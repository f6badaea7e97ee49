#pragma once
/// \file Mission control's view of the mission, published for people and tools (`linecrew
/// fleet`, the launcher): every UAV as reported, every requested task's fate so far.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace linecrew::dds {

/// A UAV as mission control sees it.
enum class UavState { active, lost, emergency, awaiting_plan, unknown };
std::string_view to_string(UavState state);

/// A requested task's fate so far (`open` until it is done, failed, unassignable or cancelled).
enum class TaskFate { open, done, failed, unassignable, cancelled };
std::string_view to_string(TaskFate fate);

/// One UAV's row.
struct UavStatus {
  std::string uav;
  UavState state = UavState::unknown;
  double charge = 0.0;
  std::string current_task;        ///< task of the current step, or empty
  std::string current_kind;        ///< step kind, or "idle"
  std::uint64_t plan_version = 0;  ///< version of the queue it executes
  double last_heard = 0.0;         ///< mission time of its last beacon
  bool operator==(const UavStatus&) const = default;
};

/// One requested task's row.
struct TaskStatus {
  std::string task;
  std::string action;
  TaskFate fate = TaskFate::open;
  std::string reason;        ///< failed / unassignable / cancelled: why
  double finished_at = 0.0;  ///< done: when
  bool operator==(const TaskStatus&) const = default;
};

/// The whole picture at mission time `time`.
struct MissionStatus {
  double time = 0.0;
  std::uint64_t plan_version = 0;  ///< the plan in force
  int replans = 0;                 ///< plans made after the first
  bool resolved = false;           ///< every requested task has its fate (none open)
  std::vector<UavStatus> uavs;
  std::vector<TaskStatus> tasks;
  bool operator==(const MissionStatus&) const = default;
};

}  // namespace linecrew::dds
