// The exact planner on long work (issue cases copied into tests/exact/data): fragment rounds,
// parallel fragment pieces, soft crews, early relay cuts with rotation; true statements; the
// time limit bounding the whole run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"

namespace linecrew {
namespace {

std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "exact" / "data" / name;
}

model::Problem load(const std::string& name) {
  return model::make_problem(io::load_scenario(data(name + ".json")));
}

std::string violations_text(const model::Problem& problem, const model::Plan& plan) {
  std::string text;
  for (const auto& v : check::validate(problem, plan)) text += check::describe(v) + "\n";
  return text;
}

planner::PlannerOptions makespan_only() {
  planner::PlannerOptions options;
  options.weights = model::ObjectiveWeights::makespan_only();
  return options;
}

struct Case {
  const char* name;
  double reachable;  ///< makespan of the hand-made valid plan (or the README's figure)
  bool has_plan;
};

class LongWorkCase : public ::testing::TestWithParam<Case> {};

TEST_P(LongWorkCase, ExactCoversEveryTaskNoLaterThanTheValidPlan) {
  const Case c = GetParam();
  const auto problem = load(c.name);
  if (c.has_plan) {
    const auto given = io::load_plan(data(std::string(c.name) + ".valid_plan.json"));
    ASSERT_EQ(violations_text(problem, given), "") << "the case's own plan must be valid";
    EXPECT_NEAR(check::evaluate(problem, given).makespan, c.reachable, 1e-3);
  }
  for (bool seeded : {false, true}) {
    planner::ExactOptions exact_options;
    exact_options.seed_with_greedy = seeded;
    exact_options.evaluate_every_leaf = true;
    planner::ExactPlanner exact(exact_options);
    const auto result = exact.plan(problem, makespan_only());
    const std::string label = std::string(c.name) + (seeded ? " seeded" : " unseeded");
    EXPECT_EQ(violations_text(problem, result.plan), "") << label;
    EXPECT_TRUE(result.plan.unassignable.empty()) << label;
    const auto terms =
        check::evaluate(problem, result.plan, model::ObjectiveWeights::makespan_only());
    EXPECT_LE(terms.makespan, c.reachable + 1e-6) << label;
    EXPECT_NEAR(result.stats.objective, terms.total, 1e-6) << label;
    EXPECT_NE(result.stats.status, planner::PlanStatus::infeasible) << label;
    EXPECT_LE(result.stats.lower_bound, result.stats.objective + 1e-9) << label;
    EXPECT_EQ(exact.last_stats().invalid_leaves, 0u) << label;
    EXPECT_EQ(exact.last_stats().bound_violations, 0u) << label;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, LongWorkCase,
                         ::testing::Values(Case{"soft_crew_always_full", 110.0, false},
                                           Case{"fragment_crew_not_cut", 1830.00000072, true},
                                           Case{"fragment_soft_crew_not_cut", 1830.00000099, true},
                                           Case{"fragment_single_uav", 1830.00000092, true},
                                           Case{"relay_crew_needs_interleaving", 1510.0, true}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ExactStatements, BoundIsTrueOfTheModelNotOnlyOfTheSpace) {
  // With the space too narrow for the task (no rotation: a grid of 1 cut is no grid, and
  // chains of one member cannot relieve anyone), the relay case is left out, yet a valid plan
  // covers it: the planner may not call the problem infeasible nor prove a bound above that
  // plan's objective.
  const auto problem = load("relay_crew_needs_interleaving");
  const auto given = io::load_plan(data("relay_crew_needs_interleaving.valid_plan.json"));
  const double valid =
      check::evaluate(problem, given, model::ObjectiveWeights::makespan_only()).total;
  planner::ExactOptions narrow;
  narrow.seed_with_greedy = false;
  narrow.max_relay_fragments = 1;
  planner::ExactPlanner exact(narrow);
  const auto result = exact.plan(problem, makespan_only());
  EXPECT_EQ(violations_text(problem, result.plan), "");
  EXPECT_NE(result.stats.status, planner::PlanStatus::infeasible);
  EXPECT_NE(result.stats.status, planner::PlanStatus::optimal);
  EXPECT_LE(result.stats.lower_bound, valid + 1e-9);
  ASSERT_EQ(result.plan.unassignable.size(), 1u);
  EXPECT_EQ(result.plan.unassignable[0].reason, model::UnassignableReason::other);
}

TEST(ExactStatements, ProvenOutOfRangeIsInfeasible) {
  // One UAV, a relay task longer than its battery: nobody can relieve it, so no plan of the
  // model holds the task; the statement "infeasible" is then true.
  auto problem = load("fragment_soft_crew_not_cut");
  problem.tasks[0].split = model::SplitPolicy::relay;
  planner::ExactPlanner exact;
  const auto result = exact.plan(problem, makespan_only());
  EXPECT_EQ(result.stats.status, planner::PlanStatus::infeasible);
  ASSERT_EQ(result.plan.unassignable.size(), 1u);
  EXPECT_EQ(result.plan.unassignable[0].reason, model::UnassignableReason::out_of_range);
  EXPECT_EQ(violations_text(problem, result.plan), "");
}

TEST(ExactTimeLimit, InjectedClockBoundsTheWholeRun) {
  // 2 tasks, 9 UAVs, 4 stations: the root's children alone are far more than a second of
  // work. The fake clock advances 1 ms per reading; the run must stop within 10 % + 50 ms of
  // the 1 s limit by that clock, greedy seed included, with a valid plan listing every task
  // it does not place.
  for (const char* name : {"g8uavs_2tasks", "g9uavs_2tasks"}) {
    const auto problem = load(name);
    double now = 0.0;
    planner::PlannerOptions options;
    options.clock = [&now] { return now += 1e-3; };
    options.time_limit_seconds = 1.0;
    const double start = now;
    planner::ExactPlanner exact;
    const auto result = exact.plan(problem, options);
    EXPECT_LE(now - start, 1.1 * 1.0 + 0.05) << name;
    EXPECT_EQ(violations_text(problem, result.plan), "") << name;
    EXPECT_LE(result.stats.lower_bound, result.stats.objective + 1e-9) << name;
  }
}

TEST(ExactTimeLimit, BlockBudgetStopsChildGeneration) {
  const auto problem = load("g9uavs_2tasks");
  planner::ExactOptions options;
  options.block_limit = 5000;
  planner::ExactPlanner exact(options);
  const auto result = exact.plan(problem, {});
  EXPECT_TRUE(exact.last_stats().limit_hit);
  EXPECT_LE(exact.last_stats().blocks_simulated, 5000u + 64u);
  EXPECT_TRUE(result.stats.status == planner::PlanStatus::feasible_time_limit ||
              result.stats.status == planner::PlanStatus::no_solution_in_time);
  EXPECT_EQ(violations_text(problem, result.plan), "");
  std::size_t planned = result.plan.unassignable.size();
  for (const auto& task : problem.tasks) {
    bool found = false;
    for (const auto& u : result.plan.uavs)
      for (const auto& s : u.steps) found = found || s.task == task.id;
    planned += found ? 1 : 0;
  }
  EXPECT_EQ(planned, problem.tasks.size());
}

}  // namespace
}  // namespace linecrew

namespace linecrew {
namespace {

model::Problem long_family(int uavs, int tasks, std::uint64_t seed, double overhead = 0.0,
                           double min_fragment = 0.0) {
  planner::GeneratorOptions g;
  g.family = planner::ScenarioFamily::long_work;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  g.fragment_overhead = overhead;
  g.min_fragment = min_fragment;
  return model::make_problem(planner::generate_scenario(g));
}

TEST(ExactLongFamily, EveryLeafValidOwnCostExactAndNeverWorseThanGreedy) {
  // The constructions of the space (fragment teams, rotation chains) must only build plans the
  // validator accepts and cost them as evaluate() does, at every leaf.
  auto greedy = planner::make_planner("greedy");
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (auto [u, t] : {std::pair{2, 2}, std::pair{2, 3}, std::pair{3, 3}}) {
      const double overhead = seed % 3 == 0 ? 20.0 : 0.0;
      const double min_fragment = seed % 4 == 0 ? 200.0 : 0.0;
      const auto problem = long_family(u, t, seed, overhead, min_fragment);
      const std::string label =
          std::to_string(u) + "x" + std::to_string(t) + " seed " + std::to_string(seed);
      for (bool makespan : {false, true}) {
        planner::PlannerOptions options;
        options.weights =
            makespan ? model::ObjectiveWeights::makespan_only() : problem.scenario.weights;
        options.node_limit = 20000;
        planner::ExactOptions space_only;
        space_only.seed_with_greedy = false;
        space_only.evaluate_every_leaf = true;
        planner::ExactPlanner exact(space_only);
        const auto e = exact.plan(problem, options);
        EXPECT_EQ(violations_text(problem, e.plan), "") << label;
        EXPECT_EQ(exact.last_stats().invalid_leaves, 0u) << label;
        EXPECT_EQ(exact.last_stats().bound_violations, 0u) << label;
        EXPECT_NEAR(e.stats.objective, check::evaluate(problem, e.plan, *options.weights).total,
                    1e-6 * std::max(1.0, e.stats.objective))
            << label;
        const auto g = greedy->plan(problem, options);
        const double greedy_value = check::evaluate(problem, g.plan, *options.weights).total;
        // The model's bound holds for the greedy plan too.
        EXPECT_LE(e.stats.lower_bound, greedy_value + 1e-6) << label;
        planner::ExactPlanner seeded;
        const auto s = seeded.plan(problem, options);
        EXPECT_EQ(violations_text(problem, s.plan), "") << label;
        EXPECT_LE(s.stats.objective, greedy_value + 1e-6) << label;
        if (!exact.last_stats().limit_hit && !seeded.last_stats().limit_hit) {
          EXPECT_LE(s.stats.objective, e.stats.objective + 1e-6) << label;
        }
      }
    }
  }
}

}  // namespace
}  // namespace linecrew

