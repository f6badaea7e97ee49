// The exact planner takes the greedy seed's proofs (one source of truth for what no plan of the
// model can hold): a task the greedy proves impossible is left out before the search, and the
// status says `infeasible` with the bound that leaving it out costs. A plan of unknown origin is
// not trusted unless asked.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

/// long-u4-t10-s106577 with only its T7: a relay crew of 3 with 4 capable UAVs whose recharge
/// trips cannot take turns (tests/planner/relay_turns_test.cpp).
model::Problem crew_of_three_of_four() {
  GeneratorOptions g;
  g.family = ScenarioFamily::long_work;
  g.uavs = 4;
  g.tasks = 10;
  g.seed = 106577;
  model::Scenario s = generate_scenario(g);
  std::erase_if(s.tasks, [](const model::Task& t) { return t.id != "T7"; });
  return model::make_problem(s);
}

PlannerOptions makespan_only() {
  PlannerOptions options;
  options.weights = model::ObjectiveWeights::makespan_only();
  return options;
}

TEST(ExactIncumbentProofs, GreedySeedsProofMakesTheStatusInfeasibleWithATightBound) {
  const model::Problem problem = crew_of_three_of_four();
  ExactPlanner exact;
  const auto result = exact.plan(problem, makespan_only());
  EXPECT_EQ(result.stats.status, PlanStatus::infeasible);
  ASSERT_EQ(result.plan.unassignable.size(), 1u);
  EXPECT_EQ(result.plan.unassignable[0].reason, model::UnassignableReason::out_of_range);
  EXPECT_NE(result.plan.unassignable[0].detail.find("take turns"), std::string::npos);
  // Leaving the task out is then optimal: the bound meets the plan's cost.
  EXPECT_NEAR(result.stats.lower_bound, result.stats.objective, 1e-9);
  EXPECT_TRUE(check::validate(problem, result.plan).empty());
}

TEST(ExactIncumbentProofs, AGivenIncumbentsReasonsAreNotTakenAsProofsUnlessAsked) {
  const model::Problem problem = crew_of_three_of_four();
  ExactOptions options;
  options.incumbent = GreedyPlanner().plan(problem, makespan_only()).plan;
  ASSERT_EQ(options.incumbent->unassignable.size(), 1u);
  ASSERT_EQ(options.incumbent->unassignable[0].reason, model::UnassignableReason::out_of_range);
  const auto untrusted = ExactPlanner(options).plan(problem, makespan_only());
  EXPECT_NE(untrusted.stats.status, PlanStatus::infeasible);
  options.trust_incumbent_proofs = true;
  const auto trusted = ExactPlanner(options).plan(problem, makespan_only());
  EXPECT_EQ(trusted.stats.status, PlanStatus::infeasible);
}

}  // namespace
}  // namespace linecrew::planner
