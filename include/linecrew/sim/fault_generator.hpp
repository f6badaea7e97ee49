#pragma once
/// \file Seeded random fault timelines for campaigns.

#include <cstdint>

#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/events.hpp"

namespace linecrew::sim {

/// How many faults of each kind, and when. Drop-outs are drawn either clearly shorter than
/// the agent timeout or clearly longer than the watchdog, so their effect is unambiguous.
struct FaultOptions {
  std::uint64_t seed = 1;
  double horizon = 600.0;    ///< faults happen in [start + 1, start + horizon]
  int battery_drops = 1;     ///< charge drops of 10–40 % of capacity
  int drain_faults = 0;      ///< drain multiplied by 1.2–2
  int short_dropouts = 1;    ///< shorter than `short_limit`
  int long_dropouts = 1;     ///< longer than `long_limit`
  int uav_failures = 0;      ///< permanent failures (at most uavs − 1)
  int task_failures = 1;     ///< next task command of a UAV fails
  int new_actions = 1;       ///< random inspect actions
  int cancellations = 0;     ///< cancel a scenario action
  double short_limit = 3.0;  ///< seconds
  double long_limit = 7.0;   ///< seconds
  double long_max = 60.0;    ///< longest long drop-out
};

/// A random timeline over `scenario` (same options and scenario → same events). A UAV gets at
/// most one drop-out or failure so effects never overlap: a failed UAV has no later drop-out,
/// and drop-outs of one UAV never overlap.
EventTimeline generate_faults(const model::Scenario& scenario, const FaultOptions& options);

}  // namespace linecrew::sim
