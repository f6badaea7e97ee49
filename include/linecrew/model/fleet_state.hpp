#pragma once
/// \file The fleet's actual state, for planning from the middle of a mission.

#include <optional>
#include <string>
#include <vector>

#include "linecrew/model/geometry.hpp"

namespace linecrew::model {

/// Where one UAV is and what it is doing at the state's time.
struct UavState {
  std::string uav;
  Vec3 position = Vec3::Zero();
  double charge = 0.0;
  std::optional<std::string> tool;  ///< carried tool
  bool available = true;            ///< false: lost or failed; planners give it nothing
  bool landed = false;              ///< landed at a station (leaves just in time, waits for free)
  double ready_time = 0.0;          ///< earliest time it can start travelling (>= state time)
  std::optional<std::string> current_task;  ///< task it is executing now (work in progress)
  int current_slot = 0;                     ///< crew slot of `current_task`
  bool operator==(const UavState&) const = default;
};

/// How much of a task is done. `done` is seconds of the task's work completed (for crew
/// tasks, the offset every slot has reached).
struct TaskProgress {
  std::string task;
  double done = 0.0;
  bool finished = false;
  bool operator==(const TaskProgress&) const = default;
};

/// The fleet at one instant.
struct FleetState {
  double time = 0.0;
  std::vector<UavState> uavs;
  std::vector<TaskProgress> progress;  ///< tasks absent here have no work done
  bool operator==(const FleetState&) const = default;

  const UavState* find(const std::string& uav) const;
  const TaskProgress* progress_of(const std::string& task) const;
  /// Seconds of work done on `task` (0 when unknown).
  double done(const std::string& task) const;
  bool finished(const std::string& task) const;
};

}  // namespace linecrew::model
