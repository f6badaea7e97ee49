// Progress per crew slot as completed intervals: pieces of one task worked at once at different
// offsets count only once the gap before them is filled; work continued across re-based plans
// counts from where its run began.
#include <gtest/gtest.h>

#include "linecrew/mission/work_intervals.hpp"
#include "mission/mission_support.hpp"

namespace linecrew {
namespace {

using mission::WorkIntervals;
using testing::Script;
using testing::two_uav_scenario;

TEST(WorkIntervals, PrefixIsTheWorkCoveredFromZero) {
  WorkIntervals w;
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 0.0);
  w.add(900, 1800);
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 0.0);  // a later piece alone is no progress
  w.add(0, 400);
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 400.0);
  w.add(400, 900);  // fills the gap: everything joins
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 1800.0);
  ASSERT_EQ(w.intervals().size(), 1u);
}

TEST(WorkIntervals, OverlapsMergeEmptyPiecesAreIgnoredAndClipCuts) {
  WorkIntervals w;
  w.add(10, 20);
  w.add(30, 40);
  w.add(15, 35);
  w.add(5, 5);  // empty
  w.add(8, 2);  // reversed
  ASSERT_EQ(w.intervals().size(), 1u);
  EXPECT_EQ(w.intervals()[0], std::make_pair(10.0, 40.0));
  w.add(0, 10 - 1e-9);  // closer than kJoin: contiguous
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 40.0);
  w.add(50, 60);
  w.clip(45);
  ASSERT_EQ(w.intervals().size(), 1u);
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 40.0);
  w.clip(25);
  EXPECT_DOUBLE_EQ(w.covered_prefix(), 25.0);
}

/// A success outcome of `work` s of slot 0 of `task` from offset `offset`.
agent::TaskOutcome piece(const std::string& uav, double t, const std::string& task, double offset,
                         double work) {
  agent::TaskOutcome o = Script::done_outcome(uav, t, 1, 0, task, work);
  o.offset = offset;
  return o;
}

TEST(MissionWorkIntervals, AParallelPieceFinishingFirstDoesNotCloseTheTask) {
  Script s(two_uav_scenario());
  s.tick(0);
  const std::string task = "I/wp0";           // 5 s of work, crew 1
  s.hear(piece("U2", 3, task, 2.5, 2.5), 3);  // [2.5, 5] done, [0, 2.5) not
  s.tick(3);
  EXPECT_EQ(s.control.find_task(task)->state, mission::TaskState::open);
  EXPECT_DOUBLE_EQ(s.control.find_task(task)->slot_done[0], 0.0);
  s.hear(piece("U1", 4, task, 0.0, 2.5), 4);  // fills the gap
  s.tick(4);
  EXPECT_EQ(s.control.find_task(task)->state, mission::TaskState::done);
}

/// The new action whose plan re-bases the running work.
model::Action extra_action() {
  model::Action extra;
  extra.id = "J";
  extra.request = model::InspectRequest{{model::Vec3(40, 0, 10)}, 5.0};
  return extra;
}

/// Work a plan re-based: step `step` of `uav`'s latest queue continues `task` from offset 2.
struct ReBased {
  std::string uav, task;
  std::size_t step = 0;
};

/// The first plan, then 2 s into its 5 s of work a new action makes a new plan from the
/// reported progress: the running step is re-based.
void re_base_running_work(Script& s, ReBased& out) {
  s.tick(0);
  out.uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const auto step = static_cast<std::size_t>(s.first_execute(out.uav));
  out.task = s.queue(out.uav).steps[step].step.task;
  ASSERT_DOUBLE_EQ(s.queue(out.uav).steps[step].step.offset, 0.0);
  s.hear(s.working(out.uav, 10, step, 2.0), 10);
  s.request(mission::NewAction{extra_action()}, 10);
  s.tick(10);
  ASSERT_GE(s.control.replans().size(), 2u);
  const agent::TaskQueue q = s.queue(out.uav);
  int again = -1;
  for (std::size_t k = 0; k < q.steps.size(); ++k)
    if (q.steps[k].step.task == out.task) again = static_cast<int>(k);
  ASSERT_GE(again, 0) << "the work in progress stays with " << out.uav;
  out.step = static_cast<std::size_t>(again);
  ASSERT_NEAR(q.steps[out.step].step.offset, 2.0, 1e-6);  // re-based on the reported progress
}

TEST(MissionWorkIntervals, WorkContinuedAcrossAReBasedPlanCountsFromWhereItsRunBegan) {
  Script s(two_uav_scenario());
  ReBased r;
  re_base_running_work(s, r);
  if (HasFatalFailure()) return;
  // The agent continues and reports only the rest, from the new offset.
  s.hear(s.outcome(r.uav, r.step, 13, agent::OutcomeKind::success), 13);
  s.tick(13);
  EXPECT_EQ(s.control.find_task(r.task)->state, mission::TaskState::done);
}

/// A planner restarted among running agents: they report plan version `version`, idle and
/// landed, and their writers replay `outcomes`; it plans after its start-up wait.
void restart_among_agents(Script& after, std::uint64_t version,
                          const std::vector<agent::TaskOutcome>& outcomes, double t) {
  for (const auto& o : outcomes) after.hear(o, t);
  for (const char* uav : {"U1", "U2"}) {
    agent::Beacon b = after.beacon(uav, t);
    b.plan_version = version;
    after.hear(b, t);
  }
  after.tick(t);
}

