#pragma once
/// \file Tasks: the units of work planners allocate.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/model/geometry.hpp"

namespace linecrew::model {

/// What kind of work a task is; indexes the type-suitability (J1) table.
enum class TaskKind { inspect, monitor, deliver };

/// How a task may be cut.
///  - none: one UAV set does it in one go;
///  - relay: consecutive fragments with no gap; at a cut a crew slot may change UAV;
///  - fragment: fragments at any time, by any capable UAVs (each fragment after the first
///    costs `fragment_overhead` seconds of extra work).
enum class SplitPolicy { none, relay, fragment };

std::string_view to_string(TaskKind kind);
std::string_view to_string(SplitPolicy policy);

/// A unit of work at a place. Crew slot k works at `slot_position(k)`.
struct Task {
  std::string id;
  std::string action_id;  ///< the action it was lowered from (its own id for bare tasks)
  TaskKind kind = TaskKind::inspect;
  std::string capability;        ///< capability tag every crew member needs
  Vec3 position = Vec3::Zero();  ///< where the work is (waypoint, worker)
  std::vector<Vec3> viewpoints;  ///< per-slot positions; empty: every slot works at `position`
  double duration = 0.0;         ///< seconds of work, > 0
  int crew_size = 1;             ///< UAVs working at the same time
  bool hard_crew = true;  ///< hard: exactly crew_size; soft: 1..crew_size slots may be filled
  SplitPolicy split = SplitPolicy::none;
  double fragment_overhead =
      0.0;                    ///< extra seconds for each fragment after the first (fragment policy)
  double min_fragment = 0.0;  ///< shortest fragment a planner may create, seconds
  double priority = 1.0;      ///< higher is more important
  double arrival_time = 0.0;  ///< no fragment may start earlier
  std::optional<double> deadline;  ///< soft deadline, absolute seconds
  std::optional<std::string>
      tool;                 ///< tool every crew member must carry; a deliver task hands it over
  std::string worker;       ///< the worker it concerns (monitor, deliver), or empty
  int waypoint_index = -1;  ///< index of the waypoint in its inspect action, or -1
  bool operator==(const Task&) const = default;

  /// Where crew slot `slot` works.
  const Vec3& slot_position(int slot) const {
    return viewpoints.empty() ? position : viewpoints[static_cast<std::size_t>(slot)];
  }
};

}  // namespace linecrew::model
