// Agent Behavior Manager end to end with a scripted controller: each subtree, queue handling,
// the emergency protocol and feedback.
#include "linecrew/agent/agent.hpp"

#include <gtest/gtest.h>

#include "agent/agent_support.hpp"
#include "agent/fake_controller.hpp"
#include "linecrew/bt/tree.hpp"
#include "linecrew/model/lowering.hpp"

namespace linecrew::agent {
namespace {

using model::StepKind;
using model::TaskKind;
using model::Vec3;
using testing::FakeController;
using K = CommandKind;
using namespace test;  // NOLINT: queue builders and the runner

class AgentTest : public ::testing::Test {
 protected:
  AgentTest() {
    ctrl.state.charge = 100;
    ctrl.state.landed = true;
  }
  FakeController ctrl;
};

TEST_F(AgentTest, DefaultTreeLoadsAndIdleFullUavDoesNothing) {
  AgentBehaviorManager agent(config(), ctrl);
  Runner r(agent);
  r.run_until(10);
  EXPECT_TRUE(ctrl.started.empty());
  EXPECT_FALSE(agent.emergency());
  EXPECT_EQ(agent.beacon(10).current_kind, "idle");
}

TEST_F(AgentTest, InspectOfFiveWaypointsTakesFiveImages) {
  AgentBehaviorManager agent(config(), ctrl);
  std::vector<QueuedStep> steps;
  for (int i = 0; i < 5; ++i)
    steps.push_back(inspect("T" + std::to_string(i), Vec3(10.0 * (i + 1), 0, 0)));
  agent.receive(make_queue(1, steps));
  Runner r(agent);
  r.run_until(60);
  ASSERT_EQ(ctrl.count(K::take_image), 5);
  int image = 0;
  for (const auto& c : ctrl.started) {
    if (c.kind != K::take_image) continue;
    EXPECT_EQ(c.target, Vec3(10.0 * (image + 1), 0, 0));
    EXPECT_DOUBLE_EQ(c.duration, 10.0);
    ++image;
  }
  std::vector<TaskOutcome> inspected;
  for (const auto& o : r.outcomes) {
    if (o.step_kind == StepKind::execute) inspected.push_back(o);
  }
  ASSERT_EQ(inspected.size(), 5U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(inspected[i].task, "T" + std::to_string(i));
    EXPECT_EQ(inspected[i].outcome, OutcomeKind::success);
    EXPECT_GT(inspected[i].work_done, 0.0);
  }
  // Mission over: back home and landed.
  EXPECT_EQ(ctrl.state.position, Vec3(0, 0, 0));
  EXPECT_TRUE(ctrl.state.landed);
  EXPECT_EQ(ctrl.started.back().kind, K::land_and_charge);
  EXPECT_EQ(ctrl.started.back().station, "S1");
}

TEST_F(AgentTest, LoweredInspectActionOfFiveWaypointsTakesFiveImages) {
  // The scenario-level action, lowered by the library: 5 tasks -> 5 execute steps.
  model::Action action{
      "A1", 1.0, 0.0, std::nullopt,
      model::InspectRequest{
          {Vec3(10, 0, 0), Vec3(20, 0, 0), Vec3(30, 0, 0), Vec3(40, 0, 0), Vec3(50, 0, 0)}, 3.0}};
  const auto tasks = model::lower(action, model::World{});
  ASSERT_EQ(tasks.size(), 5U);
  std::vector<QueuedStep> steps;
  for (const auto& t : tasks) steps.push_back(execute(t, 0, t.duration, t.slot_position(0)));
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, steps));
  Runner r(agent);
  r.run_until(60);
  ASSERT_EQ(ctrl.count(K::take_image), 5);
  std::vector<std::string> done;
  for (const auto& o : r.outcomes) {
    if (o.outcome == OutcomeKind::success && o.step_kind == StepKind::execute)
      done.push_back(o.task);
  }
  EXPECT_EQ(done, (std::vector<std::string>{"A1/wp0", "A1/wp1", "A1/wp2", "A1/wp3", "A1/wp4"}));
}

