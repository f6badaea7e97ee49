// The constant-rate battery model.
#include <algorithm>
#include <limits>

#include "linecrew/battery/battery_model.hpp"

namespace linecrew::battery {
namespace {
double seconds_for(double energy, double rate) {
  if (rate <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, energy) / rate;
}
}  // namespace

double ConstantRateBattery::travel_energy(const model::Uav& uav, double seconds) const {
  return uav.battery.travel_rate * seconds;
}
double ConstantRateBattery::hover_energy(const model::Uav& uav, double seconds) const {
  return uav.battery.hover_rate * seconds;
}
double ConstantRateBattery::work_energy(const model::Uav& uav, double seconds) const {
  return uav.battery.work_rate * seconds;
}
double ConstantRateBattery::recharge_duration(const model::Uav& uav, double charge) const {
  const double missing = std::max(0.0, uav.battery.capacity - charge);
  return uav.battery.recharge_fixed_time + missing / uav.battery.recharge_rate;
}
double ConstantRateBattery::recharge_seconds_per_charge(const model::Uav& uav) const {
  return 1.0 / uav.battery.recharge_rate;  // (the fixed time is spent at any charge)
}
double ConstantRateBattery::work_seconds_for(const model::Uav& uav, double energy) const {
  return seconds_for(energy, uav.battery.work_rate);
}
double ConstantRateBattery::hover_seconds_for(const model::Uav& uav, double energy) const {
  return seconds_for(energy, uav.battery.hover_rate);
}

const BatteryModel& default_battery_model() {
  static const ConstantRateBattery model;
  return model;
}

}  // namespace linecrew::battery
