#pragma once
/// \file The numeric tolerances of feasibility: one set of named constants that the validator,
/// the objective and every planner compare with, so that what a planner decides is possible is
/// exactly what the validator accepts.

namespace linecrew::check {

/// Slack of every time and charge comparison the validator makes, seconds / energy units: a
/// value within it of a limit is on the limit (e.g. charge ≥ reserve − kTolerance is enough).
inline constexpr double kTolerance = 1e-6;

/// Margin a planner keeps inside every limit of a step it builds (charge above reserve, arrival
/// before an anchored start, remaining work), smaller than kTolerance so that the rounding a
/// long sequence accumulates never crosses the validator's slack.
inline constexpr double kPlanningMargin = 1e-7;

/// `value` is at least `floor` as the validator sees it.
inline bool at_least(double value, double floor) {
  return value >= floor - kTolerance;
}

/// Whether `done` seconds of work finish a task of `duration` seconds: done ≥ duration −
/// kTolerance. A task whose progress says so is finished whether or not its `finished` flag is
/// set; planners do not plan it and the validator does not ask for it.
inline bool work_finished(double done, double duration) {
  return at_least(done, duration);
}

}  // namespace linecrew::check
