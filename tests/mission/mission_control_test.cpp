// MissionControl alone, fed scripted beacons, outcomes and crew requests (no simulator): every
// trigger fires exactly when it should, outcomes count once, the watchdog absorbs short silences.
#include <gtest/gtest.h>

#include "mission/mission_support.hpp"

namespace linecrew {
namespace {

using agent::OutcomeKind;
using mission::Trigger;
using testing::Script;
using testing::two_uav_scenario;

/// Both UAVs beacon every second from `from` to `to`, except `silent` in [silent_from, silent_to].
void beacons(Script& s, double from, double to, const std::string& silent = {},
             double silent_from = 0, double silent_to = -1) {
  for (double t = from; t <= to + 1e-9; t += 1.0) {
    for (const char* uav : {"U1", "U2"})
      if (uav != silent || t < silent_from || t > silent_to) s.hear(s.beacon(uav, t), t);
    s.tick(t);
  }
}

TEST(MissionControl, FirstTickMakesTheInitialPlanAndQueuesEveryUav) {
  Script s(two_uav_scenario());
  EXPECT_FALSE(s.control.has_plan());
  s.tick(0);
  ASSERT_EQ(s.control.replans().size(), 1u);
  EXPECT_EQ(s.control.replans()[0].triggers, std::vector<Trigger>{Trigger::initial});
  EXPECT_EQ(s.all<mission::QueueIssued>().size(), 2u);
  EXPECT_EQ(s.queue("U1").plan_version, 1u);
  EXPECT_EQ(s.control.planner_beacon(3).plan_version, 1u);
  int planned = 0;
  for (const char* uav : {"U1", "U2"}) planned += s.first_execute(uav) >= 0 ? 1 : 0;
  EXPECT_GE(planned, 1);
}

TEST(MissionControl, BriefDropoutBelowTheWatchdogTimeoutCausesNoReplan) {
  Script s(two_uav_scenario());   // watchdog 5 s
  beacons(s, 0, 20, "U1", 5, 9);  // heard at 4 and 10: never silent > 5 s at a check
  EXPECT_EQ(s.control.replans().size(), 1u);
  EXPECT_TRUE(s.all<mission::UavWatch>().empty());
  EXPECT_FALSE(s.control.lost(0));
}

TEST(MissionControl, LongDropoutLosesTheUavAndReassignsItsWorkThenItComesBack) {
  Script s(two_uav_scenario());
  s.tick(0);
  beacons(s, 1, 30, "U1", 3, 14);  // last heard at 2; lost once silence > 5 s
  const auto watch = s.all<mission::UavWatch>();
  ASSERT_EQ(watch.size(), 2u);
  EXPECT_EQ(watch[0].change, mission::UavChange::lost);
  EXPECT_EQ(watch[0].uav, "U1");
  EXPECT_DOUBLE_EQ(watch[0].time, 8.0);  // first check with silence > 5 s
  EXPECT_EQ(watch[1].change, mission::UavChange::back);
  EXPECT_DOUBLE_EQ(watch[1].time, 15.0);
  EXPECT_EQ(s.replans_with(Trigger::uav_lost), 1);
  EXPECT_EQ(s.replans_with(Trigger::uav_back), 1);
  // The plan made when U1 was lost gives it nothing and U2 everything.
  const auto& lost_plan = s.control.replans()[1];
  EXPECT_EQ(lost_plan.triggers, std::vector<Trigger>{Trigger::uav_lost});
  EXPECT_EQ(lost_plan.time, 8.0);
  bool checked = false;
  for (const auto& q : s.all<mission::QueueIssued>()) {
    if (q.queue.plan_version != lost_plan.version) continue;
    checked = true;
    if (q.queue.uav == "U1") {
      EXPECT_TRUE(q.queue.steps.empty());
    }
    if (q.queue.uav == "U2") {
      int executes = 0;
      for (const auto& st : q.queue.steps) executes += st.step.kind == model::StepKind::execute;
      EXPECT_EQ(executes, 2);
    }
  }
  EXPECT_TRUE(checked);
  EXPECT_FALSE(s.control.lost(0));
}

TEST(MissionControl, TaskFinishedTriggersOnceAndTheTaskIsNeverPlannedAgain) {
  Script s(two_uav_scenario());
  s.tick(0);
  std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const auto step = static_cast<std::size_t>(s.first_execute(uav));
  const std::string task = s.queue(uav).steps[step].step.task;
  const auto done = s.outcome(uav, step, 12, OutcomeKind::success);
  s.hear(done, 12);
  const std::size_t after = s.log.size();
  s.tick(12);
  EXPECT_EQ(s.replans_with(Trigger::task_finished), 1);
  EXPECT_EQ(s.control.find_task(task)->state, mission::TaskState::done);
  EXPECT_FALSE(s.planned_after(after, task));
  for (const auto& t : s.control.problem(12).tasks) EXPECT_NE(t.id, task);
  // The same outcome again (a duplicated message) changes nothing.
  s.hear(done, 13);
  s.tick(13);
  EXPECT_EQ(s.replans_with(Trigger::task_finished), 1);
  const auto heard = s.all<mission::OutcomeHeard>();
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[0].use, mission::OutcomeUse::counted);
  EXPECT_EQ(heard[1].use, mission::OutcomeUse::duplicate);
  EXPECT_EQ(s.all<mission::TaskClosed>().size(), 1u);
  const auto summary = s.control.summary(13);
  EXPECT_EQ(summary.tasks_done, 1);
}

TEST(MissionControl, FailureCountsOnceAndTheRetryLimitFailsTheTask) {
  mission::MissionConfig config;
  config.retry_limit = 1;
  Script s(two_uav_scenario(), config);
  s.tick(0);
  const std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  auto step = static_cast<std::size_t>(s.first_execute(uav));
  const std::string task = s.queue(uav).steps[step].step.task;
  const auto failed = s.outcome(uav, step, 5, OutcomeKind::failure, "camera");
  s.hear(failed, 5);
  s.hear(failed, 5);  // received twice
  s.tick(5);
  EXPECT_EQ(s.control.find_task(task)->failures, 1);
  EXPECT_EQ(s.replans_with(Trigger::task_failed), 1);
  EXPECT_EQ(s.control.find_task(task)->state, mission::TaskState::open);
  // The second failure (of the new plan's step) is one more than the limit allows.
  std::string again;
  for (const char* u : {"U1", "U2"})
    for (std::size_t k = 0; k < s.queue(u).steps.size(); ++k)
      if (s.queue(u).steps[k].step.task == task) again = u, step = k;
  ASSERT_FALSE(again.empty());
  s.hear(s.outcome(again, step, 20, OutcomeKind::failure, "camera"), 20);
  s.tick(20);
  const auto* status = s.control.find_task(task);
  EXPECT_EQ(status->state, mission::TaskState::failed);
  EXPECT_EQ(status->reason, "camera");
  EXPECT_EQ(s.replans_with(Trigger::task_failed), 2);
  for (const auto& report : s.control.summary(20).tasks)
    if (report.task == task) {
      EXPECT_EQ(report.fate, mission::TaskFate::failed);
      EXPECT_EQ(report.failures, 2);
    }
}

TEST(MissionControl, AnOutcomeOfAnOlderPlanThanOneCountedIsStale) {
  Script s(two_uav_scenario());
  s.tick(0);
  const std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const auto step = static_cast<std::size_t>(s.first_execute(uav));
  const std::string task = s.queue(uav).steps[step].step.task;
  const agent::TaskOutcome old_failure = s.outcome(uav, step, 3, OutcomeKind::failure, "x");
  // An outcome of plan version 2 is counted (a travel step: nothing to credit) ...
  agent::TaskOutcome newer = old_failure;
  newer.plan_version = 2;
  newer.step_kind = model::StepKind::wait;
  newer.outcome = OutcomeKind::success;
  newer.time = 6;
  s.hear(newer, 6);
  // ... then the version-1 failure arrives late, after it: stale, not counted.
  s.hear(old_failure, 7);
  s.tick(7);
  const auto heard = s.all<mission::OutcomeHeard>();
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[1].use, mission::OutcomeUse::stale);
  EXPECT_EQ(s.control.find_task(task)->failures, 0);
  EXPECT_EQ(s.replans_with(Trigger::task_failed), 0);
}

