// Multi-pass greedy on small problems: never worse than the single pass it starts from, always
// valid, deterministic; problems above the size cap take the single pass unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include "../../src/planner/greedy/engine.hpp"
#include "fixtures.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

/// The plain single pass (construction, then improvement kept only if valid and better),
/// built directly on the engine: the reference the multi-pass planner must never lose to.
struct Single {
  double objective = 0.0;
  bool valid = false;
};

Single single_pass(const model::Problem& problem, const PlannerOptions& options) {
  const auto weights = options.weights.value_or(problem.scenario.weights);
  const auto& battery = options.battery_model();
  greedy::Engine engine(problem, options);
  engine.seed_state();
  engine.plan_queue();
  model::Plan plan = engine.build_plan();
  double objective = check::evaluate(problem, plan, weights, battery).total;
  if (options.improve && options.improvement_iterations > 0) {
    engine.improve();
    model::Plan improved = engine.build_plan();
    const double value = check::evaluate(problem, improved, weights, battery).total;
    if (value < objective && check::validate(problem, improved, battery).empty()) {
      plan = std::move(improved);
      objective = value;
    }
  }
  return {objective, check::validate(problem, plan, battery).empty()};
}

TEST(GreedyMultiPass, NeverWorseThanSinglePassAndValid) {
  GreedyPlanner greedy;
  PlannerOptions options;
  int better = 0;
  int compared = 0;
  for (const auto& [uavs, tasks] :
       {std::pair{2, 4}, std::pair{3, 6}, std::pair{4, 8}, std::pair{3, 12}, std::pair{6, 20}}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      GeneratorOptions g;
      g.uavs = uavs;
      g.tasks = tasks;
      g.seed = seed;
      const auto problem = model::make_problem(generate_scenario(g));
      const auto result = greedy.plan(problem, options);
      const auto violations = check::validate(problem, result.plan, options.battery_model());
      EXPECT_TRUE(violations.empty()) << uavs << "x" << tasks << " seed " << seed;
      EXPECT_DOUBLE_EQ(result.stats.objective, check::evaluate(problem, result.plan).total);
      const Single single = single_pass(problem, options);
      if (!single.valid) continue;
      ++compared;
      EXPECT_LE(result.stats.objective, single.objective)
          << uavs << "x" << tasks << " seed " << seed;
      if (result.stats.objective < single.objective - 1e-9) ++better;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(better, 0);  // the extra passes do find better plans on some instances
}

model::Problem generated(int uavs, int tasks, std::uint64_t seed) {
  GeneratorOptions g;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  return model::make_problem(generate_scenario(g));
}

TEST(GreedyMultiPass, Deterministic) {
  GreedyPlanner greedy;
  PlannerOptions options;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto problem = generated(3, 6, seed);
    const auto a = greedy.plan(problem, options);
    const auto b = greedy.plan(problem, options);
    EXPECT_EQ(io::to_json(a.plan).dump(), io::to_json(b.plan).dump()) << "seed " << seed;
    EXPECT_EQ(a.stats.objective, b.stats.objective);
    EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  }
}

TEST(GreedyMultiPass, LargeProblemsTakeTheSinglePass) {
  GreedyPlanner greedy;
  PlannerOptions options;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto problem = generated(10, 50, seed);
    const auto result = greedy.plan(problem, options);
    const Single single = single_pass(problem, options);
    ASSERT_TRUE(single.valid);
    EXPECT_EQ(result.stats.objective, single.objective);
  }
}

// Long family, 3 UAVs x 3 tasks, makespan only. Seed 5: the first construction gives a relay's
// second half to the UAV a fragment task needed (45.7 % above the exact plan before the
// exclusion passes); seed 18: a short task lands after a long task's pieces on its only capable
// UAV (10.4 %; it takes the one queue order the perturbations missed). Both now match the exact
// planner's optimum.
TEST(GreedyMultiPass, OtherOrdersAndExclusionsReachTheExactPlan) {
  for (const std::uint64_t seed : {5U, 18U}) {
    const auto problem = testing::generated_problem(ScenarioFamily::long_work, 3, 3, seed);
    PlannerOptions options;
    options.weights = model::ObjectiveWeights::makespan_only();
    const auto greedy = GreedyPlanner().plan(problem, options);
    const auto exact = ExactPlanner().plan(problem, options);
    ASSERT_TRUE(check::validate(problem, greedy.plan, options.battery_model()).empty());
    EXPECT_TRUE(greedy.plan.unassignable.empty()) << "seed " << seed;
    EXPECT_LE(greedy.stats.objective, exact.stats.objective * (1 + 1e-9)) << "seed " << seed;
  }
}

// Long family, 3 UAVs x 6 tasks, makespan only. The construction begins fragment work on
// recharged UAVs (the piece ends a few seconds sooner) and leaves them short of charge for the
// next tasks: 9.0 % (seed 1) and 9.0 % (seed 9) above the exact planner's plans, kept in
// tests/data/plans. The pass that begins fragment work with the charge each UAV has reaches
// the first and comes within 1 % of the second.
TEST(GreedyMultiPass, FragmentWorkBegunWithTheChargeLeftReachesTheExactPlan) {
  for (const auto& [seed, within] : {std::pair{1U, 1e-9}, std::pair{9U, 0.01}}) {
    const auto problem = testing::generated_problem(ScenarioFamily::long_work, 3, 6, seed);
    PlannerOptions options;
    options.weights = model::ObjectiveWeights::makespan_only();
    const auto weights = *options.weights;
    const auto reference =
        io::load_plan(std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data" / "plans" /
                      ("long_3x6_seed" + std::to_string(seed) + "_exact_makespan.json"));
    ASSERT_TRUE(check::validate(problem, reference, options.battery_model()).empty());
    const double best = check::evaluate(problem, reference, weights, options.battery_model()).total;
    const auto greedy = GreedyPlanner().plan(problem, options);
    ASSERT_TRUE(check::validate(problem, greedy.plan, options.battery_model()).empty());
    EXPECT_TRUE(greedy.plan.unassignable.empty()) << "seed " << seed;
    EXPECT_LE(greedy.stats.objective, best * (1 + within)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace linecrew::planner