TEST_F(AgentTest, DeliverPicksThenHandsOver) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("D1", TaskKind::deliver, Vec3(0, 50, 0));
  t.tool = "wrench";
  t.worker = "W1";
  agent.receive(make_queue(1, {simple(StepKind::pick_tool, "wrench", Vec3(100, 0, 0)),
                               execute(t, 0, 5, Vec3(0, 50, 0))}));
  Runner r(agent);
  r.run_until(30);
  const std::vector<K> expected = {K::go_to, K::pick_tool, K::go_to, K::hand_over_tool};
  ASSERT_GE(ctrl.started.size(), expected.size());
  EXPECT_EQ(ctrl.first_kinds(4), expected);
  EXPECT_EQ(ctrl.started[0].target, Vec3(100, 0, 0));
  EXPECT_EQ(ctrl.started[1].tool, "wrench");
  EXPECT_EQ(ctrl.started[3].worker, "W1");
  EXPECT_FALSE(ctrl.state.has_tool);
  ASSERT_EQ(r.outcomes.size(), 2U);
  EXPECT_EQ(r.outcomes[0].step_kind, StepKind::pick_tool);
  EXPECT_EQ(r.outcomes[1].task, "D1");
  EXPECT_EQ(r.outcomes[1].outcome, OutcomeKind::success);
}

TEST_F(AgentTest, DeliverWithoutPickStepFetchesTheToolAtItsDepot) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("D1", TaskKind::deliver, Vec3(0, 50, 0));
  t.tool = "wrench";
  t.worker = "W1";
  agent.receive(make_queue(1, {execute(t, 0, 5, Vec3(0, 50, 0))}));
  Runner r(agent);
  r.run_until(30);
  const std::vector<K> expected = {K::go_to, K::pick_tool, K::go_to, K::hand_over_tool};
  EXPECT_EQ(ctrl.first_kinds(4), expected);
  EXPECT_EQ(ctrl.started[0].target, Vec3(100, 0, 0));
}

/// Carrying the hammer, the agent gets "pick the wrench, deliver it".
void queue_wrench_delivery(FakeController& ctrl, AgentBehaviorManager& agent) {
  ctrl.state.has_tool = true;
  ctrl.state.tool = "hammer";
  model::Task t = task("D1", TaskKind::deliver, Vec3(0, 50, 0));
  t.tool = "wrench";
  agent.receive(make_queue(1, {simple(StepKind::pick_tool, "wrench", Vec3(100, 0, 0)),
                               execute(t, 0, 5, Vec3(0, 50, 0))}));
}

TEST_F(AgentTest, WrongToolDroppedFirst) {
  AgentBehaviorManager agent(config(), ctrl);
  queue_wrench_delivery(ctrl, agent);
  Runner r(agent);
  r.run_until(40);
  const std::vector<K> expected = {K::go_to,     K::drop_tool, K::go_to,
                                   K::pick_tool, K::go_to,     K::hand_over_tool};
  ASSERT_GE(ctrl.started.size(), expected.size());
  EXPECT_EQ(ctrl.first_kinds(6), expected);
  EXPECT_EQ(ctrl.started[0].target, Vec3(0, 100, 0));  // the hammer's depot
  EXPECT_EQ(ctrl.started[1].tool, "hammer");
}

TEST_F(AgentTest, FailingOwnDropIsRetriedAFewTimesThenTheStepFailsVisibly) {
  ctrl.fail[K::drop_tool] = "gripper stuck";
  AgentBehaviorManager agent(config(), ctrl);
  queue_wrench_delivery(ctrl, agent);
  Runner r(agent);
  r.run_until(200);
  // Three own attempts for the pick step, three more for the delivery: never unbounded.
  EXPECT_EQ(ctrl.count(K::drop_tool), 6);
  EXPECT_EQ(ctrl.count(K::pick_tool), 0);
  EXPECT_EQ(ctrl.count(K::hand_over_tool), 0);
  ASSERT_EQ(r.outcomes.size(), 2U);
  for (const auto& o : r.outcomes) EXPECT_EQ(o.outcome, OutcomeKind::failure);
  EXPECT_NE(r.outcomes[0].reason.find("hammer"), std::string::npos) << r.outcomes[0].reason;
  EXPECT_EQ(agent.beacon(r.t).current_kind, "idle");
}

TEST_F(AgentTest, NeededToolIsKept) {
  ctrl.state.has_tool = true;
  ctrl.state.tool = "wrench";
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("D1", TaskKind::deliver, Vec3(0, 50, 0));
  t.tool = "wrench";
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0)), execute(t, 0, 5, Vec3(0, 50, 0))}));
  Runner r(agent);
  r.run_until(30);
  EXPECT_EQ(ctrl.count(K::drop_tool), 0);
  EXPECT_EQ(ctrl.count(K::hand_over_tool), 1);
}

