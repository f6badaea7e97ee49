#pragma once
/// \file Seeded random scenarios for tests, benchmarks and `linecrew generate`.

#include <cstdint>

#include "linecrew/model/scenario.hpp"

namespace linecrew::planner {

/// Knobs of the random scenario generator.
struct GeneratorOptions {
  int uavs = 3;
  int tasks = 6;  ///< target number of lowered tasks (actions are added until reached)
  std::uint64_t seed = 1;
  double site_size = 400.0;     ///< side of the square site, metres
  bool tight_batteries = true;  ///< capacities that force recharges and relays
  bool coalitions = true;       ///< monitor actions with crew > 1
  bool tools = true;            ///< deliver actions (PhysicalACW only)
  double arrival_spread = 0.0;  ///< actions arrive uniformly in [0, arrival_spread] seconds
};

/// A random scenario: the paper's three UAV types with mixed capabilities, stations, one or two
/// tool depots, workers, and inspect / monitor (relay, crew 1–3) / deliver actions whose lowered
/// task count is exactly `tasks` (when tasks >= 1). Same options → same scenario, on any platform.
model::Scenario generate_scenario(const GeneratorOptions& options);

}  // namespace linecrew::planner
