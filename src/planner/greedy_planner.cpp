// GreedyPlanner: construction, optional improvement, and the final check through the shared
// validator and objective (never re-derived here).
#include "linecrew/planner/greedy_planner.hpp"

#include "greedy_engine.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"

namespace linecrew::planner {

PlanResult GreedyPlanner::plan(const model::Problem& problem, const PlannerOptions& options) {
  const double t0 = options.clock ? options.clock() : 0.0;
  const model::ObjectiveWeights weights = options.weights.value_or(problem.scenario.weights);
  const auto& battery = options.battery_model();
  PlanResult result;
  std::set<std::string> banned;
  // Safety net: should the validator ever reject a plan, the offending tasks are left out
  // (reported unassignable, reason other) and the plan is rebuilt. Bounded: a few rounds.
  for (int round = 0; round < 4; ++round) {
    detail::Engine engine(problem, options);
    engine.banned = banned;
    engine.seed_state();
    engine.plan_queue();
    model::Plan plan = engine.build_plan();
    double objective = check::evaluate(problem, plan, weights, battery).total;
    std::vector<check::Violation> violations;
    bool checked = false;
    if (options.improve && options.improvement_iterations > 0) {
      engine.improve();
      model::Plan improved = engine.build_plan();
      const double value = check::evaluate(problem, improved, weights, battery).total;
      // Keep the improved plan only if the shared objective and the validator agree.
      if (value < objective) {
        violations = check::validate(problem, improved, battery);
        checked = true;
        if (violations.empty()) {
          plan = std::move(improved);
          objective = value;
        } else {
          checked = false;
        }
      }
    }
    result.stats.nodes += engine.nodes;
    result.stats.improvement_moves += engine.moves;
    if (!checked) violations = check::validate(problem, plan, battery);
    result.plan = std::move(plan);
    result.stats.objective = objective;
    if (violations.empty()) break;
    const std::size_t before = banned.size();
    for (const auto& v : violations) {
      if (!v.task.empty()) banned.insert(v.task);
    }
    if (banned.size() == before) break;  // nothing left to remove: report as is
  }
  result.stats.status = PlanStatus::heuristic;
  result.stats.elapsed_seconds = options.clock ? options.clock() - t0 : 0.0;
  return result;
}

}  // namespace linecrew::planner
