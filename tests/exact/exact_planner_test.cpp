#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "brute_force.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew {
namespace {

model::Problem generated(int uavs, int tasks, std::uint64_t seed, bool tight = true,
                         double spread = 0.0) {
  planner::GeneratorOptions g;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  g.tight_batteries = tight;
  g.arrival_spread = spread;
  return model::make_problem(planner::generate_scenario(g));
}

std::string violations_text(const model::Problem& problem, const model::Plan& plan) {
  std::string text;
  for (const auto& v : check::validate(problem, plan)) text += check::describe(v) + "\n";
  return text;
}

void expect_same_optimum(const model::Problem& problem, const std::string& label) {
  // The brute force enumerates exactly the documented space; a greedy seed may lie outside it
  // (landed waits, late starts) and beat it, so compare the unseeded search.
  planner::ExactOptions space_only;
  space_only.seed_with_greedy = false;
  space_only.evaluate_every_leaf = true;  // checks the own cost against evaluate() everywhere
  planner::ExactPlanner exact(space_only);
  const auto result = exact.plan(problem, {});
  const auto brute = testing::brute_force(problem);
  EXPECT_EQ(violations_text(problem, result.plan), "") << label;
  EXPECT_NEAR(result.stats.objective, check::evaluate(problem, result.plan).total, 1e-9) << label;
  EXPECT_NEAR(result.stats.objective, brute.objective,
              1e-6 * std::max(1.0, std::abs(brute.objective)))
      << label;
  EXPECT_NE(result.stats.status, planner::PlanStatus::feasible_time_limit) << label;
  EXPECT_NE(result.stats.status, planner::PlanStatus::no_solution_in_time) << label;
  // The search proves its space's optimum; the reported bound is one of the model (≤ it).
  EXPECT_NEAR(exact.last_stats().space_bound, result.stats.objective, 1e-9) << label;
  EXPECT_LE(result.stats.lower_bound, brute.objective + 1e-9) << label;
  EXPECT_EQ(exact.last_stats().invalid_leaves, 0u) << label;
  EXPECT_EQ(exact.last_stats().bound_violations, 0u) << label;
}

TEST(ExactPlanner, MatchesBruteForceOnTinyInstances) {
  int count = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    expect_same_optimum(generated(2, 3, seed), "2x3 seed " + std::to_string(seed));
    expect_same_optimum(generated(2, 3, 1000 + seed, seed % 2 == 0, 120.0),
                        "2x3 spread seed " + std::to_string(1000 + seed));
    count += 2;
  }
  EXPECT_EQ(count, 300);
}

TEST(ExactPlanner, MatchesBruteForceWithThreeUavs) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    expect_same_optimum(generated(3, 3, 500 + seed), "3x3 seed " + std::to_string(500 + seed));
  }
}

TEST(ExactPlanner, MatchesBruteForceOnSmallMakespanOnly) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    auto problem = generated(2, 3, 2000 + seed);
    problem.scenario.weights = model::ObjectiveWeights::makespan_only();
    expect_same_optimum(problem, "makespan-only seed " + std::to_string(2000 + seed));
  }
}

TEST(ExactPlanner, NotWorseThanGreedyAndBothValid) {
  auto greedy = planner::make_planner("greedy");
  if (!greedy) GTEST_SKIP() << "greedy planner not available in this build";
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    for (auto [u, t] : {std::pair{2, 4}, std::pair{3, 5}}) {
      const auto problem = generated(u, t, seed);
      const auto g = greedy->plan(problem, {});
      planner::ExactPlanner exact;
      const auto e = exact.plan(problem, {});
      EXPECT_EQ(violations_text(problem, g.plan), "") << "greedy seed " << seed;
      EXPECT_EQ(violations_text(problem, e.plan), "") << "exact seed " << seed;
      EXPECT_LE(e.stats.objective, check::evaluate(problem, g.plan).total + 1e-9)
          << "seed " << seed;
    }
  }
}

