// A node's mission clock (see mission_clock.hpp).
#include "linecrew/dds/mission_clock.hpp"

#include <algorithm>
#include <stdexcept>

namespace linecrew::dds {

MissionClock::MissionClock(double start_time, double time_scale)
    : start_(start_time), scale_(time_scale), last_(start_time) {
  if (!(time_scale > 0.0)) throw std::invalid_argument("dds: time scale must be > 0");
}

void MissionClock::start(double wall) {
  sync(start_, wall);
}

void MissionClock::sync(double mission_time, double wall) {
  offset_ = mission_time - wall * scale_;
  running_ = true;
}

double MissionClock::now(double wall) {
  if (running_) last_ = std::max(last_, offset_ + wall * scale_);
  return last_;
}

double MissionClock::wall_at(double mission_time, double wall) const {
  if (!running_) return wall;
  return std::max(wall, (std::max(mission_time, last_) - offset_) / scale_);
}

}  // namespace linecrew::dds