TEST_F(AgentTest, MonitorWaitsForItsStartAndEndsAtItsTime) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(0, 100, 0));
  t.worker = "W1";
  agent.receive(make_queue(1, {execute(t, 10, 50, Vec3(0, 95, 0))}));
  Runner r(agent);
  r.run_until(49);
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::go_to, K::hold, K::monitor}));
  EXPECT_EQ(ctrl.started[2].worker, "W1");
  EXPECT_EQ(ctrl.started[2].target, Vec3(0, 95, 0));
  EXPECT_TRUE(r.outcomes.empty());
  EXPECT_EQ(agent.beacon(49).current_kind, "execute");
  EXPECT_NEAR(agent.beacon(49).progress, 39.0, 1e-9);  // started at 10
  r.run_until(51);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_DOUBLE_EQ(r.outcomes[0].time, 50.0);
  EXPECT_NEAR(r.outcomes[0].work_done, 40.0, 1e-9);
  EXPECT_EQ(ctrl.cancels, 2);  // the hover, then the monitor when its time was up
}

TEST_F(AgentTest, MonitorWindowOverOnArrivalIsAFailure) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(0, 100, 0));
  agent.receive(make_queue(1, {execute(t, 0, 1, Vec3(0, 95, 0))}));  // arrives at t=2
  Runner r(agent);
  r.run_until(6);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::failure);
  EXPECT_EQ(ctrl.count(K::monitor), 0);
}

TEST_F(AgentTest, LandedUavLeavesJustInTime) {
  AgentConfig c = config();
  c.speed = 10;
  AgentBehaviorManager agent(c, ctrl);  // landed at the origin
  agent.receive(make_queue(1, {inspect("I1", Vec3(100, 0, 0), 50)}));
  Runner r(agent);
  r.run_until(39);
  EXPECT_TRUE(ctrl.started.empty());
  EXPECT_TRUE(ctrl.state.landed);
  r.run_until(40);
  ASSERT_EQ(ctrl.started.size(), 1U);
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
}

/// One recharge step at S2 (30, 0, 0), run for 10 s: the UAV flies there, lands and charges to
/// full, and the step succeeds.
void expect_recharge_at_s2(FakeController& ctrl) {
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {simple(StepKind::recharge, "S2", Vec3(30, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  ASSERT_GE(ctrl.started.size(), 2U);
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
  EXPECT_EQ(ctrl.started[0].target, Vec3(30, 0, 0));
  EXPECT_EQ(ctrl.started[1].kind, K::land_and_charge);
  EXPECT_EQ(ctrl.started[1].station, "S2");
  EXPECT_DOUBLE_EQ(ctrl.state.charge, 100.0);
  ASSERT_FALSE(r.outcomes.empty());
  EXPECT_EQ(r.outcomes[0].step_kind, StepKind::recharge);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
}

TEST_F(AgentTest, RechargeStepLandsAndCharges) {
  ctrl.state.charge = 50;
  ctrl.state.landed = false;
  expect_recharge_at_s2(ctrl);
}

// A repaired plan may keep a recharge at another station for a UAV that is full where it is
// landed: the steps after it count on a full battery at that station, so skipping it there
// would start them short of the plan by the flight (a spurious battery fault in the mission).
TEST_F(AgentTest, FullUavAwayFromTheRechargeStationStillGoesThereAndTopsUp) {
  expect_recharge_at_s2(ctrl);  // full (100), landed at the origin
}

TEST_F(AgentTest, FullUavAtTheRechargeStationSkipsTheRecharge) {
  ctrl.state.position = Vec3(30, 0, 0);
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {simple(StepKind::recharge, "S2", Vec3(30, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  // (Then, the queue done, it flies home as after any mission.)
  for (const auto& c : ctrl.started) EXPECT_NE(c.station, "S2");
  ASSERT_FALSE(r.outcomes.empty());
  EXPECT_EQ(r.outcomes[0].step_kind, StepKind::recharge);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
}

TEST_F(AgentTest, LowBatteryRechargesToFullThenResumes) {
  ctrl.state.charge = 15;  // below "enough", above critical
  ctrl.state.landed = false;
  ctrl.state.position = Vec3(5, 0, 0);
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0))}));
  Runner r(agent);
  r.run_until(20);
  ASSERT_GE(ctrl.started.size(), 4U);
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
  EXPECT_EQ(ctrl.started[0].target, Vec3(0, 0, 0));
  EXPECT_EQ(ctrl.started[1].kind, K::land_and_charge);
  EXPECT_EQ(ctrl.started[2].kind, K::go_to);
  EXPECT_EQ(ctrl.started[3].kind, K::take_image);
  EXPECT_FALSE(agent.emergency());
}

TEST_F(AgentTest, LowBatteryMidTaskPreemptsThenTheSameStepResumes) {
  ctrl.polls_to_finish = 4;
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0))}));
  Runner r(agent);
  r.run_until(5);
  ASSERT_EQ(ctrl.kinds().back(), K::take_image);
  ctrl.state.charge = 15;  // below "enough", above critical
  r.run_until(6);
  EXPECT_EQ(ctrl.cancels, 1);
  EXPECT_EQ(ctrl.kinds().back(), K::go_to);
  EXPECT_EQ(ctrl.started.back().target, Vec3(0, 0, 0));
  EXPECT_TRUE(r.outcomes.empty());  // the step is not over, only postponed
  r.run_until(30);
  EXPECT_FALSE(agent.emergency());
  EXPECT_EQ(ctrl.count(K::land_and_charge), 2);  // the recharge, then home after the mission
  EXPECT_EQ(ctrl.count(K::take_image), 2);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
}

