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
  double horizon = 600.0;  ///< faults happen in [start + 1, start + horizon]
  int battery_drops = 1;   ///< charge drops of 10–40 % of capacity
  int drain_faults = 0;    ///< drain multiplied by 1.2–2
  int short_dropouts = 1;  ///< shorter than `short_limit`
  int long_dropouts = 1;   ///< longer than `long_limit`
  int uav_failures = 0;    ///< permanent failures (at most uavs − 1)
  int task_failures = 1;   ///< next task command of a UAV fails
  int new_actions = 1;     ///< random inspect actions
  int cancellations = 0;   ///< cancel a scenario action
  int updates = 0;         ///< update a scenario inspect / monitor action (fewer waypoints, times)
  int worker_moves = 0;    ///< a worker walks up to 40 m away at 0.5–1.5 m/s
  int failures_in_dropout = 0;  ///< a UAV fails for good in the middle of a long drop-out
  double short_limit = 3.0;     ///< seconds
  double long_limit = 7.0;      ///< seconds
  double long_max = 60.0;       ///< longest long drop-out
};

/// A random timeline over `scenario` (same options and scenario → same events). A UAV gets at
/// most one drop-out or failure so effects never overlap: a failed UAV has no later drop-out,
/// and drop-outs of one UAV never overlap (a failure in a drop-out is that UAV's one effect).
/// Kinds drawn later in the list do not change the draws of earlier ones.
EventTimeline generate_faults(const model::Scenario& scenario, const FaultOptions& options);

}  // namespace linecrew::sim
