// The agent never spends energy its plan did not give it without checking the landing margin:
// one test (at least) per kind of unplanned movement — the own tool-drop detour, the tool
// fetch, the hand-over chase, the late monitor fragment, the monitor following its worker,
// the paused hover, the idle flight to a station — plus the safety net and the two fixes
// that keep a followed plan's energy as planned (work not started ahead of the plan, the next
// step's command on the tick the previous one ends).
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/agent_support.hpp"
#include "agent/fake_controller.hpp"
#include "linecrew/agent/agent.hpp"

namespace linecrew::agent {
namespace {

using testing::FakeController;
using K = CommandKind;
using namespace test;  // NOLINT: queue builders and the runner

const Vec3 kStation(0, 0, 0);
const Vec3 kDepot(100, 0, 0);  // keeps the wrench
const Vec3 kWorker(0, 100, 0);

/// Speed 5 m/s, every rate 1 except hover 0.5, capacity 100, reserve 10, one station at the
/// origin: from kWorker the landing costs 20. The agent's own thresholds are off, as in the
/// simulator: only the landing margin acts.
AgentConfig guarded() {
  AgentConfig c = config();
  c.critical_charge = 0.0;
  c.enough_charge = 0.0;
  c.watchdog_timeout = 0.0;
  c.speed = 5.0;
  c.stations = {{"S1", kStation}};
  c.tool_handling_time = 5.0;
  model::BatterySpec battery;
  battery.capacity = 100.0;
  battery.reserve = 10.0;
  battery.hover_rate = 0.5;
  c.battery = battery;
  return c;
}

model::Task deliver_task(const std::string& id) {
  model::Task t = task(id, TaskKind::deliver, kWorker);
  t.worker = "W1";
  t.tool = "wrench";
  t.duration = 5;
  return t;
}

model::Task monitor_task(const std::string& id) {
  model::Task t = task(id, TaskKind::monitor, kWorker);
  t.worker = "W1";
  return t;
}

bool has_reason(const std::vector<TaskOutcome>& outcomes, const std::string& part) {
  return std::any_of(outcomes.begin(), outcomes.end(), [&](const TaskOutcome& o) {
    return o.reason.find(part) != std::string::npos;
  });
}

class UnplannedMovement : public ::testing::Test {
 protected:
  UnplannedMovement() {
    ctrl.state.position = kStation;
    ctrl.state.landed = true;
  }
  /// Lands carrying a wrench nobody needs, with an inspection at kWorker starting at 60.
  void carry_unneeded_wrench(double charge) {
    ctrl.state.charge = charge;
    ctrl.state.has_tool = true;
    ctrl.state.tool = "wrench";
  }
  FakeController ctrl;
};

// --- the own tool-drop detour ------------------------------------------------------------------

TEST_F(UnplannedMovement, OwnDropDetourIsMadeWhenTheQueueKeepsItsReserve) {
  carry_unneeded_wrench(100.0);  // the detour (about 89 with the rest of the queue) fits
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {inspect("T1", kWorker, 60.0, 5.0)}));
  Runner r(agent);
  r.run_until(10);
  ASSERT_GE(ctrl.started.size(), 2U);
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
  EXPECT_EQ(ctrl.started[0].target, kDepot);
  EXPECT_EQ(ctrl.started[1].kind, K::drop_tool);
}

TEST_F(UnplannedMovement, OwnDropDetourThatWouldCrossTheReserveIsNotMade) {
  carry_unneeded_wrench(80.0);  // straight: 45 + reserve; via the depot: about 89
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {inspect("T1", kWorker, 60.0, 5.0)}));
  Runner r(agent);
  r.run_until(70);
  EXPECT_EQ(ctrl.count(K::drop_tool), 0);
  ASSERT_FALSE(ctrl.started.empty());
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
  EXPECT_EQ(ctrl.started[0].target, kWorker);  // the plan's own flight, just in time
  EXPECT_TRUE(ctrl.state.has_tool);
  ASSERT_FALSE(r.outcomes.empty());
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_FALSE(agent.emergency());
}

