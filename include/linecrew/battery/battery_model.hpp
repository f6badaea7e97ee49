#pragma once
/// \file The battery arithmetic behind an interface. Planners, the validator and the
/// simulator all go through a BatteryModel; none re-derives consumption or recharge times.

#include <limits>

#include "linecrew/model/uav.hpp"

namespace linecrew::battery {

/// Energy use and recharge of a UAV. Implementations must be deterministic and monotone
/// (more time never costs less energy), so checking charge at segment ends is enough.
class BatteryModel {
 public:
  virtual ~BatteryModel() = default;
  /// Energy used travelling for `seconds`.
  virtual double travel_energy(const model::Uav& uav, double seconds) const = 0;
  /// Energy used waiting airborne (hovering) for `seconds`.
  virtual double hover_energy(const model::Uav& uav, double seconds) const = 0;
  /// Energy used executing task work for `seconds`.
  virtual double work_energy(const model::Uav& uav, double seconds) const = 0;
  /// Seconds a recharge to full takes when it starts at `charge`.
  virtual double recharge_duration(const model::Uav& uav, double charge) const = 0;
  /// Longest work time `energy` pays for (inverse of work_energy).
  virtual double work_seconds_for(const model::Uav& uav, double energy) const = 0;
  /// Longest hover time `energy` pays for (inverse of hover_energy).
  virtual double hover_seconds_for(const model::Uav& uav, double energy) const = 0;
  /// A bound on how fast recharge_duration falls: the most seconds a recharge is shorter per
  /// unit of charge more that it starts with. Planners use it only to rule out insertions
  /// by bounds, so a model that does not know keeps the default (+inf: nothing is ruled out
  /// by it); a value below the truth could change plans.
  virtual double recharge_seconds_per_charge(const model::Uav& uav) const {
    (void)uav;
    return std::numeric_limits<double>::infinity();
  }
};

/// The constant-rate model of the design note: energy = rate × seconds for travel, airborne
/// wait and work; waiting landed is free; recharge = fixed time + missing charge / rate.
class ConstantRateBattery final : public BatteryModel {
 public:
  double travel_energy(const model::Uav& uav, double seconds) const override;
  double hover_energy(const model::Uav& uav, double seconds) const override;
  double work_energy(const model::Uav& uav, double seconds) const override;
  double recharge_duration(const model::Uav& uav, double charge) const override;
  double work_seconds_for(const model::Uav& uav, double energy) const override;
  double hover_seconds_for(const model::Uav& uav, double energy) const override;
  double recharge_seconds_per_charge(const model::Uav& uav) const override;
};

/// The shared constant-rate instance used when callers pass no model.
const BatteryModel& default_battery_model();

}  // namespace linecrew::battery