TEST(MissionControl, CrewRequestsTriggerTheirReplansAndRepeatsAreRefused) {
  Script s(two_uav_scenario());
  s.tick(0);
  const model::Action extra{
      "N", 1.0, 0.0, std::nullopt,
      model::InspectRequest{{model::Vec3(5, 5, 5), model::Vec3(8, 8, 8)}, 2.0}};
  s.request(mission::NewAction{extra}, 2);
  s.tick(2);
  EXPECT_EQ(s.replans_with(Trigger::new_action), 1);
  EXPECT_NE(s.control.find_task("N/wp1"), nullptr);
  EXPECT_DOUBLE_EQ(s.control.find_task("N/wp0")->task.arrival_time, 2.0);
  s.request(mission::NewAction{extra}, 3);  // the same request delivered twice
  model::Action other = extra;
  other.priority = 5;
  s.request(mission::NewAction{other}, 3);  // a different action under a used id
  s.tick(3);
  EXPECT_EQ(s.replans_with(Trigger::new_action), 1);
  const auto refused = s.all<mission::RequestRefused>();
  ASSERT_EQ(refused.size(), 2u);
  EXPECT_EQ(refused[0].reason, "duplicate of a request already applied");
  EXPECT_EQ(refused[1].reason, "action id already in use");
  // An update dropping a waypoint cancels its task, keeps the other.
  model::Action shorter = extra;
  std::get<model::InspectRequest>(shorter.request).waypoints.pop_back();
  s.request(mission::UpdateAction{shorter}, 4);
  s.tick(4);
  EXPECT_EQ(s.replans_with(Trigger::action_updated), 1);
  EXPECT_EQ(s.control.find_task("N/wp1")->state, mission::TaskState::cancelled);
  EXPECT_EQ(s.control.find_task("N/wp0")->state, mission::TaskState::open);
  s.request(mission::CancelAction{"N"}, 5);
  s.tick(5);
  EXPECT_EQ(s.replans_with(Trigger::action_cancelled), 1);
  EXPECT_EQ(s.control.find_task("N/wp0")->state, mission::TaskState::cancelled);
  EXPECT_EQ(s.control.find_task("N/wp0")->reason, "action cancelled");
  s.request(mission::CancelAction{"N"}, 6);  // again: nothing left to cancel
  s.tick(6);
  EXPECT_EQ(s.replans_with(Trigger::action_cancelled), 1);
  EXPECT_EQ(s.all<mission::RequestRefused>().size(), 3u);
}