TEST_F(UnplannedMovement, OwnDropDetourThatWouldMakeTheNextStepLateIsNotMade) {
  carry_unneeded_wrench(100.0);
  AgentBehaviorManager agent(guarded(), ctrl);
  // Via the depot it would arrive at about 53 for a start at 45.
  agent.receive(make_queue(1, {inspect("T1", kWorker, 45.0, 5.0)}));
  Runner r(agent);
  r.run_until(55);
  EXPECT_EQ(ctrl.count(K::drop_tool), 0);
  EXPECT_EQ(ctrl.started[0].target, kWorker);
}

// --- the tool fetch for a delivery -------------------------------------------------------------

TEST_F(UnplannedMovement, ToolFetchTheReserveCannotPayForFailsTheStepVisibly) {
  ctrl.state.charge = 60.0;  // the fetch via the depot needs about 86
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {execute(deliver_task("D1"), 60.0, 65.0, kWorker)}));
  Runner r(agent);
  r.run_until(5);
  ASSERT_FALSE(r.outcomes.empty());
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::failure);
  EXPECT_NE(r.outcomes[0].reason.find("landing margin"), std::string::npos) << r.outcomes[0].reason;
  for (const auto& c : ctrl.started) EXPECT_NE(c.target, kDepot);
}

// --- the hand-over chasing a walking worker ----------------------------------------------------

class HandOverChase : public UnplannedMovement {
 protected:
  HandOverChase() {
    ctrl.state.position = kWorker;
    ctrl.state.landed = false;
    ctrl.state.has_tool = true;
    ctrl.state.tool = "wrench";
    ctrl.polls_to_finish = 1000;  // the worker keeps walking: the hand-over never completes
  }
  /// Runs one tick at a time, moving the UAV `step` metres north and draining `drain` per tick
  /// once the hand-over runs (the controller follows the worker), until `until`.
  void chase(Runner& r, double step, double until, double drain = 0.0) {
    while (r.t <= until) {
      r.run_until(r.t);
      if (ctrl.current && ctrl.current->kind == K::hand_over_tool) {
        ctrl.state.position.y() += step;
        ctrl.state.charge -= drain;
      }
    }
  }
};

TEST_F(HandOverChase, IsGivenUpBeyondTheDistanceBound) {
  ctrl.state.charge = 100.0;
  AgentBehaviorManager agent(guarded(), ctrl);  // max_chase_distance 15 m
  agent.receive(make_queue(1, {execute(deliver_task("D1"), 0.0, 5.0, kWorker)}));
  Runner r(agent);
  chase(r, 2.0, 12.0);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::failure);
  EXPECT_NE(r.outcomes[0].reason.find("worker out of reach"), std::string::npos);
  EXPECT_GE(ctrl.cancels, 1);
  EXPECT_LE(ctrl.state.position.y() - kWorker.y(), 15.0 + 2.0 * 2);  // stopped at the bound
  EXPECT_FALSE(agent.emergency());
}

TEST_F(HandOverChase, IsGivenUpBeyondTheTimeBound) {
  ctrl.state.charge = 100.0;
  AgentBehaviorManager agent(guarded(), ctrl);  // 5 s planned + max_chase_time 10 s
  agent.receive(make_queue(1, {execute(deliver_task("D1"), 0.0, 5.0, kWorker)}));
  Runner r(agent);
  chase(r, 0.2, 30.0);  // slow enough to stay within the distance bound
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_NE(r.outcomes[0].reason.find("worker out of reach"), std::string::npos);
  EXPECT_GE(r.outcomes[0].time, 15.0);
  EXPECT_LE(r.outcomes[0].time, 17.0);
}

