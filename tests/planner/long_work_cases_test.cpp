// The planner cases of issue 12 (copied to tests/data/planner_cases): long work the model allows
// and the greedy planner must find — fragment rounds, parallel pieces, relay rotations, soft
// crews by cost. Every case is covered, the plan validates, and its makespan is at most that of
// the hand-made valid plan (to the validator's tolerance: with recharge_rate 1e9 a recharge lasts
// 300 s plus up to 1e-6 s depending on the charge it starts at).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/tolerance.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

std::filesystem::path case_file(const std::string& name) {
  return std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data" / "planner_cases" / name;
}

model::Problem load_case(const std::string& name) {
  return model::make_problem(io::load_scenario(case_file(name + ".json")));
}

model::Plan valid_plan(const std::string& name) {
  return io::plan_from_json(io::read_json_file(case_file(name + ".valid_plan.json")));
}

PlanResult plan_makespan(const model::Problem& problem) {
  PlannerOptions options;
  options.weights = model::ObjectiveWeights::makespan_only();
  return GreedyPlanner().plan(problem, options);
}

void expect_valid(const model::Problem& problem, const model::Plan& plan, const std::string& what) {
  for (const auto& v : check::validate(problem, plan))
    ADD_FAILURE() << what << ": " << check::describe(v);
}

/// UAVs with at least one execute step of `task`.
std::set<std::string> workers_of(const model::Plan& plan, const std::string& task) {
  std::set<std::string> out;
  for (const auto& u : plan.uavs)
    for (const auto& s : u.steps)
      if (s.kind == model::StepKind::execute && s.task == task) out.insert(u.uav);
  return out;
}

class LongWorkCase : public ::testing::TestWithParam<std::string> {};

TEST_P(LongWorkCase, CoveredValidAndNoSlowerThanTheValidPlan) {
  const std::string name = GetParam();
  const model::Problem problem = load_case(name);
  const model::Plan reference = valid_plan(name);
  expect_valid(problem, reference, name + " (the case's own valid plan)");
  const PlanResult result = plan_makespan(problem);
  expect_valid(problem, result.plan, name);
  EXPECT_TRUE(result.plan.unassignable.empty()) << name << ": " << result.plan.unassignable.size();
  const auto weights = model::ObjectiveWeights::makespan_only();
  const double ours = check::evaluate(problem, result.plan, weights).makespan;
  const double theirs = check::evaluate(problem, reference, weights).makespan;
  EXPECT_LE(ours, theirs + check::kTolerance) << name;
}

INSTANTIATE_TEST_SUITE_P(Issue12, LongWorkCase,
                         ::testing::Values("fragment_crew_not_cut", "fragment_soft_crew_not_cut",
                                           "fragment_single_uav", "relay_crew_needs_interleaving"));

TEST(LongWorkCases, FragmentCrewIsDoneInSynchronisedRoundsByBothMembers) {
  const model::Problem problem = load_case("fragment_crew_not_cut");
  const PlanResult result = plan_makespan(problem);
  ASSERT_EQ(result.plan.uavs.size(), 2u);
  for (const auto& u : result.plan.uavs) {
    int pieces = 0;
    for (const auto& s : u.steps) pieces += s.kind == model::StepKind::execute ? 1 : 0;
    EXPECT_EQ(pieces, 2) << u.uav;  // two rounds with a recharge between
  }
}

TEST(LongWorkCases, CrewOneFragmentTaskUsesBothUavsAtOnce) {
  const model::Problem problem = load_case("fragment_single_uav");
  const PlanResult result = plan_makespan(problem);
  EXPECT_EQ(workers_of(result.plan, "F"), (std::set<std::string>{"U1", "U2"}));
  // Both first pieces run at the same time (parallel pieces, not one after the other).
  EXPECT_DOUBLE_EQ(result.plan.uavs[0].steps.front().start,
                   result.plan.uavs[1].steps.front().start);
}

TEST(LongWorkCases, RelayWithOneSpareRotatesAllThreeUavs) {
  const model::Problem problem = load_case("relay_crew_needs_interleaving");
  const PlanResult result = plan_makespan(problem);
  EXPECT_EQ(workers_of(result.plan, "R"), (std::set<std::string>{"A", "B", "C"}));
  // Someone relieved early comes back, recharged, for a second stint.
  int second_stints = 0;
  for (const auto& u : result.plan.uavs) {
    int pieces = 0;
    for (const auto& s : u.steps) pieces += s.kind == model::StepKind::execute ? 1 : 0;
    second_stints += pieces >= 2 ? 1 : 0;
  }
  EXPECT_GE(second_stints, 1);
}

// soft_crew_always_full: no valid plan file; one member on A and the other UAV on B in parallel
// gives 110 s. The greedy must find it under makespan-only and, under the default weights, be no
// worse than that plan (the shortfall of one slot costs less than serialising B after A).
model::Plan one_member_plan() {
  model::Plan plan;
  model::Step a{model::StepKind::execute, "A", 0, 0.0, 100.0, "", "", 10.0, 110.0};
  model::Step b{model::StepKind::execute, "B", 0, 0.0, 100.0, "", "", 10.0, 110.0};
  plan.uavs = {{"U1", {a}}, {"U2", {b}}};
  return plan;
}

TEST(LongWorkCases, SoftCrewSizeIsChosenByCost) {
  const model::Problem problem = load_case("soft_crew_always_full");
  const model::Plan reference = one_member_plan();
  expect_valid(problem, reference, "one-member plan");
  const PlanResult fast = plan_makespan(problem);
  expect_valid(problem, fast.plan, "makespan-only");
  EXPECT_LE(check::evaluate(problem, fast.plan, model::ObjectiveWeights::makespan_only()).makespan,
            110.0 + check::kTolerance);
  const PlanResult dflt = GreedyPlanner().plan(problem, {});
  expect_valid(problem, dflt.plan, "default objective");
  EXPECT_LE(dflt.stats.objective, check::evaluate(problem, reference).total + check::kTolerance);
}

}  // namespace
}  // namespace linecrew::planner