TEST(MissionControl, ReportedChargeFarBelowThePlanIsABatteryFaultOnce) {
  Script s(two_uav_scenario());
  s.tick(0);
  const std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const auto step = static_cast<std::size_t>(s.first_execute(uav));
  const double t = s.queue(uav).steps[step].step.start + 1.0;
  agent::Beacon b = s.working(uav, t, step, 1.0);
  b.charge = 1000 - t - 5;  // 0.5 % of capacity short: noise
  s.hear(b, t);
  s.tick(t);
  EXPECT_TRUE(s.all<mission::BatteryFault>().empty());
  b.charge = 52;  // the rest of the plan would cross the reserve (50)
  b.drain_factor = 1.5;
  s.hear(b, t + 0.5);
  s.tick(t + 0.5);
  const auto faults = s.all<mission::BatteryFault>();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].uav, uav);
  EXPECT_EQ(s.replans_with(Trigger::battery_fault), 1);
  // The next plan plans the UAV with its measured drain.
  const auto problem = s.control.problem(t + 1);
  EXPECT_DOUBLE_EQ(problem.scenario.uavs[*s.control.uav_index(uav)].battery.travel_rate, 1.5);
}

TEST(MissionControl, WorkAlmostDoneByALostUavIsHeldThenReleased) {
  mission::MissionConfig config;
  config.unconfirmed_hold = 10;
  Script s(two_uav_scenario(), config);
  s.tick(0);
  const std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const std::string other = uav == "U1" ? "U2" : "U1";
  const auto step = static_cast<std::size_t>(s.first_execute(uav));
  const std::string task = s.queue(uav).steps[step].step.task;
  const double length = s.queue(uav).steps[step].step.length;
  s.hear(s.working(uav, 1, step, length - 1.0), 1);  // 1 s from done, then silence
  s.tick(1);
  for (double t = 2; t <= 30; t += 1) {
    s.hear(s.beacon(other, t), t);
    s.tick(t);
    if (t == 7) {  // lost: the task is held, not given to the other UAV
      ASSERT_EQ(s.replans_with(Trigger::uav_lost), 1);
      EXPECT_TRUE(s.control.find_task(task)->held);
      for (const auto& pt : s.control.problem(t).tasks) EXPECT_NE(pt.id, task);
    }
  }
  EXPECT_EQ(s.replans_with(Trigger::work_released), 1);
  EXPECT_EQ(s.control.replans().back().time, 17.0);
  EXPECT_FALSE(s.control.find_task(task)->held);
}

