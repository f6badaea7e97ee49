// The greedy planner's time limit bounds the whole run, construction included (issue 16 item 6).
// Time is a fake injected clock that advances by a fixed step at every reading: deterministic,
// nothing here is timed.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "fixtures.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/replanning.hpp"

namespace linecrew::planner {
namespace {

model::Scenario scenario(int uavs, int tasks, std::uint64_t seed,
                         ScenarioFamily family = ScenarioFamily::standard) {
  GeneratorOptions g;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  g.family = family;
  return generate_scenario(g);
}

model::Problem generated(int uavs, int tasks, std::uint64_t seed,
                         ScenarioFamily family = ScenarioFamily::standard) {
  return model::make_problem(scenario(uavs, tasks, seed, family));
}

/// A clock that advances `step` seconds at every reading, and the readings' count.
struct FakeClock {
  double now = 0.0;
  double step = 1e-3;
  int readings = 0;
  std::function<double()> function() {
    return [this] {
      ++readings;
      return now += step;
    };
  }
};

std::string violations_text(const model::Problem& problem, const model::Plan& plan) {
  std::string text;
  for (const auto& v : check::validate(problem, plan)) text += check::describe(v) + "\n";
  return text;
}

std::set<std::string> executed(const model::Plan& plan) {
  std::set<std::string> ids;
  for (const auto& u : plan.uavs)
    for (const auto& s : u.steps)
      if (s.kind == model::StepKind::execute) ids.insert(s.task);
  return ids;
}

/// Every task is executed or listed unassignable, never both, never neither.
void expect_no_task_lost(const model::Problem& problem, const model::Plan& plan) {
  const auto placed = executed(plan);
  std::set<std::string> listed;
  for (const auto& u : plan.unassignable) {
    EXPECT_TRUE(listed.insert(u.task).second) << u.task << " listed twice";
    EXPECT_EQ(placed.count(u.task), 0u) << u.task << " both placed and listed";
  }
  for (const auto& t : problem.tasks)
    EXPECT_TRUE(placed.count(t.id) + listed.count(t.id) == 1) << t.id << " lost";
}

std::size_t count_time_limit(const model::Plan& plan) {
  std::size_t n = 0;
  for (const auto& u : plan.unassignable) {
    if (u.reason != model::UnassignableReason::time_limit) continue;
    ++n;
    EXPECT_NE(u.detail.find("time limit"), std::string::npos) << u.detail;
  }
  return n;
}

TEST(GreedyTimeLimit, CutsConstructionHalfWayWithAValidPlanListingTheRest) {
  // 60 tasks, one clock reading per task tried at 1 ms each: a 30 ms limit stops construction
  // near the middle of the queue.
  const auto problem = generated(10, 60, 3);
  for (const bool improve : {true, false}) {
    FakeClock clock;
    PlannerOptions options;
    options.improve = improve;
    options.clock = clock.function();
    options.time_limit_seconds = 0.030;
    const PlanResult r = GreedyPlanner().plan(problem, options);
    EXPECT_EQ(violations_text(problem, r.plan), "");
    expect_no_task_lost(problem, r.plan);
    const std::size_t cut = count_time_limit(r.plan);
    EXPECT_GT(cut, 10u);
    EXPECT_LT(cut, 50u);
    EXPECT_GT(executed(r.plan).size(), 10u);
    EXPECT_EQ(r.stats.status, PlanStatus::feasible_time_limit);
    // Within 10 % + 50 ms of the limit by the injected clock, final checks included.
    EXPECT_LE(clock.now, 1.1 * 0.030 + 0.05);
    EXPECT_NEAR(r.stats.elapsed_seconds, clock.now - clock.step, 1e-12);
  }
}

TEST(GreedyTimeLimit, GenerousLimitGivesTheSamePlanAsNoLimit) {
  struct Case {
    int uavs, tasks;
    std::uint64_t seed;
    ScenarioFamily family;
  };
  // 3 x 12 takes the small-problem extra passes; the long family its fragment constructions.
  for (const Case c :
       {Case{3, 12, 2, ScenarioFamily::standard}, Case{10, 50, 3, ScenarioFamily::standard},
        Case{30, 200, 5, ScenarioFamily::standard}, Case{10, 50, 7, ScenarioFamily::long_work}}) {
    const auto problem = generated(c.uavs, c.tasks, c.seed, c.family);
    const PlanResult unlimited = GreedyPlanner().plan(problem, {});
    FakeClock clock;
    PlannerOptions options;
    options.clock = clock.function();
    options.time_limit_seconds = 1e9;
    const PlanResult limited = GreedyPlanner().plan(problem, options);
    EXPECT_EQ(limited.plan, unlimited.plan) << c.uavs << "x" << c.tasks;
    EXPECT_EQ(limited.stats.status, PlanStatus::heuristic);
    EXPECT_EQ(count_time_limit(limited.plan), 0u);
    EXPECT_GT(clock.readings, c.tasks);  // the clock was read during construction
    // A limit <= 0 is no limit, clock or not.
    FakeClock clock0;
    options.clock = clock0.function();
    options.time_limit_seconds = 0.0;
    EXPECT_EQ(GreedyPlanner().plan(problem, options).plan, unlimited.plan);
  }
}

TEST(GreedyTimeLimit, TinyLimitListsEveryTaskWithAValidEmptyPlan) {
  const auto problem = generated(10, 50, 3);
  FakeClock clock;
  PlannerOptions options;
  options.clock = clock.function();
  options.time_limit_seconds = 1e-9;
  const PlanResult r = GreedyPlanner().plan(problem, options);
  EXPECT_EQ(violations_text(problem, r.plan), "");
  EXPECT_TRUE(executed(r.plan).empty());
  EXPECT_EQ(r.plan.unassignable.size(), problem.tasks.size());
  EXPECT_EQ(count_time_limit(r.plan), problem.tasks.size());
  expect_no_task_lost(problem, r.plan);
  EXPECT_EQ(r.stats.status, PlanStatus::feasible_time_limit);
}

TEST(GreedyTimeLimit, ImprovementGetsNoFreshLimitOfItsOwn) {
  // A clock frozen at 0 for construction's readings (one at the start, one per task), then a
  // second per reading: the limit of 0.5 s passes at the improvement pass's first reading.
  // Improvement must stop there (before, it measured a fresh 0.5 s from its own start).
  const auto problem = generated(10, 50, 3);
  const int construction = static_cast<int>(problem.tasks.size()) + 1;
  PlannerOptions options;
  const PlanResult unlimited = GreedyPlanner().plan(problem, options);
  ASSERT_GT(unlimited.stats.improvement_moves, 0u);  // improvement has work to do here
  options.improve = false;
  const PlanResult constructed = GreedyPlanner().plan(problem, options);

  int readings = 0;
  options.improve = true;
  options.clock = [&readings, construction] {
    ++readings;
    return readings <= construction ? 0.0 : static_cast<double>(readings - construction);
  };
  options.time_limit_seconds = 0.5;
  const PlanResult r = GreedyPlanner().plan(problem, options);
  EXPECT_EQ(violations_text(problem, r.plan), "");
  EXPECT_EQ(count_time_limit(r.plan), 0u);
  EXPECT_EQ(r.stats.status, PlanStatus::heuristic);
  EXPECT_EQ(r.stats.improvement_moves, 0u);
  EXPECT_EQ(r.plan, constructed.plan);
  EXPECT_EQ(readings, construction + 2);  // improvement's first check and the final elapsed
}

TEST(GreedyTimeLimit, RepairOutOfTimeKeepsThePlanInForceAndListsTheNewWork) {
  model::Scenario s = scenario(10, 50, 3);
  const PlanResult first = GreedyPlanner().plan(model::make_problem(s), {});
  s.actions.push_back(testing::new_inspect_action());
  const model::Problem after = model::make_problem(s);
  FakeClock clock;
  PlannerOptions options;
  options.clock = clock.function();
  options.time_limit_seconds = 1e-9;
  const PlanResult r = repair(after, first.plan, NewAction{{"NEW/wp0", "NEW/wp1"}}, options);
  EXPECT_EQ(violations_text(after, r.plan), "");
  expect_no_task_lost(after, r.plan);
  EXPECT_EQ(count_time_limit(r.plan), 2u + first.plan.unassignable.size());
  EXPECT_EQ(r.stats.status, PlanStatus::feasible_time_limit);
  // The work of the plan in force is kept.
  EXPECT_EQ(executed(r.plan), executed(first.plan));
}

}  // namespace
}  // namespace linecrew::planner