TEST_F(AgentTest, WaitAtStationLandsAndWaitsUntilItsEnd) {
  AgentBehaviorManager agent(config(), ctrl);
  ctrl.state.landed = false;
  ctrl.state.position = Vec3(20, 0, 0);
  agent.receive(make_queue(
      1, {simple(StepKind::wait, "S2", Vec3(30, 0, 0), 0, 20), inspect("I1", Vec3(40, 0, 0), 20)}));
  Runner r(agent);
  r.run_until(19);
  EXPECT_EQ(ctrl.kinds(), (std::vector<K>{K::go_to, K::land_and_charge, K::hold}));
  EXPECT_TRUE(r.outcomes.empty());
  r.run_until(40);
  ASSERT_GE(r.outcomes.size(), 2U);
  EXPECT_EQ(r.outcomes[0].step_kind, StepKind::wait);
  EXPECT_DOUBLE_EQ(r.outcomes[0].time, 20.0);
  EXPECT_EQ(r.outcomes[1].task, "I1");
}

TEST_F(AgentTest, HoverWaitWithoutStationDoesNotLand) {
  AgentBehaviorManager agent(config(), ctrl);
  ctrl.state.landed = false;
  agent.receive(make_queue(1, {simple(StepKind::wait, "", Vec3(0, 0, 0), 0, 5)}));
  Runner r(agent);
  r.run_until(4);
  EXPECT_EQ(ctrl.kinds(), (std::vector<K>{K::hold}));
}

TEST_F(AgentTest, ControllerFailureIsReportedAndTheQueueMovesOn) {
  ctrl.fail[K::take_image] = "image capture failed";
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0)), inspect("I2", Vec3(20, 0, 0))}));
  Runner r(agent);
  r.run_until(20);
  ASSERT_GE(r.outcomes.size(), 2U);
  EXPECT_EQ(r.outcomes[0].task, "I1");
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::failure);
  EXPECT_EQ(r.outcomes[0].reason, "image capture failed");
  EXPECT_EQ(r.outcomes[1].task, "I2");
  EXPECT_EQ(r.outcomes[1].outcome, OutcomeKind::failure);
  EXPECT_EQ(ctrl.count(K::take_image), 2);
}

TEST_F(AgentTest, BatteryDropMidTaskTriggersEmergency) {
  ctrl.polls_to_finish = 5;
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(
      make_queue(1, {inspect("I1", Vec3(10, 0, 0)), simple(StepKind::recharge, "S1", Vec3(0, 0, 0)),
                     inspect("I2", Vec3(20, 0, 0)), inspect("I3", Vec3(30, 0, 0))}));
  Runner r(agent);
  r.run_until(7);  // go_to done at t=4 (5 polls), take_image running
  ASSERT_EQ(ctrl.kinds().back(), K::take_image);
  ASSERT_TRUE(ctrl.current.has_value());
  const int cancels = ctrl.cancels;
  ctrl.state.charge = 5;
  r.run_until(8);
  EXPECT_TRUE(agent.emergency());
  EXPECT_EQ(ctrl.cancels, cancels + 1);
  ASSERT_EQ(r.outcomes.size(), 3U);  // the current step and the remaining execute steps
  EXPECT_EQ(r.outcomes[0].task, "I1");
  EXPECT_EQ(r.outcomes[1].task, "I2");
  EXPECT_EQ(r.outcomes[2].task, "I3");
  for (const auto& o : r.outcomes) {
    EXPECT_EQ(o.outcome, OutcomeKind::failure);
    EXPECT_EQ(o.reason, "battery critical");
  }
  EXPECT_GT(r.outcomes[0].work_done, 0.0);
  EXPECT_TRUE(agent.queue().steps.empty());
  EXPECT_EQ(ctrl.kinds().back(), K::go_to);
  EXPECT_EQ(ctrl.started.back().target, Vec3(0, 0, 0));
  r.run_until(30);
  EXPECT_EQ(ctrl.kinds().back(), K::land_and_charge);
  EXPECT_TRUE(ctrl.state.landed);
  // The link is up: the agent waits for a new plan and does nothing else.
  EXPECT_TRUE(agent.awaiting_plan());
  const auto b = agent.beacon(30);
  EXPECT_TRUE(b.emergency);
  EXPECT_TRUE(b.awaiting_plan);
  const auto before = ctrl.started.size();
  agent.receive(make_queue(1, {inspect("I9", Vec3(10, 0, 0))}));  // not newer: ignored
  r.run_until(40);
  EXPECT_EQ(ctrl.started.size(), before);
  agent.receive(make_queue(2, {inspect("I2", Vec3(20, 0, 0))}));
  r.run_until(60);
  EXPECT_FALSE(agent.emergency());
  EXPECT_EQ(ctrl.count(K::take_image), 2);
}

