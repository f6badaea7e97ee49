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

TEST(MissionWorkIntervals, WorkContinuedAcrossAReBasedPlanCountsFromWhereItsRunBegan) {
  Script s(two_uav_scenario());
  s.tick(0);
  const std::string uav = s.first_execute("U1") >= 0 ? "U1" : "U2";
  const auto step = static_cast<std::size_t>(s.first_execute(uav));
  const std::string task = s.queue(uav).steps[step].step.task;
  ASSERT_DOUBLE_EQ(s.queue(uav).steps[step].step.offset, 0.0);
  // 2 s into its 5 s, a new action makes a new plan from the reported progress.
  s.hear(s.working(uav, 10, step, 2.0), 10);
  model::Action extra;
  extra.id = "J";
  extra.request = model::InspectRequest{{model::Vec3(40, 0, 10)}, 5.0};
  s.request(mission::NewAction{extra}, 10);
  s.tick(10);
  ASSERT_GE(s.control.replans().size(), 2u);
  const agent::TaskQueue q = s.queue(uav);
  int again = -1;
  for (std::size_t k = 0; k < q.steps.size(); ++k)
    if (q.steps[k].step.task == task) again = static_cast<int>(k);
  ASSERT_GE(again, 0) << "the work in progress stays with " << uav;
  const model::Step& rest = q.steps[static_cast<std::size_t>(again)].step;
  ASSERT_NEAR(rest.offset, 2.0, 1e-6);  // re-based on the reported progress
  // The agent continues and reports only the rest, from the new offset.
  s.hear(s.outcome(uav, static_cast<std::size_t>(again), 13, agent::OutcomeKind::success), 13);
  s.tick(13);
  EXPECT_EQ(s.control.find_task(task)->state, mission::TaskState::done);
}

}  // namespace
}  // namespace linecrew