TEST_F(HandOverChase, ThatWouldCrossTheLandingMarginSendsTheUavToLand) {
  ctrl.state.charge = 36.0;  // at the worker: 5 of work + 20 home + reserve 10 = 35
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {execute(deliver_task("D1"), 0.0, 5.0, kWorker)}));
  Runner r(agent);
  // Each second 4 m farther (+0.8 to fly home) and 1 used for 1 of work done: the slack shrinks
  // by 0.8 per second, below the noise (1) after 3 s, 12 m away (within the distance bound).
  chase(r, 4.0, 3.0, 1.0);  // (the safety net alone would act only a second later)
  EXPECT_TRUE(agent.emergency());
  EXPECT_TRUE(has_reason(r.outcomes, "battery critical"));
  EXPECT_EQ(ctrl.started.back().kind, K::go_to);
  EXPECT_EQ(ctrl.started.back().target, kStation);
}

// --- the late monitor fragment -----------------------------------------------------------------

class LateMonitor : public UnplannedMovement {
 protected:
  LateMonitor() {
    ctrl.state.position = kWorker;
    ctrl.state.landed = false;
  }
  AgentConfig late_config() {
    AgentConfig c = guarded();
    c.late_monitor_full_length = true;
    return c;
  }
  /// A 20 s fragment planned for [0, 20], reached at 30.
  TaskQueue late_fragment() { return make_queue(1, {execute(monitor_task("M1"), 0, 20, kWorker)}); }
};

TEST_F(LateMonitor, RunsItsFullLengthWhenTheReserveCoversIt) {
  ctrl.state.charge = 60.0;  // 20 of work + 20 home + reserve 10 = 50
  AgentBehaviorManager agent(late_config(), ctrl);
  agent.receive(late_fragment());
  Runner r(agent);
  r.t = 30.0;
  r.run_until(51.0);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::success);
  EXPECT_NEAR(r.outcomes[0].work_done, 20.0, 1e-9);
  EXPECT_FALSE(agent.emergency());
}

TEST_F(LateMonitor, IsNotRunWhenItsFullLengthWouldCrossTheReserve) {
  ctrl.state.charge = 45.0;  // 5 short of 20 + 20 + 10
  AgentBehaviorManager agent(late_config(), ctrl);
  agent.receive(late_fragment());
  Runner r(agent);
  r.t = 30.0;
  r.run_until(31.0);
  EXPECT_TRUE(agent.emergency());
  EXPECT_TRUE(has_reason(r.outcomes, "battery critical"));
  EXPECT_EQ(ctrl.started.back().kind, K::go_to);
  EXPECT_EQ(ctrl.started.back().target, kStation);
}

TEST_F(LateMonitor, StopsOnceTheChargeLeftNoLongerCoversTheRest) {
  ctrl.state.charge = 60.0;
  AgentBehaviorManager agent(late_config(), ctrl);
  agent.receive(late_fragment());
  Runner r(agent);
  r.t = 30.0;
  r.run_until(35.0);  // 5 s monitored
  EXPECT_FALSE(agent.emergency());
  ctrl.state.charge = 40.0;  // drained faster than modelled: 15 s of work + 20 + 10 > 40
  r.run_until(36.0);
  EXPECT_TRUE(agent.emergency());
  ASSERT_FALSE(r.outcomes.empty());
  EXPECT_EQ(r.outcomes[0].reason, "battery critical");
  EXPECT_NEAR(r.outcomes[0].work_done, 6.0, 1e-9);  // the work done is reported
}

// --- the monitor following its worker ----------------------------------------------------------

TEST_F(UnplannedMovement, MonitorFollowingItsWorkerStopsAtTheLandingMargin) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 61.0;  // at the viewpoint: 30 of work + 20 + 10 = 60
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {execute(monitor_task("M1"), 0, 30, kWorker)}));
  Runner r(agent);
  r.run_until(2.0);
  EXPECT_FALSE(agent.emergency());
  ctrl.state.position = Vec3(0, 130, 0);  // followed the worker 30 m away: 27 + 26 + 10 > 61
  r.run_until(3.0);
  EXPECT_TRUE(agent.emergency());
  EXPECT_TRUE(has_reason(r.outcomes, "battery critical"));
}

