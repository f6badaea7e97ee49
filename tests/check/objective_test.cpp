#include <gtest/gtest.h>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"
#include "support/fixtures.hpp"

namespace linecrew {
namespace {

class ObjectiveTest : public ::testing::Test {
 protected:
  model::Problem problem = model::make_problem(testing::small_scenario());
  model::Plan plan = testing::small_plan(problem);
};

TEST_F(ObjectiveTest, MakespanIsEndOfLastTask) {
  const auto terms = check::evaluate(problem, plan);
  EXPECT_DOUBLE_EQ(terms.makespan, plan.uavs[0].steps[4].end);
}

TEST_F(ObjectiveTest, TravelDistanceSumsEveryLeg) {
  const auto terms = check::evaluate(problem, plan);
  double expected = 0;
  for (const auto& t : check::derive_timeline(problem, plan)) expected += t.distance;
  EXPECT_DOUBLE_EQ(terms.travel_distance, expected);
  EXPECT_NEAR(expected, 50 + 10 + 40 + std::sqrt(100.0 * 100 * 2) + 5 + std::sqrt(25.0 + 100 * 100),
              1e-9);
}

TEST_F(ObjectiveTest, TypeCostFollowsTheTable) {
  // U1 (PhysicalACW): two inspections (1 each) + delivery (0) + monitor (1); U2 (SafetyACW) monitor
  // (0).
  EXPECT_DOUBLE_EQ(check::evaluate(problem, plan).type_cost, 3.0);
  problem.scenario.type_costs.costs["PhysicalACW"][model::TaskKind::monitor] = 0.25;
  EXPECT_DOUBLE_EQ(check::evaluate(problem, plan).type_cost, 2.25);
}

TEST_F(ObjectiveTest, WeightedCompletionUsesPriority) {
  const auto terms = check::evaluate(problem, plan);
  const auto& s = plan.uavs[0].steps;
  EXPECT_NEAR(terms.weighted_completion, s[0].end + s[1].end + s[3].end + 2.0 * s[4].end, 1e-9);
}

TEST_F(ObjectiveTest, DeadlineExcess) {
  for (auto& t : problem.tasks) {
    if (t.id == "A3/deliver") t.deadline = 50.0;
  }
  EXPECT_NEAR(check::evaluate(problem, plan).deadline_excess, plan.uavs[0].steps[3].end - 50.0,
              1e-9);
}

TEST_F(ObjectiveTest, UnassignedCostsItsPriority) {
  plan.uavs[0].steps.erase(plan.uavs[0].steps.begin() + 1);
  plan.unassignable.push_back({"A1/wp1", model::UnassignableReason::out_of_range, ""});
  EXPECT_DOUBLE_EQ(check::evaluate(problem, plan).unassigned, 1.0);
}

TEST_F(ObjectiveTest, InterruptionOfWorkInProgress) {
  problem.state.uavs[1].current_task = "A2/monitor";
  problem.state.uavs[1].current_slot = 1;
  EXPECT_DOUBLE_EQ(check::evaluate(problem, plan).interruption, 0.0);  // continued first
  problem.state.uavs[1].current_task = "A1/wp1";                       // U1 takes it over
  EXPECT_DOUBLE_EQ(check::evaluate(problem, plan).interruption, 1.0);
}

TEST_F(ObjectiveTest, WeightedTotalAndMakespanSwitch) {
  const auto terms = check::evaluate(problem, plan);
  const auto& w = problem.scenario.weights;
  EXPECT_NEAR(terms.total,
              w.makespan * terms.makespan + w.weighted_completion * terms.weighted_completion +
                  w.travel_distance * terms.travel_distance + w.type_cost * terms.type_cost,
              1e-9);
  const auto only = check::evaluate(problem, plan, model::ObjectiveWeights::makespan_only());
  EXPECT_DOUBLE_EQ(only.total, terms.makespan);
}

TEST_F(ObjectiveTest, SoftCrewShortfall) {
  for (auto& t : problem.tasks) {
    if (t.id == "A2/monitor") t.hard_crew = false;
  }
  plan.uavs.pop_back();  // only slot 0 filled
  const auto terms = check::evaluate(problem, plan);
  EXPECT_DOUBLE_EQ(terms.crew_shortfall, 2.0 * 1 * 100);
}

}  // namespace
}  // namespace linecrew
