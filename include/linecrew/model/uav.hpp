#pragma once
/// \file UAVs: type, capabilities, speed, tool and battery parameters.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/model/geometry.hpp"

namespace linecrew::model {

/// Battery parameters of one UAV, in abstract energy units (set every rate to 1 for
/// "seconds of flight"). Charge may never fall below `reserve`.
struct BatterySpec {
  double capacity = 100.0;   ///< full charge, > 0
  double reserve = 0.0;      ///< floor the plan must respect, 0 <= reserve < capacity
  double travel_rate = 1.0;  ///< energy per second while travelling
  double hover_rate = 1.0;   ///< energy per second while waiting airborne
  double work_rate = 1.0;    ///< energy per second while executing a task
  double recharge_fixed_time =
      0.0;                     ///< seconds a recharge takes regardless of charge (landing, swap)
  double recharge_rate = 1.0;  ///< energy per second while charging, > 0
  bool operator==(const BatterySpec&) const = default;
};

/// One UAV of the fleet as the scenario declares it (its static description and starting state).
struct Uav {
  std::string id;
  std::string type;  ///< e.g. PhysicalACW, InspectionACW, SafetyACW
  std::vector<std::string>
      capabilities;    ///< at least one of inspect / monitor / deliver, plus user tags
  double speed = 5.0;  ///< cruise speed, m/s, > 0
  Vec3 start_position = Vec3::Zero();
  std::string home_station;              ///< id of its station
  std::optional<std::string> tool;       ///< tool carried at the start
  std::optional<double> initial_charge;  ///< charge at the start; full when absent
  /// On the ground at the start, wherever it is (waits there for free, leaves just in time);
  /// absent: landed when it starts on its home station.
  std::optional<bool> start_landed;
  BatterySpec battery;
  bool operator==(const Uav&) const = default;

  bool has_capability(std::string_view capability) const;
  double start_charge() const { return initial_charge.value_or(battery.capacity); }
};

}  // namespace linecrew::model
