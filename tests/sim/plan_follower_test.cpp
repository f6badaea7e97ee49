// The plan follower alone, on the scripted controller: a step a new queue re-bases onto the
// reported progress is continued, and its outcome says where the run began.
#include <gtest/gtest.h>

#include "agent/fake_controller.hpp"
#include "linecrew/sim/agent_port.hpp"

namespace linecrew {
namespace {

using model::Vec3;

/// A monitor step of task M1 from `start` to `end` at the origin, its work from `offset`.
agent::QueuedStep monitor(double start, double end, double offset, const std::string& worker) {
  model::Task task;
  task.id = "M1";
  task.kind = model::TaskKind::monitor;
  task.duration = 100;
  task.worker = worker;
  agent::QueuedStep q;
  q.step.kind = model::StepKind::execute;
  q.step.task = task.id;
  q.step.start = start;
  q.step.end = end;
  q.step.length = end - start;
  q.step.offset = offset;
  q.task = task;
  return q;
}

agent::TaskQueue queue(std::uint64_t version, agent::QueuedStep step) {
  return agent::TaskQueue{"U1", version, 0.0, {std::move(step)}};
}

/// Ticks the follower once a second from `from` to `until`, the planner heard every tick.
std::vector<agent::TaskOutcome> run(sim::PlanFollower& follower, std::uint64_t version, double from,
                                    double until) {
  std::vector<agent::TaskOutcome> outcomes;
  for (double t = from; t <= until + 1e-9; t += 1.0) {
    follower.receive(agent::PlannerBeacon{t, version});
    follower.tick(t);
    follower.take_outcomes(outcomes);
  }
  return outcomes;
}

sim::FollowerConfig follower_config() {
  sim::FollowerConfig c;
  c.uav = "U1";
  c.home_station = "S1";
  return c;
}

TEST(PlanFollower, AStepReBasedOntoItsProgressReportsWhereItsRunBegan) {
  testing::FakeController ctrl;
  sim::PlanFollower follower(follower_config(), ctrl, 5.0);
  follower.receive(queue(1, monitor(0, 100, 0, "W1")));
  EXPECT_TRUE(run(follower, 1, 0, 10).empty());
  follower.receive(queue(2, monitor(10, 100, 10, "W1")));  // the rest, from offset 10
  EXPECT_TRUE(run(follower, 2, 11, 30).empty());
  follower.receive(queue(3, monitor(30, 100, 30, "W1")));  // once more, from offset 30
  const auto outcomes = run(follower, 3, 31, 101);
  ASSERT_EQ(outcomes.size(), 1U);
  EXPECT_EQ(outcomes[0].outcome, agent::OutcomeKind::success);
  EXPECT_EQ(outcomes[0].plan_version, 3U);
  EXPECT_DOUBLE_EQ(outcomes[0].offset, 30.0);
  ASSERT_TRUE(outcomes[0].run_from.has_value());
  EXPECT_DOUBLE_EQ(*outcomes[0].run_from, 0.0);  // the run began under plan 1
  EXPECT_NEAR(outcomes[0].offset + outcomes[0].work_done, 100.0, 1e-6);
  EXPECT_NEAR(outcomes[0].time, 100.0, 1e-6);
}

TEST(PlanFollower, AReBasedOffsetBeyondItsOwnWorkBeginsTheRunAnew) {
  testing::FakeController ctrl;
  sim::PlanFollower follower(follower_config(), ctrl, 5.0);
  follower.receive(queue(1, monitor(0, 100, 0, "W1")));
  EXPECT_TRUE(run(follower, 1, 0, 10).empty());
  // 10 s of its own and 40 s another relay member reported: not this UAV's run.
  follower.receive(queue(2, monitor(10, 60, 50, "W1")));
  const auto outcomes = run(follower, 2, 11, 61);
  ASSERT_EQ(outcomes.size(), 1U);
  EXPECT_EQ(outcomes[0].outcome, agent::OutcomeKind::success);
  EXPECT_DOUBLE_EQ(outcomes[0].offset, 50.0);
  EXPECT_FALSE(outcomes[0].run_from.has_value());
}

}  // namespace
}  // namespace linecrew
