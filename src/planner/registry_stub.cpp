// TEMPORARY (branch `exact` only): lets this branch link until the greedy branch's
// src/planner/registry.cpp lands. Delete this file at merge.
#include <memory>

#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::heuristic:
      return "heuristic";
    case PlanStatus::optimal:
      return "optimal";
    case PlanStatus::feasible_time_limit:
      return "feasible-time-limit";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::no_solution_in_time:
      return "no-solution-in-time";
  }
  return "?";
}

std::unique_ptr<Planner> make_planner(std::string_view name) {
  if (name == "exact") return std::make_unique<ExactPlanner>();
  return nullptr;
}

}  // namespace linecrew::planner
