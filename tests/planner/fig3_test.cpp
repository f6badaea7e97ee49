// The paper's Fig. 3: UAV-2 breaks its monitoring to recharge, UAV-1 takes its role after a wait.
#include <gtest/gtest.h>

#include <map>

#include "fixtures.hpp"
#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

TEST(GreedyFig3, MidMonitorRechargeRelayAndWait) {
  const model::Problem problem = model::make_problem(testing::fig3_scenario());
  GreedyPlanner planner;
  const PlanResult result = planner.plan(problem, PlannerOptions{});
  for (const auto& v : check::validate(problem, result.plan)) ADD_FAILURE() << check::describe(v);
  ASSERT_TRUE(result.plan.unassignable.empty());

  // Deliver by UAV-1 (the only deliver-capable UAV).
  const model::UavPlan* uav1 = result.plan.find("UAV-1");
  ASSERT_NE(uav1, nullptr);
  bool delivered = false;
  for (const auto& s : uav1->steps) delivered = delivered || s.task == "A1-deliver/deliver";
  EXPECT_TRUE(delivered);

  // The monitor is relayed: two pieces by two UAVs, back to back.
  struct Piece {
    std::string uav;
    std::size_t index;
    model::Step step;
  };
  std::vector<Piece> pieces;
  for (const auto& up : result.plan.uavs) {
    for (std::size_t i = 0; i < up.steps.size(); ++i) {
      if (up.steps[i].task == "A3-monitor/monitor") pieces.push_back({up.uav, i, up.steps[i]});
    }
  }
  ASSERT_GE(pieces.size(), 2u);
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& a, const Piece& b) { return a.step.offset < b.step.offset; });
  EXPECT_NE(pieces[0].uav, pieces[1].uav);
  EXPECT_NEAR(pieces[0].step.end, pieces[1].step.start, 1e-6);

  // The first monitor breaks off to recharge right after its piece.
  const model::UavPlan* first = result.plan.find(pieces[0].uav);
  ASSERT_LT(pieces[0].index + 1, first->steps.size());
  EXPECT_EQ(first->steps[pieces[0].index + 1].kind, model::StepKind::recharge);

  // The relaying UAV waits before it takes over: a wait step, or time on station (hover).
  const model::UavPlan* relay = result.plan.find(pieces[1].uav);
  ASSERT_GT(pieces[1].index, 0u);
  const bool wait_step = relay->steps[pieces[1].index - 1].kind == model::StepKind::wait;
  const check::ProblemIndex index(problem);
  const auto timeline = check::derive_uav_timeline(index, *problem.scenario.find_uav(relay->uav),
                                                   *problem.state.find(relay->uav), relay->steps);
  EXPECT_TRUE(wait_step || timeline.steps[pieces[1].index].hover > 1.0)
      << "relay arrives at " << timeline.steps[pieces[1].index].arrival << " for a cut at "
      << pieces[1].step.start;
}

}  // namespace
}  // namespace linecrew::planner
