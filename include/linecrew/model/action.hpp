#pragma once
/// \file Actions: what the crew asks the fleet for.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "linecrew/model/geometry.hpp"

namespace linecrew::model {

/// The three kinds of request of the paper.
enum class ActionKind { inspect, monitor, deliver };

std::string_view to_string(ActionKind kind);

/// Inspect a set of waypoints, taking one image per waypoint.
struct InspectRequest {
  std::vector<Vec3> waypoints;
  double time_per_waypoint = 5.0;  ///< seconds of work at each waypoint, > 0
  bool operator==(const InspectRequest&) const = default;
};

/// Keep `crew_size` UAVs around a worker, each at its own viewpoint `standoff` metres away,
/// for `duration` seconds. Members may be relayed.
struct MonitorRequest {
  std::string worker;
  int crew_size = 1;       ///< >= 1
  double standoff = 5.0;   ///< metres, > 0
  double height = 3.0;     ///< viewpoints sit this far above the worker, metres
  double duration = 60.0;  ///< seconds, > 0
  bool operator==(const MonitorRequest&) const = default;
};

/// Bring a tool to a worker and hand it over.
struct DeliverRequest {
  std::string tool;
  std::string worker;
  double handover_time = 5.0;  ///< seconds at the worker, > 0
  bool operator==(const DeliverRequest&) const = default;
};

/// A crew request. A higher `priority` is more important: served earlier, weighs more in the
/// objective. Among equal priorities, earlier `arrival_time` first, then declaration order.
struct Action {
  std::string id;
  double priority = 1.0;           ///< > 0; higher is more important
  double arrival_time = 0.0;       ///< seconds; no work for it may start earlier
  std::optional<double> deadline;  ///< soft deadline, absolute seconds
  std::variant<InspectRequest, MonitorRequest, DeliverRequest> request;
  bool operator==(const Action&) const = default;

  ActionKind kind() const { return static_cast<ActionKind>(request.index()); }
};

}  // namespace linecrew::model