TEST_F(AgentTest, BeaconGapShorterThanWatchdogDoesNothing) {
  AgentBehaviorManager agent(config(), ctrl);  // timeout 5
  agent.receive(make_queue(1, {simple(StepKind::wait, "", Vec3(0, 0, 0), 0, 100)}));
  Runner r(agent);
  r.run_until(10);
  r.beacons = false;
  r.run_until(14);  // last beacon at 10; gap 4 s
  r.beacons = true;
  r.run_until(20);
  EXPECT_FALSE(agent.emergency());
  EXPECT_TRUE(r.outcomes.empty());
  EXPECT_EQ(ctrl.cancels, 0);
}

TEST_F(AgentTest, BeaconGapLongerThanWatchdogTriggersEmergency) {
  ctrl.state.landed = false;
  ctrl.state.position = Vec3(50, 0, 0);
  ctrl.polls_to_finish = 100;  // the flight home stays running
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(50, 5, 0));
  agent.receive(make_queue(1, {execute(t, 0, 100, Vec3(50, 0, 0)), inspect("I1", Vec3(60, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  ASSERT_EQ(ctrl.kinds().back(), K::monitor);
  r.beacons = false;
  r.run_until(15);  // gap 5: not longer than the timeout
  EXPECT_FALSE(agent.emergency());
  r.run_until(16);
  EXPECT_TRUE(agent.emergency());
  EXPECT_FALSE(agent.awaiting_plan());
  ASSERT_EQ(r.outcomes.size(), 2U);
  EXPECT_EQ(r.outcomes[0].task, "M1");
  EXPECT_EQ(r.outcomes[0].reason, "planner link lost");
  EXPECT_NEAR(r.outcomes[0].work_done, 16.0, 1e-9);
  EXPECT_EQ(r.outcomes[1].task, "I1");
  EXPECT_EQ(ctrl.kinds().back(), K::go_to);
  EXPECT_EQ(ctrl.started.back().target, Vec3(0, 0, 0));
  // The beacon right after the trigger reports the emergency.
  auto b = agent.poll_beacon(16);
  ASSERT_TRUE(b.has_value());
  EXPECT_TRUE(b->emergency);
  // Link back: a beacon at once, awaiting a plan.
  EXPECT_FALSE(agent.poll_beacon(16.5).has_value());
  agent.receive(PlannerBeacon{17, 1});
  agent.tick(17);
  EXPECT_TRUE(agent.awaiting_plan());
  b = agent.poll_beacon(17.1);
  ASSERT_TRUE(b.has_value());
  EXPECT_TRUE(b->awaiting_plan);
  EXPECT_EQ(b->current_kind, "idle");
}

TEST_F(AgentTest, NewQueueMidTaskHaltsTheRunningActionCleanly) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(0, 100, 0));
  t.worker = "W1";
  agent.receive(make_queue(1, {execute(t, 0, 100, Vec3(0, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::monitor}));
  // Same kind, same task id, another worker: noticed.
  model::Task t2 = t;
  t2.worker = "W2";
  agent.receive(make_queue(2, {execute(t2, 11, 100, Vec3(0, 0, 0))}));
  r.run_until(12);
  EXPECT_EQ(ctrl.cancels, 1);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::halted);
  EXPECT_EQ(r.outcomes[0].plan_version, 1U);
  EXPECT_NEAR(r.outcomes[0].work_done, 11.0, 1e-9);
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::monitor, K::monitor}));
  EXPECT_EQ(ctrl.started[1].worker, "W2");
  EXPECT_EQ(agent.plan_version(), 2U);
}

