#pragma once
/// \file Mission control's beacon watchdog: absorbs short drop-outs, declares a UAV lost after
/// the timeout, and notices its return.

#include <cstddef>
#include <vector>

namespace linecrew::mission {

/// What changed for a UAV at one check.
enum class WatchdogChange { none, lost, back };

/// Last beacon time per UAV; a UAV is lost when now − last > timeout.
class BeaconWatchdog {
 public:
  BeaconWatchdog(std::size_t uavs, double timeout, double now);
  /// A beacon of `uav` arrived at `now`; returns `back` when it was lost.
  WatchdogChange heard(std::size_t uav, double now);
  /// Check `uav` at `now`; returns `lost` the first time its silence exceeds the timeout.
  WatchdogChange check(std::size_t uav, double now);
  bool lost(std::size_t uav) const { return lost_[uav]; }
  double last_heard(std::size_t uav) const { return last_[uav]; }
  double timeout() const { return timeout_; }

 private:
  double timeout_;
  std::vector<double> last_;
  std::vector<bool> lost_;
};

}  // namespace linecrew::mission