TEST(MissionControl, AnAgentBackFromItsOwnEmergencyGetsAPlan) {
  Script s(two_uav_scenario());
  s.tick(0);
  agent::Beacon b = s.beacon("U2", 3);
  b.awaiting_plan = true;
  b.emergency = true;
  s.hear(b, 3);
  s.tick(3);
  const auto watch = s.all<mission::UavWatch>();
  ASSERT_EQ(watch.size(), 1u);
  EXPECT_EQ(watch[0].change, mission::UavChange::reconnected);
  EXPECT_EQ(s.replans_with(Trigger::uav_back), 1);
  EXPECT_EQ(s.queue("U2").plan_version, 2u);  // sent even if its steps did not change
  // A beacon sent before the new queue arrived asks for nothing more: the queue is sent again.
  const std::size_t queues = s.all<mission::QueueIssued>().size();
  b.time = 3.5;
  s.hear(b, 3.5);
  s.tick(3.5);
  EXPECT_EQ(s.replans_with(Trigger::uav_back), 1);
  EXPECT_EQ(s.all<mission::QueueIssued>().size(), queues + 1);
}

// An agent that stays in its emergency after the answer (e.g. an empty queue while it flies
// home) is not replanned on every beacon; a later emergency is a new request.
TEST(MissionControl, AnEmergencyIsAnsweredOnceWhileItLasts) {
  Script s(two_uav_scenario());
  s.tick(0);
  agent::Beacon b = s.beacon("U2", 3);
  b.awaiting_plan = true;
  b.emergency = true;
  s.hear(b, 3);
  s.tick(3);
  ASSERT_EQ(s.replans_with(Trigger::uav_back), 1);
  const std::uint64_t answer = s.queue("U2").plan_version;
  for (double t = 4; t <= 12; t += 1) {  // holds the answer, still in its emergency
    b = s.beacon("U2", t);
    b.plan_version = answer;
    b.awaiting_plan = true;
    b.emergency = true;
    s.hear(b, t);
    s.tick(t);
  }
  EXPECT_EQ(s.replans_with(Trigger::uav_back), 1);
  b = s.beacon("U2", 13);  // the emergency is over
  b.plan_version = answer;
  s.hear(b, 13);
  s.tick(13);
  b = s.beacon("U2", 14);  // a new one
  b.plan_version = answer;
  b.awaiting_plan = true;
  b.emergency = true;
  s.hear(b, 14);
  s.tick(14);
  EXPECT_EQ(s.replans_with(Trigger::uav_back), 2);
}

TEST(MissionControl, QueuesGoOnlyToUavsWhoseQueueChangedAndToAUavBack) {
  model::Scenario sc = two_uav_scenario();
  sc.uavs[1].capabilities = {"monitor"};  // U2 can do nothing here: its queue stays empty
  Script s(sc);
  beacons(s, 0, 2);
  ASSERT_EQ(s.queue("U2").plan_version, 1u);
  // A new inspection changes U1's queue only.
  s.request(mission::NewAction{{"N", 1.0, 0.0, std::nullopt,
                                model::InspectRequest{{model::Vec3(5, 5, 5)}, 2.0}}},
            3);
  s.tick(3);
  EXPECT_EQ(s.queue("U1").plan_version, 2u);
  EXPECT_EQ(s.queue("U2").plan_version, 1u);
  // U2 lost and back: it gets the plan made on its return although its steps are the same.
  beacons(s, 4, 20, "U2", 4, 12);
  ASSERT_EQ(s.replans_with(Trigger::uav_back), 1);
  EXPECT_EQ(s.queue("U2").plan_version, s.control.replans().back().version);
  EXPECT_TRUE(s.queue("U2").steps.empty());
}