TEST_F(AgentTest, NewQueueKeepingTheSameWorkContinuesIt) {
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(0, 100, 0));
  t.worker = "W1";
  agent.receive(make_queue(1, {execute(t, 0, 100, Vec3(0, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  QueuedStep same = execute(t, 0, 30, Vec3(0, 0, 0));  // the planner shortens the fragment
  agent.receive(make_queue(2, {same}));
  r.run_until(31);
  // Not halted (one outcome, success): the running monitor is only re-timed to the work the
  // new plan leaves when it is applied at the 11 s tick, 30 - 11 s.
  ASSERT_EQ(ctrl.count(K::monitor), 2);
  EXPECT_NEAR(ctrl.started[0].duration, 100.0, 1e-9);
  EXPECT_NEAR(ctrl.started[1].duration, 19.0, 1e-9);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_DOUBLE_EQ(r.outcomes[0].time, 30.0);
  EXPECT_EQ(r.outcomes[0].plan_version, 2U);
}

TEST_F(AgentTest, NewQueueShorteningTheImageWorkInProgressRetimesIt) {
  // A fragment inspect piece the planner shortens (parallel pieces rebalanced): the running
  // image is re-timed to the work the new plan leaves, as a monitor is. It kept its first
  // duration before, working (and spending) 70 s the plan no longer gave it. (This controller
  // ends an image only when told: the simulated one ends it on time, SimCampaignLong.)
  ctrl.polls_to_finish = 1000000;
  AgentBehaviorManager agent(config(), ctrl);
  model::Task t = task("F1", TaskKind::inspect, Vec3(0, 0, 0));
  t.duration = 100;
  t.split = model::SplitPolicy::fragment;
  agent.receive(make_queue(1, {execute(t, 0, 100, Vec3(0, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::take_image}));
  agent.receive(make_queue(2, {execute(t, 0, 30, Vec3(0, 0, 0))}));
  r.run_until(20);
  // Not halted: the same image goes on, its command re-timed once, to 30 - 11 s (the new
  // queue is applied at the 11 s tick).
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::take_image, K::take_image}));
  EXPECT_NEAR(ctrl.started[0].duration, 100.0, 1e-9);
  EXPECT_NEAR(ctrl.started[1].duration, 19.0, 1e-9);
  EXPECT_EQ(ctrl.cancels, 0);
  EXPECT_TRUE(r.outcomes.empty());
  EXPECT_EQ(agent.plan_version(), 2U);
}

/// Monitor task M1 of worker W1, `duration` s of work.
model::Task monitor_task(double duration) {
  model::Task t = task("M1", TaskKind::monitor, Vec3(0, 100, 0));
  t.worker = "W1";
  t.duration = duration;
  return t;
}

/// An execute step of `t` at the origin from `start` to `end`, its work from `offset`.
QueuedStep piece(const model::Task& t, double start, double end, double offset) {
  QueuedStep q = execute(t, start, end, Vec3(0, 0, 0));
  q.step.offset = offset;
  return q;
}

TEST_F(AgentTest, AStepReBasedOntoItsProgressReportsWhereItsRunBegan) {
  AgentBehaviorManager agent(config(), ctrl);
  const model::Task t = monitor_task(100);
  agent.receive(make_queue(1, {piece(t, 0, 100, 0)}));
  Runner r(agent);
  r.run_until(10);
  // A plan made from the reported progress re-bases the running step: the rest, from offset 10.
  agent.receive(make_queue(2, {piece(t, 10, 100, 10)}));
  r.run_until(30);
  agent.receive(make_queue(3, {piece(t, 30, 100, 30)}));  // and once more, from offset 30
  r.run_until(101);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_EQ(r.outcomes[0].plan_version, 3U);
  EXPECT_DOUBLE_EQ(r.outcomes[0].offset, 30.0);
  ASSERT_TRUE(r.outcomes[0].run_from.has_value());
  EXPECT_DOUBLE_EQ(*r.outcomes[0].run_from, 0.0);  // the run began under plan 1
  EXPECT_NEAR(r.outcomes[0].offset + r.outcomes[0].work_done, 100.0, 1e-6);
}

TEST_F(AgentTest, AStepNotContinuedReportsNoEarlierRunStart) {
  AgentBehaviorManager agent(config(), ctrl);
  const model::Task t = monitor_task(100);
  agent.receive(make_queue(1, {piece(t, 0, 50, 50)}));  // a later piece, begun afresh
  Runner r(agent);
  r.run_until(10);
  QueuedStep other = piece(t, 10, 60, 50);
  other.task->worker = "W2";  // other work: the running step is halted
  agent.receive(make_queue(2, {other}));
  r.run_until(11);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::halted);
  EXPECT_DOUBLE_EQ(r.outcomes[0].offset, 50.0);
  EXPECT_FALSE(r.outcomes[0].run_from.has_value());
}

TEST_F(AgentTest, RelayCreditFromAnotherUavDoesNotStretchTheRunningFragment) {
  // With the work deciding (as in the simulator), a new plan whose offset also counts another
  // UAV's late-reported work asks for `length` more seconds from now: no more.
  AgentConfig c = config();
  c.late_monitor_full_length = true;
  AgentBehaviorManager agent(c, ctrl);
  const model::Task t = monitor_task(200);
  agent.receive(make_queue(1, {piece(t, 0, 100, 0)}));
  Runner r(agent);
  r.run_until(10);
  // Offset 50: 10 s of its own and 40 s another relay member reported late.
  agent.receive(make_queue(2, {piece(t, 10, 30, 50)}));
  r.run_until(35);
  // Continued (one outcome, success), re-timed to `length` (20 s) more seconds from now.
  ASSERT_EQ(ctrl.count(K::monitor), 2);
  EXPECT_NEAR(ctrl.started[1].duration, 20.0, 1e-9);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_NEAR(r.outcomes[0].time, 30.0, 1.0 + 1e-9);
  // The new offset is beyond the work this UAV did: its run begins anew there (the other
  // member's part is that member's to report).
  EXPECT_DOUBLE_EQ(r.outcomes[0].offset, 50.0);
  EXPECT_FALSE(r.outcomes[0].run_from.has_value());
}

TEST_F(AgentTest, OtherWaypointOfTheSameTaskIsNoticed) {
  ctrl.polls_to_finish = 100;
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0))}));
  Runner r(agent);
  r.run_until(3);
  agent.receive(make_queue(2, {inspect("I1", Vec3(20, 0, 0))}));
  r.run_until(4);
  EXPECT_EQ(ctrl.cancels, 1);
  ASSERT_EQ(ctrl.started.size(), 2U);
  EXPECT_EQ(ctrl.started[1].target, Vec3(20, 0, 0));
}