// --- the hover while the planner is silent -----------------------------------------------------

TEST_F(UnplannedMovement, PausedHoverStopsAtTheLandingMargin) {
  AgentConfig c = guarded();
  c.pause_after = 0.5;
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 40.0;  // an image of 5 + 20 + 10 = 35: 5 left
  AgentBehaviorManager agent(c, ctrl);
  agent.receive(make_queue(1, {inspect("T1", kWorker, 0.5, 5.0)}));
  Runner r(agent);
  r.beacons = false;  // the planner is silent from the start
  r.run_until(2.0);
  EXPECT_EQ(ctrl.count(K::take_image), 0);  // paused: hovering instead
  EXPECT_FALSE(agent.emergency());
  ctrl.state.charge = 33.0;  // the hover has used the margin
  r.run_until(3.0);
  EXPECT_TRUE(agent.emergency());
  EXPECT_EQ(ctrl.started.back().target, kStation);
}

// --- the idle flight to a station --------------------------------------------------------------

TEST_F(UnplannedMovement, IdleUavShortOfTheMarginGoesStraightToTheStationAndReports) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 25.0;  // the flight costs 20: below reserve on arrival, but it gets there
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {}));  // nothing to do (e.g. after a battery-fault replan)
  Runner r(agent);
  r.run_until(0.0);
  EXPECT_TRUE(agent.emergency());  // reported: the beacon says so
  const auto b = agent.poll_beacon(0.0);
  ASSERT_TRUE(b.has_value());
  EXPECT_TRUE(b->emergency);
  ASSERT_FALSE(ctrl.started.empty());
  EXPECT_EQ(ctrl.started[0].kind, K::go_to);
  EXPECT_EQ(ctrl.started[0].target, kStation);
  r.run_until(3.0);
  EXPECT_EQ(ctrl.started.back().kind, K::land_and_charge);
}

TEST_F(UnplannedMovement, IdleUavThatCannotReachAnyStationLandsWhereItIs) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 15.0;  // the flight costs 20
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {}));
  Runner r(agent);
  r.run_until(0.0);
  EXPECT_EQ(ctrl.count(K::go_to), 0);
  ASSERT_FALSE(ctrl.started.empty());
  EXPECT_EQ(ctrl.started.back().kind, K::hold);
  EXPECT_EQ(ctrl.started.back().station, kLandWhereItIs);
  ctrl.state.landed = true;          // the controller lands it
  agent.receive(make_queue(2, {}));  // a new (empty) plan does not make it take off
  r.run_until(10.0);
  EXPECT_EQ(ctrl.count(K::go_to), 0);
  EXPECT_TRUE(ctrl.state.landed);
}

TEST_F(UnplannedMovement, UavStartingAirborneWithAnEmptyBatteryLandsAtOnce) {
  ctrl.state.position = Vec3(50, 50, 20);
  ctrl.state.landed = false;
  ctrl.state.charge = 0.0;
  AgentBehaviorManager agent(guarded(), ctrl);
  Runner r(agent);
  r.run_until(0.0);  // before any plan
  ASSERT_EQ(ctrl.started.size(), 1U);
  EXPECT_EQ(ctrl.started[0].kind, K::hold);
  EXPECT_EQ(ctrl.started[0].station, kLandWhereItIs);
}

// --- the safety net ----------------------------------------------------------------------------

TEST_F(UnplannedMovement, PlannedStepThatNoLongerKeepsTheMarginSendsTheUavToLand) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 100.0;
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {inspect("T1", Vec3(0, 200, 0), 0.0, 5.0)}));
  Runner r(agent);
  r.run_until(0.0);
  ctrl.state.charge = 25.0;  // a battery fault: reserve 10 + 20 home no longer covered
  r.run_until(1.0);
  EXPECT_TRUE(agent.emergency());
  EXPECT_TRUE(has_reason(r.outcomes, "battery critical"));
  EXPECT_EQ(ctrl.started.back().target, kStation);
}