TEST(ExactPlanner, NeverWorseThanAGivenIncumbent) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto problem = generated(2, 4, seed);
    // A valid but poor incumbent: the brute-force optimum of a sub-problem is not at hand, so
    // use the exact plan of the makespan-only weights (optimal for other weights, not ours).
    auto other = problem;
    other.scenario.weights = model::ObjectiveWeights::makespan_only();
    planner::ExactPlanner first;
    const auto seed_plan = first.plan(other, {}).plan;
    ASSERT_EQ(violations_text(problem, seed_plan), "");
    planner::ExactOptions options;
    options.incumbent = seed_plan;
    planner::ExactPlanner exact(options);
    const auto result = exact.plan(problem, {});
    EXPECT_TRUE(exact.last_stats().incumbent_used);
    EXPECT_EQ(violations_text(problem, result.plan), "");
    EXPECT_LE(result.stats.objective, check::evaluate(problem, seed_plan).total + 1e-9);
    // The search's own optimum does not depend on the first incumbent; the answer is the
    // better of it and the incumbent (a greedy plan may lie outside the searched space).
    planner::ExactOptions unseeded_options;
    unseeded_options.seed_with_greedy = false;
    planner::ExactPlanner unseeded(unseeded_options);
    const double own = unseeded.plan(problem, {}).stats.objective;
    EXPECT_NEAR(result.stats.objective, std::min(own, check::evaluate(problem, seed_plan).total),
                1e-6);
    planner::ExactPlanner plain;
    planner::GreedyPlanner greedy;
    EXPECT_NEAR(plain.plan(problem, {}).stats.objective,
                std::min(own, greedy.plan(problem, {}).stats.objective), 1e-6);
  }
}

TEST(ExactPlanner, StrandedUavsAreSentToAStation) {
  // Every UAV airborne 300 m up with its reserve plus half the energy of the flight to the
  // nearest station: each must fly home first, used or not, and the plan must say so.
  auto problem = generated(2, 3, 5);
  for (auto& state : problem.state.uavs) {
    const model::Uav& uav = *problem.scenario.find_uav(state.uav);
    state.landed = false;
    state.position += model::Vec3(0, 0, 300);
    double nearest = 1e18;
    for (const auto& station : problem.scenario.world.stations)
      nearest = std::min(nearest, model::distance(state.position, station.position));
    state.charge = uav.battery.reserve + 0.5 * uav.battery.travel_rate * nearest / uav.speed;
  }
  planner::ExactOptions options;
  options.seed_with_greedy = false;
  planner::ExactPlanner exact(options);
  const auto result = exact.plan(problem, {});
  EXPECT_EQ(violations_text(problem, result.plan), "");
  ASSERT_EQ(result.plan.uavs.size(), problem.state.uavs.size());
  for (const auto& uav_plan : result.plan.uavs)
    EXPECT_EQ(uav_plan.steps.front().kind, model::StepKind::recharge) << uav_plan.uav;
}

TEST(ExactPlanner, InvalidIncumbentIsIgnored) {
  const auto problem = generated(2, 3, 7);
  model::Plan bogus;
  bogus.uavs.push_back({"nobody", {}});
  planner::ExactOptions options;
  options.incumbent = bogus;
  planner::ExactPlanner exact(options);
  const auto result = exact.plan(problem, {});
  EXPECT_FALSE(exact.last_stats().incumbent_used);
  EXPECT_EQ(violations_text(problem, result.plan), "");
}

TEST(ExactPlanner, NodeLimitGivesValidPlanAndBound) {
  const auto problem = generated(3, 6, 1);
  planner::PlannerOptions options;
  options.node_limit = 50;
  planner::ExactPlanner exact;
  const auto result = exact.plan(problem, options);
  EXPECT_TRUE(exact.last_stats().limit_hit);
  EXPECT_TRUE(result.stats.status == planner::PlanStatus::feasible_time_limit ||
              result.stats.status == planner::PlanStatus::no_solution_in_time);
  EXPECT_LE(result.stats.lower_bound, result.stats.objective + 1e-9);
  EXPECT_EQ(violations_text(problem, result.plan), "");
  // The bound is a true bound: the full search's optimum is not below it.
  planner::ExactPlanner full;
  const auto best = full.plan(problem, {});
  EXPECT_GE(best.stats.objective, result.stats.lower_bound - 1e-6);
  EXPECT_LE(best.stats.objective, result.stats.objective + 1e-9);
}