TEST_F(AgentTest, StaleAndForeignQueuesAreIgnored) {
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(3, {simple(StepKind::wait, "", Vec3(0, 0, 0), 0, 100)}));
  Runner r(agent);
  r.run_until(2);
  agent.receive(make_queue(2, {inspect("I1", Vec3(10, 0, 0))}));
  TaskQueue other = make_queue(9, {inspect("I1", Vec3(10, 0, 0))});
  other.uav = "U2";
  agent.receive(other);
  r.run_until(5);
  EXPECT_EQ(agent.plan_version(), 3U);
  EXPECT_EQ(ctrl.count(K::go_to), 0);
}

TEST_F(AgentTest, LatestOfSeveralQueuesBetweenTicksWins) {
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0))}));
  agent.receive(make_queue(2, {inspect("I2", Vec3(20, 0, 0))}));
  Runner r(agent);
  r.run_until(0);
  EXPECT_EQ(agent.plan_version(), 2U);
  ASSERT_EQ(ctrl.started.size(), 1U);
  EXPECT_EQ(ctrl.started[0].target, Vec3(20, 0, 0));
}

TEST_F(AgentTest, BeaconsArePeriodicAndCarryTheState) {
  ctrl.polls_to_finish = 100;
  AgentBehaviorManager agent(config(), ctrl);
  agent.receive(make_queue(4, {inspect("I1", Vec3(10, 0, 0))}));
  agent.tick(0);
  auto b = agent.poll_beacon(0);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->uav, "U1");
  EXPECT_EQ(b->plan_version, 4U);
  EXPECT_EQ(b->current_step, 0);
  EXPECT_EQ(b->current_task, "I1");
  EXPECT_EQ(b->current_kind, "execute");
  EXPECT_EQ(b->bt_status, "RUNNING");
  EXPECT_DOUBLE_EQ(b->charge, 100.0);
  EXPECT_FALSE(agent.poll_beacon(0.5).has_value());
  EXPECT_TRUE(agent.poll_beacon(1.0).has_value());
}

