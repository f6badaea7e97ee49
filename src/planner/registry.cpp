// Planners by name.
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::heuristic:
      return "heuristic";
    case PlanStatus::optimal:
      return "optimal";
    case PlanStatus::optimal_in_space:
      return "optimal_in_space";
    case PlanStatus::feasible_time_limit:
      return "feasible_time_limit";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::no_solution_in_time:
      return "no_solution_in_time";
  }
  return "?";
}

std::unique_ptr<Planner> make_planner(std::string_view name) {
  if (name == "greedy") return std::make_unique<GreedyPlanner>();
  if (name == "exact") return std::make_unique<ExactPlanner>();
  return nullptr;
}

}  // namespace linecrew::planner
