// A fault-free mission matches its plan: mission time within 1 % of the planned makespan plus a
// few control periods per step of the longest UAV plan (each step may start one tick late).
#include <gtest/gtest.h>

#include <algorithm>

#include "linecrew/check/objective.hpp"
#include "linecrew/planner/planner.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

class SimTolerance : public testing::SimAgentTest {};

TEST_P(SimTolerance, FaultFreeMissionMatchesPlannedMakespan) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const model::Scenario scenario = testing::sim_scenario(seed, 4, 10);
    sim::SimConfig config = fast_config();
    config.mission.replan_on_task_finished = false;  // follow the first plan as made
    auto planner = planner::make_planner("greedy");
    const model::Problem problem = model::make_problem(scenario);
    planner::PlannerOptions options = config.mission.planner_options;
    const auto result = planner->plan(problem, options);
    double makespan = 0.0;
    std::size_t longest = 0;
    for (const auto& u : result.plan.uavs) {
      longest = std::max(longest, u.steps.size());
      for (const auto& s : u.steps)
        if (s.kind == model::StepKind::execute)
          makespan = std::max(makespan, s.end - scenario.start_time);
    }
    sim::Simulator simulator(scenario, {}, config);
    const sim::Summary& summary = simulator.run();
    ASSERT_EQ(summary.tasks_done,
              static_cast<int>(result.plan.uavs.empty() ? 0 : summary.tasks.size()) -
                  static_cast<int>(result.plan.unassignable.size()))
        << "seed " << seed;
    const double tolerance =
        0.01 * makespan + config.control_period * (2.0 + static_cast<double>(longest));
    std::cerr << "seed " << seed << ": planned " << makespan << " simulated "
              << summary.mission_time << " tolerance " << tolerance << "\n";
    EXPECT_NEAR(summary.mission_time, makespan, tolerance) << "seed " << seed;
  }
}

LINECREW_SIM_BOTH_AGENTS(SimTolerance);

}  // namespace
}  // namespace linecrew
