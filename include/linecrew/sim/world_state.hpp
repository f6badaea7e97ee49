#pragma once
/// \file The simulated world: UAV bodies (position, battery, tool) and workers who may walk.

#include <cstddef>
#include <string>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/scenario.hpp"

namespace linecrew::sim {

/// The physical state of one UAV. The simulated controller moves it and drains its battery.
struct UavBody {
  const model::Uav* spec = nullptr;  ///< points into the simulator's scenario
  model::Vec3 position = model::Vec3::Zero();
  double charge = 0.0;
  bool landed = false;
  bool has_tool = false;
  std::string tool;
  bool alive = true;          ///< false after a permanent failure or a depleted battery
  bool depleted = false;      ///< charge reached zero in the air
  double drain_factor = 1.0;  ///< consumption multiplier (battery faults)
  double fault_energy = 0.0;  ///< energy removed by injected charge drops
  double energy_used = 0.0;   ///< energy consumed flying, hovering and working
  double distance = 0.0;      ///< metres flown
  double min_charge = 0.0;    ///< lowest charge seen
  double hover_wait = 0.0;    ///< seconds holding airborne (waiting)
  double landed_wait = 0.0;   ///< seconds holding landed (waiting at a station)
};

/// A worker; when walking, follows `path` at `speed`.
struct WorkerBody {
  std::string id;
  model::Vec3 position = model::Vec3::Zero();
  std::vector<model::Vec3> path;  ///< remaining points to walk to
  std::size_t next = 0;           ///< index in `path` of the point being walked to
  double speed = 1.0;
};

/// An image taken: which UAV, and where (the take_image target).
struct ImageTaken {
  std::size_t uav = 0;
  model::Vec3 target = model::Vec3::Zero();
};

/// Bodies of the fleet and the workers. Owned by the simulator; controllers act on it.
struct WorldState {
  const model::Scenario* scenario = nullptr;
  const battery::BatteryModel* battery = nullptr;
  std::vector<UavBody> uavs;
  std::vector<WorkerBody> workers;
  std::vector<ImageTaken> images;  ///< images taken since the simulator last drained this list

  /// Bodies at the scenario's start (start position, initial charge and tool; landed when the
  /// UAV starts on a station).
  static WorldState from_scenario(const model::Scenario& scenario,
                                  const battery::BatteryModel& battery);

  /// Index of a UAV / worker by id, or -1.
  int uav_index(const std::string& id) const;
  int worker_index(const std::string& id) const;

  /// Walk every worker for `dt` seconds.
  void advance_workers(double dt);
};

}  // namespace linecrew::sim
