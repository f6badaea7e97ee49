#pragma once
/// \file The numeric ranges every loader enforces (scenarios, plans, fleet states, event
/// timelines; the JSON Schemas in schemas/ state the same bounds). They keep every number a
/// program derives from an input finite and representable: microsecond times stay exact
/// integers in a double, charges in thousandths stay far from overflow, objectives stay finite,
/// and loops over time axes or steps stay short. docs/model.md lists them per field.

namespace linecrew::io::limits {

/// Absolute times (start_time, arrival_time, deadline, fleet-state time, event times) lie in
/// [-kMaxTime, kMaxTime] s and durations in [0, kMaxTime] s: about 31.7 years, so use a
/// mission epoch (e.g. midnight of the mission day), not Unix time. 1e9 s in microseconds
/// (1e15) is below 2^53, so trace times are exact.
inline constexpr double kMaxTime = 1e9;
/// Plan times (start_time, step start / end / offset / length) lie in [-kMaxPlanTime,
/// kMaxPlanTime] s: they are derived (sums of travel, work and recharge times over many steps),
/// so they get more room than the inputs they come from.
inline constexpr double kMaxPlanTime = 1e15;
/// Every coordinate of a position, and lengths such as tower height and monitor standoff, lie
/// within [-kMaxCoordinate, kMaxCoordinate] m (10 000 km).
inline constexpr double kMaxCoordinate = 1e7;
/// UAV and worker speeds lie in [kMinSpeed, kMaxSpeed] m/s (so a flight across the largest
/// site takes at most ~3.5e10 s, finite).
inline constexpr double kMinSpeed = 1e-3;
inline constexpr double kMaxSpeed = 1e3;
/// Battery capacity, reserve, charge and battery-drop amounts lie in [0, kMaxEnergy] units.
inline constexpr double kMaxEnergy = 1e9;
/// Consumption rates (travel, hover, work) lie in [0, kMaxRate] units per second.
inline constexpr double kMaxRate = 1e6;
/// Recharge rates lie in [kMinRechargeRate, kMaxRechargeRate] units per second (a full
/// recharge of the largest battery takes at most 1e12 s).
inline constexpr double kMinRechargeRate = 1e-3;
inline constexpr double kMaxRechargeRate = 1e9;
/// Priorities lie in (0, kMaxPriority].
inline constexpr double kMaxPriority = 1e6;
/// Objective weights lie in [0, kMaxWeight]; type costs in [0, kMaxTypeCost].
inline constexpr double kMaxWeight = 1e9;
inline constexpr double kMaxTypeCost = 1e6;
/// Drain factors (event drain_factor) lie in (0, kMaxDrainFactor].
inline constexpr double kMaxDrainFactor = 1e3;

}  // namespace linecrew::io::limits
