#pragma once
/// \file Seeded random scenarios for tests, benchmarks and `linecrew generate`.

#include <cstdint>
#include <optional>
#include <string_view>

#include "linecrew/model/scenario.hpp"

namespace linecrew::planner {

/// Which kind of random scenario to make.
///  - standard: the paper's site (stations, depots, workers; inspect / monitor / deliver
///    actions, tight or loose batteries);
///  - long_work: long monitoring and repair jobs (420, 1500, 3000 s) on 1200 flight-second
///    batteries with a fixed 300 s recharge, the shape of the battery-constrained multi-robot
///    task-allocation benchmarks (docs/planner.md, "Generator families").
enum class ScenarioFamily { standard, long_work };

/// "standard" or "long".
std::string_view to_string(ScenarioFamily family);
/// The family named `name` ("standard", "long"); nullopt for any other name.
std::optional<ScenarioFamily> scenario_family_from_string(std::string_view name);

/// Knobs of the random scenario generator.
struct GeneratorOptions {
  int uavs = 3;
  int tasks = 6;  ///< target number of lowered tasks (actions are added until reached)
  std::uint64_t seed = 1;
  double site_size = 400.0;     ///< standard: side of the square site, metres
  bool tight_batteries = true;  ///< standard: capacities that force recharges and relays
  bool coalitions = true;       ///< standard: monitor actions with crew > 1
  bool tools = true;            ///< standard: deliver actions (PhysicalACW only)
  double arrival_spread = 0.0;  ///< actions / tasks arrive uniformly in [0, arrival_spread] s
  ScenarioFamily family = ScenarioFamily::standard;
  double fragment_overhead = 0.0;  ///< long_work: `fragment_overhead` of every fragment task
  double min_fragment = 0.0;       ///< long_work: `min_fragment` of every fragment task
};

/// A random scenario of `options.family`. Same options → same scenario, on any platform.
///
/// standard: the paper's three UAV types with mixed capabilities, stations, one or two tool
/// depots, workers, and inspect / monitor (relay, crew 1–3) / deliver actions whose lowered
/// task count is exactly `tasks` (when tasks >= 1).
///
/// long_work: `uavs` UAVs of three types (PhysicalACW, InspectionACW, SafetyACW, drawn
/// uniformly), 5 m/s, battery 1200 flight-seconds (every rate 1) with 0, 300 or 600 already
/// used, a fixed 300 s recharge, reserve = the longest station–task flight; one station near
/// the origin; starts on the ground away from it, x ∈ [−100, 100], y ∈ [−150, 150]; `tasks`
/// bare tasks at x ∈ [−100, 100], y ∈ [−150, 150], z ∈ [0, 5], each with a random non-empty
/// set of compatible types (capability tag `fits:` + type letters, e.g. `fits:PS`), split none
/// (420 s) / relay / fragment uniformly (relay and fragment 420, 1500 or 3000 s), crew N
/// uniform in 1..compatible UAVs (one less for relays longer than a battery), crew hard, soft
/// or unspecified uniformly (unspecified: crew 1, split fragment).
model::Scenario generate_scenario(const GeneratorOptions& options);

}  // namespace linecrew::planner