#include "brute_force.hpp"

namespace linecrew {
namespace {

TEST(ExactLongFamily, MatchesBruteForceOnFragmentTeams) {
  // The brute force enumerates fragment teams naively through the timeline (it has no rotation
  // blocks, so relay tasks are turned into fragment tasks here).
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const int tasks = 2;  // three tasks cost the naive enumerator ~10 s each
    auto problem = long_family(2, tasks, seed, seed % 3 == 0 ? 20.0 : 0.0);
    for (auto& task : problem.tasks) {
      if (task.split == model::SplitPolicy::relay) task.split = model::SplitPolicy::fragment;
    }
    if (seed % 2 == 0) problem.scenario.weights = model::ObjectiveWeights::makespan_only();
    planner::ExactOptions space_only;
    space_only.seed_with_greedy = false;
    space_only.evaluate_every_leaf = true;
    planner::ExactPlanner exact(space_only);
    const auto e = exact.plan(problem, {});
    const auto brute = testing::brute_force(problem);
    const std::string label = "seed " + std::to_string(seed);
    EXPECT_EQ(violations_text(problem, e.plan), "") << label;
    EXPECT_NEAR(e.stats.objective, brute.objective, 1e-6 * std::max(1.0, std::abs(brute.objective)))
        << label;
    EXPECT_LE(e.stats.lower_bound, brute.objective + 1e-9) << label;
    EXPECT_EQ(exact.last_stats().bound_violations, 0u) << label;
    ++compared;
  }
  EXPECT_EQ(compared, 16);
}

}  // namespace
}  // namespace linecrew
