// One tolerance (issue 16, item 3): the planner decides what is possible with the validator's
// own constants, a work-done value within the tolerance of the duration is finished, and the
// fleet-state loader refuses work done beyond the duration. Regression cases copied from the
// reliability campaign into tests/data/reliability/.
#include <gtest/gtest.h>

#include <filesystem>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/tolerance.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/input_error.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::check {
namespace {

std::filesystem::path case_dir(const char* name) {
  return std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data" / "reliability" / name;
}

model::Problem load_case(const char* name) {
  model::Problem problem = model::make_problem(io::load_scenario(case_dir(name) / "scenario.json"));
  problem.state = io::load_fleet_state(case_dir(name) / "state.json");
  io::check_fleet_state(problem, problem.state);
  return problem;
}

void expect_valid(const model::Problem& problem, const model::Plan& plan) {
  for (const auto& v : validate(problem, plan)) ADD_FAILURE() << describe(v);
}

TEST(OneTolerance, ConstantsAreOrdered) {
  EXPECT_LT(kPlanningMargin, kTolerance);
  EXPECT_TRUE(at_least(1.0 - kTolerance, 1.0));
  EXPECT_FALSE(at_least(1.0 - 2.0 * kTolerance, 1.0));
  EXPECT_TRUE(work_finished(5.0, 5.0));
  EXPECT_TRUE(work_finished(4.9999999999, 5.0));
  EXPECT_FALSE(work_finished(4.99, 5.0));
}

// plan-invalid-stranded-tolerance: U2 is airborne below reserve with 18.29999999999407 and the
// flight to S1 needs 18.3. The validator (within its tolerance) says the station is reachable
// and the UAV must be sent; the planner now decides with the same rule and sends it.
TEST(OneTolerance, StrandedUavOnTheToleranceEdgeIsSentToRecharge) {
  const model::Problem problem = load_case("plan-invalid-stranded-tolerance");
  planner::GreedyPlanner greedy;
  const auto result = greedy.plan(problem, {});
  expect_valid(problem, result.plan);
  const model::UavPlan* u2 = result.plan.find("U2");
  ASSERT_NE(u2, nullptr);
  ASSERT_FALSE(u2->steps.empty());
  EXPECT_EQ(u2->steps.front().kind, model::StepKind::recharge);
  EXPECT_EQ(u2->steps.front().station, "S1");
}

// The exact planner decides the same edge with the same rule (floor 0 within the tolerance),
// also 5e-7 short of the flight: inside the validator's tolerance, outside the planning margin.
// 11 tasks: the search is bounded by nodes (deterministic), not proven.
TEST(OneTolerance, ExactPlannerSendsTheStrandedUavOnTheToleranceEdgeToo) {
  for (const double charge : {18.29999999999407, 18.3 - 5e-7}) {
    model::Problem problem = load_case("plan-invalid-stranded-tolerance");
    for (auto& u : problem.state.uavs)
      if (u.uav == "U2") u.charge = charge;
    planner::PlannerOptions options;
    options.node_limit = 20000;
    const auto result = planner::ExactPlanner().plan(problem, options);
    EXPECT_NE(result.stats.status, planner::PlanStatus::infeasible) << charge;
    expect_valid(problem, result.plan);
    const model::UavPlan* u2 = result.plan.find("U2");
    ASSERT_NE(u2, nullptr);
    ASSERT_FALSE(u2->steps.empty()) << charge;
    EXPECT_EQ(u2->steps.front().kind, model::StepKind::recharge) << charge;
  }
}

// Work done within the tolerance of the duration is finished for the exact planner as well:
// neither planned nor unassignable, and the status is not "infeasible".
TEST(OneTolerance, ExactPlannerCountsWorkDoneUpToTheDurationAsFinished) {
  for (const double done : {5.0, 4.9999999999}) {
    model::Problem problem = load_case("state-done-equals-duration");
    problem.state.progress.front().done = done;
    const auto result = planner::ExactPlanner().plan(problem, {});
    EXPECT_NE(result.stats.status, planner::PlanStatus::infeasible) << done;
    expect_valid(problem, result.plan);
    EXPECT_TRUE(result.plan.unassignable.empty()) << done;
    for (const auto& up : result.plan.uavs)
      for (const auto& s : up.steps) EXPECT_NE(s.task, "I/wp0") << done;
  }
}

// state-done-equals-duration: {"task": "I/wp0", "done": 5} for a 5 s task without `finished`.
TEST(OneTolerance, WorkDoneUpToTheDurationIsFinishedForPlannerValidatorAndObjective) {
  for (const double done : {5.0, 4.9999999999}) {
    model::Problem problem = load_case("state-done-equals-duration");
    problem.state.progress.front().done = done;
    const ProblemIndex index(problem);
    EXPECT_TRUE(index.finished("I/wp0")) << done;
    planner::GreedyPlanner greedy;
    const auto result = greedy.plan(problem, {});
    expect_valid(problem, result.plan);
    EXPECT_TRUE(result.plan.unassignable.empty()) << done;
    for (const auto& up : result.plan.uavs)
      for (const auto& s : up.steps) EXPECT_NE(s.task, "I/wp0") << done;
    EXPECT_EQ(evaluate(problem, result.plan).unassigned, 0.0) << done;
    // The other waypoint is still planned.
    bool planned = false;
    for (const auto& up : result.plan.uavs)
      for (const auto& s : up.steps) planned = planned || s.task == "I/wp1";
    EXPECT_TRUE(planned) << done;
  }
  // Just below the tolerance the remaining work is real: planned again, and valid.
  model::Problem problem = load_case("state-done-equals-duration");
  problem.state.progress.front().done = 4.9;
  const auto result = planner::GreedyPlanner().plan(problem, {});
  expect_valid(problem, result.plan);
  bool planned = false;
  for (const auto& up : result.plan.uavs)
    for (const auto& s : up.steps) planned = planned || s.task == "I/wp0";
  EXPECT_TRUE(planned);
}

TEST(OneTolerance, LoaderRefusesWorkDoneBeyondTheDurationWithAPointer) {
  model::Problem problem = load_case("state-done-equals-duration");
  for (const double done : {5.000001, 1e9}) {
    problem.state.progress.front().done = done;
    try {
      io::check_fleet_state(problem, problem.state);
      ADD_FAILURE() << "done " << done << " accepted";
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.pointer(), "/progress/0/done");
      EXPECT_EQ(e.reason(), "must be <= the task's duration (5)");
    }
  }
  problem.state.progress.front().done = 5.0;
  EXPECT_NO_THROW(io::check_fleet_state(problem, problem.state));
}

}  // namespace
}  // namespace linecrew::check