TEST(MissionControl, AQueueLostInADropoutIsSentAgain) {
  Script s(two_uav_scenario());
  s.tick(0);
  agent::Beacon b = s.beacon("U1", 2);
  b.plan_version = 0;  // never got plan 1
  const std::size_t before = s.all<mission::QueueIssued>().size();
  s.hear(b, 2);
  const auto queues = s.all<mission::QueueIssued>();
  ASSERT_EQ(queues.size(), before + 1);
  EXPECT_EQ(queues.back().queue.uav, "U1");
  EXPECT_EQ(queues.back().queue.plan_version, 1u);
  EXPECT_EQ(s.control.replans().size(), 1u);
}

TEST(MissionControl, BeaconRecordsOffStillHearTheBeacon) {
  // Off, a beacon is not recorded as BeaconHeard; what it does (its state kept, a lost queue
  // sent again) is the same. On again, it is recorded again.
  Script s(two_uav_scenario());
  s.tick(0);
  const std::size_t heard_before = s.all<mission::BeaconHeard>().size();
  const std::size_t queues_before = s.all<mission::QueueIssued>().size();
  s.control.set_beacon_records(false);
  agent::Beacon b = s.beacon("U1", 2);
  b.plan_version = 0;  // never got plan 1
  b.charge = 900;
  s.hear(b, 2);
  EXPECT_EQ(s.all<mission::BeaconHeard>().size(), heard_before);
  EXPECT_EQ(s.all<mission::QueueIssued>().size(), queues_before + 1);
  EXPECT_DOUBLE_EQ(s.control.last_report(0).charge, 900);
  s.control.set_beacon_records(true);
  s.hear(s.beacon("U1", 3), 3);
  const auto heard = s.all<mission::BeaconHeard>();
  ASSERT_EQ(heard.size(), heard_before + 1);
  EXPECT_EQ(heard.back().beacon.time, 3);
}

TEST(MissionControl, BeaconsOfUnknownUavsOrOlderThanTheLastAreRefused) {
  Script s(two_uav_scenario());
  s.tick(0);
  s.hear(s.beacon("U1", 5), 5);
  agent::Beacon late = s.beacon("U1", 4);
  late.charge = 1;
  s.hear(late, 6);
  agent::Beacon stranger = s.beacon("U1", 6);
  stranger.uav = "U9";
  s.hear(stranger, 6);
  const auto refused = s.all<mission::RequestRefused>();
  ASSERT_EQ(refused.size(), 2u);
  EXPECT_EQ(refused[0].reason, "older than a beacon already heard");
  EXPECT_EQ(refused[1].target, "U9");
  EXPECT_DOUBLE_EQ(s.control.last_report(0).charge, 1000);
}