TEST(ExactPlanner, TimeLimitUsesInjectedClock) {
  const auto problem = generated(4, 8, 3);
  double now = 0.0;
  planner::PlannerOptions options;
  options.clock = [&now] { return now += 0.01; };  // every call advances 10 ms
  options.time_limit_seconds = 1.0;
  int reports = 0;
  options.progress = [&reports](const planner::Progress&) { ++reports; };
  planner::ExactPlanner exact;
  const auto result = exact.plan(problem, options);
  EXPECT_TRUE(exact.last_stats().limit_hit);
  EXPECT_GT(reports, 0);
  EXPECT_EQ(violations_text(problem, result.plan), "");
}

TEST(ExactPlanner, TasksTheTimeLimitStoppedBeforeAreListedAsTimeLimit) {
  // Without a seed and with a clock past the limit at once, the search stops before its first
  // leaf: the fallback leaves every task out, for the time limit (as the greedy says it).
  const auto problem = generated(2, 3, 7);
  double now = 0.0;
  planner::PlannerOptions options;
  options.clock = [&now] { return now += 5.0; };
  options.time_limit_seconds = 1.0;
  planner::ExactOptions exact_options;
  exact_options.seed_with_greedy = false;
  planner::ExactPlanner exact(exact_options);
  const auto result = exact.plan(problem, options);
  EXPECT_EQ(violations_text(problem, result.plan), "");
  ASSERT_EQ(result.plan.unassignable.size(), problem.tasks.size());
  for (const auto& u : result.plan.unassignable) {
    EXPECT_EQ(u.reason, model::UnassignableReason::time_limit) << u.task;
    EXPECT_NE(u.detail.find("time limit of 1 s"), std::string::npos) << u.detail;
  }
}

TEST(ExactPlanner, GapStopsEarlyWithHonestBound) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto problem = generated(3, 6, seed);
    planner::PlannerOptions options;
    options.gap = 0.10;
    planner::ExactPlanner gapped;
    const auto g = gapped.plan(problem, options);
    planner::ExactPlanner full;
    const auto f = full.plan(problem, {});
    // Stopping at gap G proves (incumbent − bound) / incumbent ≤ G, so incumbent ≤ opt / (1 − G).
    EXPECT_LE(g.stats.objective, f.stats.objective / (1.0 - 0.10) + 1e-6);
    // The gap is proven over the searched space; the model's bound is the root bound.
    EXPECT_LE(planner::relative_gap(g.stats.objective, gapped.last_stats().space_bound),
              0.10 + 1e-9);
    EXPECT_LE(g.stats.lower_bound, gapped.last_stats().space_bound + 1e-9);
    EXPECT_LE(g.stats.lower_bound, f.stats.objective + 1e-6);
    EXPECT_LE(g.stats.nodes, f.stats.nodes);
  }
}

TEST(ExactPlanner, DeterministicWithoutTimeLimit) {
  const auto problem = generated(3, 6, 4);
  planner::ExactPlanner a;
  planner::ExactPlanner b;
  const auto ra = a.plan(problem, {});
  const auto rb = b.plan(problem, {});
  EXPECT_EQ(ra.plan, rb.plan);
  EXPECT_EQ(ra.stats.nodes, rb.stats.nodes);
}

TEST(ExactPlanner, RegisteredAsExact) {
  auto planner = planner::make_planner("exact");
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "exact");
}

TEST(ExactPlanner, ProgressLine) {
  planner::Progress p{812.4, 790.1, 12345, 3.2};
  EXPECT_EQ(planner::format_progress(p),
            "nodes 12345  incumbent 812.4  bound 790.1  gap 2.74%  3.2 s");
  p.incumbent = std::numeric_limits<double>::infinity();
  EXPECT_EQ(planner::format_progress(p), "nodes 12345  incumbent none  bound 790.1  3.2 s");
}

}  // namespace
}  // namespace linecrew
