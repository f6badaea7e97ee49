#pragma once
/// \file The static world: charging stations, tool depots and workers.

#include <string>
#include <vector>

#include "linecrew/model/geometry.hpp"

namespace linecrew::model {

/// A charging spot. UAVs recharge only at stations; waiting landed at one costs no energy.
struct Station {
  std::string id;
  Vec3 position = Vec3::Zero();
  bool operator==(const Station&) const = default;
};

/// A place where tools are picked up and dropped off. Each tool lives at exactly one depot,
/// which holds an unlimited supply of it (a delivered tool does not empty the depot).
struct ToolDepot {
  std::string id;
  Vec3 position = Vec3::Zero();
  std::vector<std::string> tools;  ///< ids of the tools kept here
  bool operator==(const ToolDepot&) const = default;
};

/// A human on the site whom UAVs monitor or deliver to. Planners plan with the position they know.
struct Worker {
  std::string id;
  Vec3 position = Vec3::Zero();
  bool operator==(const Worker&) const = default;
};

/// Optional scenery used for pictures and realistic sites: a tower with its top height.
struct Tower {
  std::string id;
  Vec3 position = Vec3::Zero();  ///< foot of the tower
  double height = 20.0;          ///< metres
  bool operator==(const Tower&) const = default;
};

/// A wire between two towers (scenery only; planners ignore it).
struct Wire {
  std::string from_tower;
  std::string to_tower;
  bool operator==(const Wire&) const = default;
};

/// Everything that does not fly.
struct World {
  std::vector<Station> stations;
  std::vector<ToolDepot> depots;
  std::vector<Worker> workers;
  std::vector<Tower> towers;
  std::vector<Wire> wires;
  bool operator==(const World&) const = default;

  const Station* find_station(const std::string& id) const;
  const Worker* find_worker(const std::string& id) const;
  /// The depot that keeps `tool`, or nullptr when no depot has it.
  const ToolDepot* depot_of_tool(const std::string& tool) const;
  /// The station nearest to `p` (nullptr when there are none); ties go to the first listed.
  const Station* nearest_station(const Vec3& p) const;
};

}  // namespace linecrew::model
