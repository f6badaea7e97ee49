// Mission control's beacon watchdog.
#include "linecrew/mission/watchdog.hpp"

namespace linecrew::mission {

BeaconWatchdog::BeaconWatchdog(std::size_t uavs, double timeout, double now)
    : timeout_(timeout), last_(uavs, now), lost_(uavs, false) {}

WatchdogChange BeaconWatchdog::heard(std::size_t uav, double now) {
  last_[uav] = now;
  if (!lost_[uav]) return WatchdogChange::none;
  lost_[uav] = false;
  return WatchdogChange::back;
}

WatchdogChange BeaconWatchdog::check(std::size_t uav, double now) {
  if (lost_[uav] || now - last_[uav] <= timeout_ + 1e-9) return WatchdogChange::none;
  lost_[uav] = true;
  return WatchdogChange::lost;
}

}  // namespace linecrew::mission
