#pragma once
/// \file The Planner interface shared by the greedy heuristic and the exact solver.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::planner {

/// How a planner run ended.
enum class PlanStatus {
  heuristic,            ///< a feasible plan, no optimality claim (greedy)
  optimal,              ///< proven optimal: the objective meets a lower bound of the model
  feasible_time_limit,  ///< stopped by a limit with a feasible plan (see lower_bound / gap)
  infeasible,           ///< proven that no plan of the model covers every task
  no_solution_in_time,  ///< stopped by a limit without any plan
  /// exact: the search of its documented space is complete and no plan of that space beats the
  /// returned one; the model may hold better plans (lower_bound is what is proven for it)
  optimal_in_space,
};

std::string_view to_string(PlanStatus status);

/// A snapshot reported during long searches.
struct Progress {
  double incumbent = 0.0;  ///< best objective so far (infinity when none)
  double lower_bound = 0.0;
  std::uint64_t nodes = 0;
  double elapsed_seconds = 0.0;
};

/// Options common to every planner. Time is injected: `clock` returns seconds from any
/// origin; without one, time limits are not enforced (runs stay reproducible).
struct PlannerOptions {
  std::optional<model::ObjectiveWeights> weights;  ///< overrides the scenario's weights
  double time_limit_seconds = 10.0;                ///< with a `clock`; <= 0: no limit
  std::uint64_t node_limit = 0;                    ///< 0: none
  double gap = 0.0;     ///< relative optimality gap at which to stop (exact)
  bool improve = true;  ///< greedy: run the local-search improvement pass
  std::uint64_t improvement_iterations = 2000;
  std::uint64_t plan_version = 1;  ///< version stamped on the plan
  std::function<double()> clock;   ///< injected time source for limits and statistics
  std::function<void(const Progress&)> progress;   ///< called now and then by long searches
  const battery::BatteryModel* battery = nullptr;  ///< nullptr: the constant-rate default
  /// Control period (s) of the executor that follows the plan; <= 0: none (plans may reach the
  /// reserve exactly; the simulator fills in its agents' period when this is 0). Plans keep
  /// execution_allowance() above every UAV's reserve (docs/planner.md, "Execution allowance"); the
  /// validator still checks the true reserve.
  double control_period = 0.0;

  const battery::BatteryModel& battery_model() const {
    return battery ? *battery : battery::default_battery_model();
  }
};

/// Counters of one planner run.
struct PlannerStats {
  PlanStatus status = PlanStatus::heuristic;
  double objective = 0.0;    ///< evaluate(problem, plan).total with the weights used
  double lower_bound = 0.0;  ///< exact: a lower bound true of every plan of the model; 0 heuristics
  std::uint64_t nodes = 0;   ///< search nodes / insertions tried
  std::uint64_t improvement_moves = 0;
  double elapsed_seconds = 0.0;  ///< measured with options.clock (0 without one)
  bool repaired = false;         ///< incremental repair succeeded (no full replan)
};

/// A plan and how it was found. Unassignable tasks are in plan.unassignable.
struct PlanResult {
  model::Plan plan;
  PlannerStats stats;
};

/// A planner: turns a problem (scenario, open tasks, fleet state) into a plan.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string_view name() const = 0;
  virtual PlanResult plan(const model::Problem& problem, const PlannerOptions& options) = 0;
};

/// Planners by name ("greedy", "exact"); nullptr for an unknown name.
std::unique_ptr<Planner> make_planner(std::string_view name);

}  // namespace linecrew::planner
