// The execution allowance (docs/planner.md): with a control period, plans keep one tick of the
// highest rate above every reserve, for greedy, exact and repair alike; the validator still
// checks the true reserve, and without a period plans are as before.
#include <gtest/gtest.h>

#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/execution_allowance.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/replanning.hpp"

namespace linecrew {
namespace {

model::Problem generated(std::uint64_t seed, int uavs, int tasks) {
  planner::GeneratorOptions options;
  options.seed = seed;
  options.uavs = uavs;
  options.tasks = tasks;
  return model::make_problem(planner::generate_scenario(options));
}

planner::PlannerOptions with_period(double period) {
  planner::PlannerOptions options;
  options.improve = false;
  options.control_period = period;
  return options;
}

TEST(ExecutionAllowance, IsOneControlPeriodAtTheHighestRate) {
  model::Uav uav;
  uav.battery.travel_rate = 1.0;
  uav.battery.hover_rate = 0.8;
  uav.battery.work_rate = 1.2;
  EXPECT_DOUBLE_EQ(planner::execution_allowance(uav, with_period(0.1)), 0.12);
  EXPECT_DOUBLE_EQ(planner::execution_allowance(uav, with_period(0.0)), 0.0);
  EXPECT_DOUBLE_EQ(planner::execution_allowance(uav, with_period(-1.0)), 0.0);
}

TEST(ExecutionAllowance, GreedyPlansKeepItAboveEveryReserve) {
  int tight_without = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const model::Problem problem = generated(seed, 4, 10);
    const model::Problem raised = planner::with_execution_allowance(problem, with_period(0.1));
    const auto with = planner::GreedyPlanner().plan(problem, with_period(0.1));
    EXPECT_TRUE(check::validate(problem, with.plan).empty());  // the true reserve
    EXPECT_TRUE(check::validate(raised, with.plan).empty());   // and the allowance above it
    const auto without = planner::GreedyPlanner().plan(problem, with_period(0.0));
    EXPECT_TRUE(check::validate(problem, without.plan).empty());
    // Plans without the allowance reach the reserve exactly on these missions (recharges
    // arrive with it): the allowance is what makes the difference.
    if (!check::validate(raised, without.plan).empty()) ++tight_without;
  }
  EXPECT_GT(tight_without, 0);
}

TEST(ExecutionAllowance, ExactAndRepairPlansKeepItToo) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const model::Problem problem = generated(seed, 2, 3);
    const model::Problem raised = planner::with_execution_allowance(problem, with_period(0.1));
    const auto exact = planner::ExactPlanner().plan(problem, with_period(0.1));
    EXPECT_TRUE(check::validate(problem, exact.plan).empty());
    EXPECT_TRUE(check::validate(raised, exact.plan).empty());
    const auto repaired =
        planner::repair(problem, exact.plan, planner::NewAction{}, with_period(0.1));
    EXPECT_TRUE(check::validate(raised, repaired.plan).empty());
  }
}

}  // namespace
}  // namespace linecrew
