// Links against the installed package, plans nothing fancy: lowers a generated scenario and
// validates an empty plan (which must report every task as uncovered).
#include <cstdio>

#include "linecrew/check/validator.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/generator.hpp"

int main() {
  const auto scenario = linecrew::planner::generate_scenario({.uavs = 2, .tasks = 4, .seed = 7});
  const auto problem = linecrew::model::make_problem(scenario);
  const auto violations = linecrew::check::validate(problem, linecrew::model::Plan{});
  std::printf("%zu tasks, %zu violations for an empty plan\n", problem.tasks.size(),
              violations.size());
  return violations.size() == problem.tasks.size() ? 0 : 1;
}
