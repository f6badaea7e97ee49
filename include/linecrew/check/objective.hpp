#pragma once
/// \file The objective: one function, used by every planner and reported for every plan.

#include <string>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::check {

/// The terms of the objective (raw, unweighted) and the weighted total.
struct ObjectiveBreakdown {
  double makespan = 0.0;  ///< seconds from plan start to the end of the last execute step
  double weighted_completion = 0.0;  ///< Σ priority × (completion − arrival) over planned tasks
  double travel_distance = 0.0;      ///< metres
  double type_cost = 0.0;            ///< Σ J1(type, kind) × fragment share
  double interruption = 0.0;         ///< Σ priority of work in progress not continued first (J3)
  double deadline_excess = 0.0;      ///< Σ priority × max(0, completion − deadline)
  double unassigned = 0.0;      ///< Σ priority of tasks left out (unassignable list or missing)
  double crew_shortfall = 0.0;  ///< Σ priority × unfilled slot-seconds of soft-crew tasks
  double total = 0.0;           ///< Σ weight × term
  bool operator==(const ObjectiveBreakdown&) const = default;
};

/// Evaluate `plan` with the problem's scenario weights.
ObjectiveBreakdown evaluate(
    const model::Problem& problem, const model::Plan& plan,
    const battery::BatteryModel& battery = battery::default_battery_model());

/// Evaluate with explicit weights (e.g. ObjectiveWeights::makespan_only()).
ObjectiveBreakdown evaluate(
    const model::Problem& problem, const model::Plan& plan, const model::ObjectiveWeights& weights,
    const battery::BatteryModel& battery = battery::default_battery_model());

/// The weighted sum of a breakdown's raw terms.
double weighted_total(const ObjectiveBreakdown& terms, const model::ObjectiveWeights& weights);

/// J1 cost of one execute fragment: table(type, kind) × length / duration. Planners use it for
/// incremental costs; evaluate() sums it.
double fragment_type_cost(const model::Problem& problem, const model::Uav& uav,
                          const model::Task& task, double length);
/// The same with the table's entry for the UAV's type and the task's kind already looked up
/// (`table_cost`), for callers that ask it for many fragments.
double fragment_type_cost(double table_cost, const model::Task& task, double length);

}  // namespace linecrew::check
