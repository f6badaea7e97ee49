// The smallest useful linecrew program outside the source tree: generate a scenario, plan it
// with the greedy planner, check the plan with the validator and print the objective.
#include <iostream>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/planner.hpp"

int main() {
  using namespace linecrew;
  const model::Scenario scenario = planner::generate_scenario({.uavs = 3, .tasks = 8, .seed = 42});
  const model::Problem problem = model::make_problem(scenario);

  auto greedy = planner::make_planner("greedy");
  const planner::PlanResult result = greedy->plan(problem, {});

  const auto violations = check::validate(problem, result.plan);
  const auto objective = check::evaluate(problem, result.plan);
  std::cout << "tasks: " << problem.tasks.size()
            << ", unassignable: " << result.plan.unassignable.size()
            << ", makespan: " << objective.makespan << " s, objective: " << objective.total
            << ", violations: " << violations.size() << "\n";
  return violations.empty() ? 0 : 1;
}