TEST_F(UnplannedMovement, QueueAskingForMoreThanTheBatteryHoldsIsReportedAtOnce) {
  // Planned from an old state (a beacon from before a drop-out): 60 s of monitoring, 20 home,
  // reserve 10 — with 50 left.
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 50.0;
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {execute(monitor_task("M1"), 0, 60, kWorker)}));
  Runner r(agent);
  r.run_until(0.0);
  EXPECT_TRUE(agent.emergency());
  EXPECT_TRUE(has_reason(r.outcomes, "battery critical"));
  EXPECT_EQ(ctrl.count(K::monitor), 0);
  EXPECT_EQ(ctrl.started.back().target, kStation);
}

TEST_F(UnplannedMovement, QueueSendingAShortUavToARechargeIsFollowed) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 25.0;  // below reserve + flight: the planner sends it to recharge first
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(
      1, {simple(StepKind::recharge, "S1", kStation, 20, 100), inspect("T1", kWorker, 150, 5)}));
  Runner r(agent);
  r.run_until(3.0);
  EXPECT_FALSE(agent.emergency());
  EXPECT_EQ(ctrl.started.front().target, kStation);
  EXPECT_EQ(ctrl.started.back().kind, K::land_and_charge);
}

TEST_F(UnplannedMovement, NoChecksWithoutABattery) {
  AgentConfig c = guarded();
  c.battery.reset();
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 15.0;
  AgentBehaviorManager agent(c, ctrl);
  agent.receive(make_queue(1, {}));
  Runner r(agent);
  r.run_until(0.0);
  EXPECT_FALSE(agent.emergency());
  EXPECT_EQ(ctrl.started.back().kind, K::go_to);  // the old behaviour: home, whatever the charge
}

// --- a followed plan spends what it planned ----------------------------------------------------

TEST_F(UnplannedMovement, WorkTheNewPlanStartsLaterWaitsForItsStart) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 100.0;
  AgentBehaviorManager agent(guarded(), ctrl);
  const model::Task t = monitor_task("M1");
  agent.receive(make_queue(1, {execute(t, 0, 40, kWorker)}));
  Runner r(agent);
  r.run_until(10.0);
  QueuedStep later = execute(t, 30, 60, kWorker);  // the new plan: hover until 30
  later.step.offset = 11.0;
  agent.receive(make_queue(2, {later}));
  r.run_until(29.0);
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(r.outcomes[0].outcome, OutcomeKind::halted);  // the work so far is reported
  EXPECT_NEAR(r.outcomes[0].work_done, 11.0, 1e-9);
  EXPECT_EQ(ctrl.count(K::monitor), 1);
  EXPECT_EQ(ctrl.started.back().kind, K::hold);
  r.run_until(30.0);
  EXPECT_EQ(ctrl.count(K::monitor), 2);  // from the plan's start
}

TEST_F(UnplannedMovement, NextStepsCommandStartsOnTheTickThePreviousStepEnds) {
  ctrl.state.position = kWorker;
  ctrl.state.landed = false;
  ctrl.state.charge = 100.0;
  ctrl.polls_to_finish = 1;
  AgentBehaviorManager agent(guarded(), ctrl);
  agent.receive(make_queue(1, {inspect("T1", kWorker, 0.0, 1.0), inspect("T2", kStation, 0, 1)}));
  Runner r(agent);
  r.run_until(0.0);
  ASSERT_EQ(ctrl.kinds(), (std::vector<K>{K::take_image}));
  r.run_until(1.0);  // the image is done and, on the same tick, the flight to T2 starts
  ASSERT_EQ(r.outcomes.size(), 1U);
  EXPECT_EQ(ctrl.kinds(), (std::vector<K>{K::take_image, K::go_to}));
}

}  // namespace
}  // namespace linecrew::agent