TEST(MissionControl, SummaryEnergyAndDistanceAreSummedOverConsecutiveBeacons) {
  Script s(two_uav_scenario());
  s.tick(0);
  auto at = [&s](const std::string& uav, double t, model::Vec3 position, double charge) {
    agent::Beacon b = s.beacon(uav, t);
    b.landed = false;
    b.position = position;
    b.charge = charge;
    s.hear(b, t);
  };
  using model::Vec3;
  at("U1", 1, Vec3(0, 0, 0), 1000);   // the first beacon heard starts the sums
  at("U1", 2, Vec3(3, 4, 0), 990);    // 5 m, 10 spent
  at("U1", 3, Vec3(3, 4, 12), 985);   // 12 m, 5 spent
  at("U1", 2.5, Vec3(99, 0, 0), 1);   // older than the last: refused, counts nothing
  at("U1", 4, Vec3(3, 4, 12), 1000);  // a recharge: +15 is not spending
  at("U1", 5, Vec3(0, 0, 12), 996);   // 5 m, 4 spent
  at("U1", 5, Vec3(0, 0, 12), 996);   // a network duplicate adds nothing
  at("U2", 1, Vec3(100, 0, 0), 900);  // heard once, far from its start: no chord from there
  const mission::Summary summary = s.control.summary(5);
  ASSERT_EQ(summary.uavs.size(), 2u);
  EXPECT_DOUBLE_EQ(summary.uavs[0].energy_used, 10 + 5 + 4);
  EXPECT_DOUBLE_EQ(summary.uavs[0].distance, 5 + 12 + 5);
  EXPECT_DOUBLE_EQ(summary.uavs[0].min_charge, 985);
  EXPECT_DOUBLE_EQ(summary.uavs[1].energy_used, 0);
  EXPECT_DOUBLE_EQ(summary.uavs[1].distance, 0);
  EXPECT_DOUBLE_EQ(summary.uavs[1].min_charge, 900);
  EXPECT_DOUBLE_EQ(summary.energy_used, 19);
  EXPECT_DOUBLE_EQ(summary.distance, 22);
}

TEST(MissionControl, ARestartedPlannerContinuesAboveTheAgentsVersionsAndSkipsFinishedWork) {
  mission::MissionConfig config;
  config.startup_wait = 3;
  Script s(two_uav_scenario(), config);
  // Replayed outcome of a plan the earlier planner made (version 6): I/wp0 finished.
  s.hear(Script::done_outcome("U1", 40, 6, 2, "I/wp0", 5), 100);
  agent::Beacon b1 = s.beacon("U1", 100);
  b1.plan_version = 7;
  s.hear(b1, 100);
  s.tick(100);
  EXPECT_FALSE(s.control.has_plan());  // U2 not heard yet, start-up wait not over
  agent::Beacon b2 = s.beacon("U2", 101);
  b2.plan_version = 7;
  s.hear(b2, 101);
  s.tick(101);
  ASSERT_TRUE(s.control.has_plan());
  EXPECT_EQ(s.control.plan().version, 8u);
  EXPECT_EQ(s.queue("U1").plan_version, 8u);
  EXPECT_EQ(s.control.find_task("I/wp0")->state, mission::TaskState::done);
  EXPECT_FALSE(s.planned_after(0, "I/wp0"));
  EXPECT_TRUE(s.planned_after(0, "I/wp1"));
}

TEST(MissionControl, AnOutcomeBeforeItsTaskIsRequestedCountsWhenItArrives) {
  Script s(two_uav_scenario());
  s.tick(0);
  s.hear(Script::done_outcome("U2", 9, 1, 0, "N/wp0", 2), 9);
  EXPECT_EQ(s.all<mission::OutcomeHeard>().back().use, mission::OutcomeUse::unknown_task);
  s.request(mission::NewAction{{"N", 1.0, 0.0, std::nullopt,
                                model::InspectRequest{{model::Vec3(5, 5, 5)}, 2.0}}},
            10);
  EXPECT_EQ(s.control.find_task("N/wp0")->state, mission::TaskState::done);
  const std::size_t after = s.log.size();
  s.tick(10);
  EXPECT_FALSE(s.planned_after(after, "N/wp0"));
}

TEST(MissionControl, WorkersArePlannedWhereTheyWereLastReported) {
  model::Scenario sc = two_uav_scenario();
  sc.world.workers = {{"W1", model::Vec3(10, 10, 0)}};
  for (auto& u : sc.uavs) u.capabilities.push_back("monitor");
  sc.actions.push_back(
      {"M", 1.0, 0.0, std::nullopt, model::MonitorRequest{"W1", 1, 5.0, 3.0, 30.0}});
  Script s(sc);
  const model::Vec3 before = s.control.problem(0).tasks.back().position;
  s.control.receive(mission::WorkerReport{"W1", model::Vec3(40, 10, 0)}, 1);
  const model::Vec3 after = s.control.problem(1).tasks.back().position;
  EXPECT_NEAR((after - before).x(), 30.0, 1e-9);
}

}  // namespace
}  // namespace linecrew
