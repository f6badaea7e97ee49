// libFuzzer target: any scenario the loader accepts, planned. The greedy planner (and, on tiny
// instances, the exact one) must return a plan the validator accepts, with every task planned
// or listed unassignable, and a finite objective. Anything else — a crash, an invalid plan, an
// exception other than the loader's — is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace {

void require_valid(const linecrew::model::Problem& problem, const linecrew::model::Plan& plan,
                   const char* planner) {
  const auto violations = linecrew::check::validate(problem, plan);
  if (!violations.empty()) {
    std::fprintf(stderr, "%s plan invalid: %s\n", planner,
                 linecrew::check::describe(violations.front()).c_str());
    std::abort();
  }
  if (!std::isfinite(linecrew::check::evaluate(problem, plan).total)) {
    std::fprintf(stderr, "%s plan has a non-finite objective\n", planner);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace linecrew;
  const std::string text(reinterpret_cast<const char*>(data), size);
  model::Problem problem;
  try {
    problem = model::make_problem(io::scenario_from_json(io::parse_json_text(text)));
  } catch (const io::InputError&) {
    return 0;
  } catch (const std::invalid_argument&) {
    return 0;
  }
  // Keep each run short: planning time grows with the fleet and the work.
  if (problem.scenario.uavs.size() > 8 || problem.tasks.size() > 24) return 0;
  planner::PlannerOptions options;
  planner::GreedyPlanner greedy;
  require_valid(problem, greedy.plan(problem, options).plan, "greedy");
  if (problem.scenario.uavs.size() <= 3 && problem.tasks.size() <= 5) {
    options.node_limit = 20000;
    planner::ExactPlanner exact;
    require_valid(problem, exact.plan(problem, options).plan, "exact");
  }
  return 0;
}