mission::MissionConfig restart_config() {
  mission::MissionConfig config;
  config.startup_wait = 3;
  return config;
}

/// One task `W` of the given split policy (5 s of inspection, crew 1) for the two UAVs.
model::Scenario one_task_scenario(model::SplitPolicy split) {
  model::Scenario scenario = two_uav_scenario();
  scenario.actions.clear();
  model::Task task;
  task.id = task.action_id = "W";
  task.capability = "inspect";
  task.position = model::Vec3(20, 0, 10);
  task.duration = 5;
  task.split = split;
  scenario.tasks.push_back(task);
  return scenario;
}

// The earlier planner re-based a running step (the agent continued it and reported only the
// rest, from the new offset, with where its run began); it dies and a new one hears that
// outcome replayed. It never saw the earlier queue, yet the task is finished: done, and never
// planned again.
void replayed_re_based_outcome_closes_its_task(const model::Scenario& scenario) {
  Script before(scenario);
  ReBased r;
  re_base_running_work(before, r);
  if (::testing::Test::HasFatalFailure()) return;
  agent::TaskOutcome finished = before.outcome(r.uav, r.step, 13, agent::OutcomeKind::success);
  finished.run_from = 0.0;  // as the agent reports a run continued from offset 0
  before.hear(finished, 13);
  ASSERT_EQ(before.control.find_task(r.task)->state, mission::TaskState::done);
  const std::string& task = r.task;

  Script after(scenario, restart_config());
  after.request(mission::NewAction{extra_action()}, 20);  // crew requests are replayed too
  restart_among_agents(after, before.control.plan().version, {finished}, 20);
  ASSERT_TRUE(after.control.has_plan());
  EXPECT_GT(after.control.plan().version, before.control.plan().version);
  EXPECT_EQ(after.all<mission::OutcomeHeard>().front().use, mission::OutcomeUse::counted);
  EXPECT_EQ(after.control.find_task(task)->state, mission::TaskState::done);
  EXPECT_DOUBLE_EQ(after.control.find_task(task)->slot_done[0], 5.0);
  EXPECT_FALSE(after.planned_after(0, task));
  for (const auto& t : after.control.problem(20).tasks) EXPECT_NE(t.id, task);
  EXPECT_TRUE(after.planned_after(0, "J/wp0"));
}

TEST(MissionWorkIntervals, AReplayedOutcomeOfAStepReBasedBeforeARestartClosesItsTask) {
  replayed_re_based_outcome_closes_its_task(two_uav_scenario());
}

TEST(MissionWorkIntervals, AReplayedOutcomeOfAReBasedRelayStepClosesItsTaskAfterARestart) {
  replayed_re_based_outcome_closes_its_task(one_task_scenario(model::SplitPolicy::relay));
}

TEST(MissionWorkIntervals, AReplayedOutcomeOfAReBasedFragmentPieceClosesItsTaskAfterARestart) {
  replayed_re_based_outcome_closes_its_task(one_task_scenario(model::SplitPolicy::fragment));
}

// Without where its run began, a replayed re-based piece counts from its offset only: the gap
// before it is planned again (safe: some work redone), the task is not closed on a guess.
TEST(MissionWorkIntervals, AReplayedReBasedPieceWithoutItsRunStartLeavesTheGapOpen) {
  const model::Scenario scenario = one_task_scenario(model::SplitPolicy::relay);
  Script before(scenario);
  ReBased r;
  re_base_running_work(before, r);
  if (HasFatalFailure()) return;
  const auto finished = before.outcome(r.uav, r.step, 13, agent::OutcomeKind::success);
  ASSERT_FALSE(finished.run_from.has_value());
  Script after(scenario, restart_config());
  restart_among_agents(after, before.control.plan().version, {finished}, 20);
  ASSERT_TRUE(after.control.has_plan());
  EXPECT_EQ(after.control.find_task("W")->state, mission::TaskState::open);
  EXPECT_DOUBLE_EQ(after.control.find_task("W")->slot_done[0], 0.0);
  EXPECT_TRUE(after.planned_after(0, "W"));
}

// Pieces of a fragment task may run at once: a replayed later piece alone is no progress even
// from a plan made before the restart (the gap is planned again).
TEST(MissionWorkIntervals, AReplayedLaterPieceOfAFragmentTaskIsNoProgressAfterARestart) {
  model::Scenario scenario = two_uav_scenario();
  model::Task fragment;
  fragment.id = fragment.action_id = "F";
  fragment.capability = "inspect";
  fragment.position = model::Vec3(10, 10, 10);
  fragment.duration = 10;
  fragment.split = model::SplitPolicy::fragment;
  scenario.tasks.push_back(fragment);
  Script after(scenario, restart_config());
  agent::TaskOutcome later = Script::done_outcome("U2", 15, 4, 1, "F", 5);
  later.offset = 5;
  restart_among_agents(after, 4, {later}, 20);
  ASSERT_TRUE(after.control.has_plan());
  EXPECT_EQ(after.control.find_task("F")->state, mission::TaskState::open);
  EXPECT_DOUBLE_EQ(after.control.find_task("F")->slot_done[0], 0.0);
  EXPECT_TRUE(after.planned_after(0, "F"));
}

}  // namespace
}  // namespace linecrew
