// Simulator basics: a fault-free mission completes and matches its plan.
#include <gtest/gtest.h>

#include "linecrew/planner/planner.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

class SimBasic : public testing::SimAgentTest {};

TEST_P(SimBasic, FaultFreeMissionCompletesEveryTask) {
  const model::Scenario scenario = testing::sim_scenario(3);
  sim::StringTraceSink trace;
  sim::Simulator simulator(scenario, {}, fast_config(), nullptr, &trace);
  simulator.set_validate_plans(true);
  const sim::Summary& summary = simulator.run();
  std::cerr << sim::format_summary(summary);
  EXPECT_FALSE(summary.timed_out);
  EXPECT_EQ(summary.tasks_failed, 0);
  EXPECT_EQ(summary.plan_violations, 0);
  EXPECT_EQ(summary.tasks_done + summary.tasks_unassignable,
            static_cast<int>(summary.tasks.size()));
}

LINECREW_SIM_BOTH_AGENTS(SimBasic);

}  // namespace
}  // namespace linecrew