TEST_F(AgentTest, CustomTreeUsesTheSameLeaves) {
  AgentConfig c = config();
  c.tree_xml = R"(<root BTCPP_format="4" main_tree_to_execute="Only">
    <BehaviorTree ID="Only">
      <Sequence>
        <Inverter><IsIdle/></Inverter>
        <GoTo target="{place}"/>
        <CompleteStep/>
      </Sequence>
    </BehaviorTree></root>)";
  AgentBehaviorManager agent(c, ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0)), inspect("I2", Vec3(20, 0, 0))}));
  Runner r(agent);
  r.run_until(10);
  EXPECT_EQ(ctrl.kinds(), (std::vector<K>{K::go_to, K::go_to}));
  EXPECT_EQ(r.outcomes.size(), 2U);
}

/// The test configuration with a custom tree: one Sequence of `children` (XML).
AgentConfig with_sequence_tree(const std::string& children) {
  AgentConfig c = config();
  c.tree_xml = R"(<root BTCPP_format="4" main_tree_to_execute="Only"><BehaviorTree ID="Only">
    <Sequence>)" +
               children + "</Sequence></BehaviorTree></root>";
  return c;
}

TEST_F(AgentTest, PublishedKeyALeafOverwroteIsWrittenAgainOnTheNextTick) {
  // The agent's value is unchanged between the ticks; the script's write in between must not
  // survive into the next tick ("no leaf ever reads a previous step's value").
  AgentBehaviorManager agent(with_sequence_tree(R"(
        <ScriptCondition code="step_length == 10 &amp;&amp; worker == 'W1'"/>
        <Script code="step_length := 42; worker := 'intruder'"/>)"),
                             ctrl);
  model::Task t = task("M1", TaskKind::monitor, Vec3(10, 0, 0));
  t.worker = "W1";
  agent.receive(make_queue(1, {execute(t, 1000, 1010, Vec3(10, 0, 0))}));
  const auto board = agent.tree().root_blackboard();
  for (int tick = 0; tick < 3; ++tick) {
    EXPECT_EQ(agent.tick(tick), bt::Status::Success) << "tick " << tick;
    EXPECT_EQ(board->get<double>("step_length"), 42.0);  // the script did write
    EXPECT_EQ(board->get<std::string>("worker"), "intruder");
  }
}

TEST_F(AgentTest, EveryPublishCountsAsAWriteForEntryWatchers) {
  // docs/agent.md: the keys are written before every tick, also when their value is unchanged.
  AgentBehaviorManager agent(with_sequence_tree(R"(
        <WasEntryUpdated entry="place"/>
        <WasEntryUpdated entry="worker"/>
        <WasEntryUpdated entry="step_start"/>)"),
                             ctrl);
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0), 1000)}));
  for (int tick = 0; tick < 3; ++tick) {
    EXPECT_EQ(agent.tick(tick), bt::Status::Success) << "tick " << tick;
  }
}

TEST_F(AgentTest, HomeKeysFollowTheRefugeAlsoWhileTheStepStaysTheSame) {
  // The refuge is chosen when the agent is idle or latches low battery, and forgotten with a
  // new queue: home / home_station follow it, also when the current step does not change.
  AgentConfig c = with_sequence_tree("<AlwaysSuccess/>");
  c.stations = {{"S1", Vec3(0, 0, 0)}, {"S2", Vec3(50, 0, 0)}};
  AgentBehaviorManager agent(c, ctrl);
  ctrl.state.position = Vec3(45, 0, 0);
  const auto board = agent.tree().root_blackboard();
  agent.tick(0);  // idle: the nearest station
  EXPECT_EQ(board->get<std::string>("home_station"), "S2");
  EXPECT_EQ(board->get<Vec3>("home"), Vec3(50, 0, 0));
  agent.receive(make_queue(1, {inspect("I1", Vec3(10, 0, 0), 1000)}));
  agent.tick(1);  // a queue: the configured home
  EXPECT_EQ(board->get<std::string>("home_station"), "S1");
  ctrl.state.charge = 15;  // below enough_charge (20), above critical (10): same step
  agent.tick(2);
  EXPECT_EQ(board->get<std::string>("home_station"), "S2");
  EXPECT_EQ(board->get<std::string>("charging_station"), "S2");
  EXPECT_EQ(board->get<Vec3>("home"), Vec3(50, 0, 0));
  EXPECT_EQ(agent.current_step(), std::optional<std::size_t>(0));
}

TEST_F(AgentTest, BadCustomTreeIsALoadError) {
  AgentConfig c = config();
  c.tree_xml = R"(<root BTCPP_format="4"><BehaviorTree ID="X"><NoSuchLeaf/></BehaviorTree></root>)";
  EXPECT_ANY_THROW(AgentBehaviorManager(c, ctrl));
}

}  // namespace
}  // namespace linecrew::agent
