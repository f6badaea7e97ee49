// Relays with one capable UAV more than the crew (issue 12): the proof that their recharge trips
// cannot take turns (unassignable.cpp, turns_verdict), checked on the smallest instance of the
// long property run it decides and on the same instance with a slightly larger battery, where
// it must not fire and the greedy places the task; the last start a relay block tries (once
// every capable UAV is free), on an instance whose relay the small delay steps never reached;
// a full UAV's approach through a nearer station, which a rotation needed; a rotation whose
// first cuts are fitted to the members' charge, so that a spare resting on the ground takes the
// first turn; and the pass that queues tasks no construction placed first.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

model::Scenario long_scenario(int uavs, int tasks, std::uint64_t seed) {
  GeneratorOptions g;
  g.family = ScenarioFamily::long_work;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  return generate_scenario(g);
}

/// `s` with only its task `id`.
model::Scenario only_task(model::Scenario s, const std::string& id) {
  std::erase_if(s.tasks, [&id](const model::Task& t) { return t.id != id; });
  return s;
}

/// Whether `s` holds one task, a relay of crew `crew`.
bool one_relay_of(const model::Scenario& s, int crew) {
  return s.tasks.size() == 1 && s.tasks[0].crew_size == crew &&
         s.tasks[0].split == model::SplitPolicy::relay;
}

/// long-u4-t10-s106577 with only its T7: a crew of 3 monitoring 3000 s with 4 capable UAVs, whose
/// visits from a full battery (1098.8 s of work) are 2.8 s shorter than three others' trips.
model::Scenario crew_of_three_of_four() {
  return only_task(long_scenario(4, 10, 106577), "T7");
}

const model::Unassignable* left_out(const model::Plan& plan, const std::string& id) {
  for (const auto& u : plan.unassignable)
    if (u.task == id) return &u;
  return nullptr;
}

/// The greedy plan of `problem`, expected to place task `id` and to pass the validator.
model::Plan plan_placing(const model::Problem& problem, const std::string& id) {
  const auto result = GreedyPlanner().plan(problem, PlannerOptions{});
  const auto* u = left_out(result.plan, id);
  EXPECT_EQ(u, nullptr) << (u ? u->detail : "");
  EXPECT_TRUE(check::validate(problem, result.plan).empty());
  return result.plan;
}

TEST(RelayTurns, TripsThatCannotTakeTurnsProveTheRelayImpossible) {
  const model::Scenario s = crew_of_three_of_four();
  ASSERT_EQ(s.tasks.size(), 1u);
  ASSERT_EQ(s.tasks[0].crew_size, 3);
  ASSERT_EQ(s.tasks[0].split, model::SplitPolicy::relay);
  ASSERT_EQ(s.uavs.size(), 4u);
  const model::Problem problem = model::make_problem(s);
  const auto result = GreedyPlanner().plan(problem, PlannerOptions{});
  const auto* u = left_out(result.plan, "T7");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->reason, model::UnassignableReason::out_of_range) << u->detail;
  EXPECT_NE(u->detail.find("take turns"), std::string::npos) << u->detail;
  EXPECT_NE(u->detail.find("1098.83"), std::string::npos) << u->detail;
  EXPECT_TRUE(check::validate(problem, result.plan).empty());
}

TEST(RelayTurns, TenMoreSecondsOfBatteryLetTheTripsTakeTurnsAndTheRelayIsPlaced) {
  // Visits of 1108.8 s: three trips of 367.2 s (1101.5 s) fit before each UAV must leave,
  // round after round, so no proof may be claimed, and the rotation construction covers the
  // task (its spacing just above the steady one: with 1 % above it, as before, it did not).
  model::Scenario s = crew_of_three_of_four();
  for (auto& uav : s.uavs) {
    uav.battery.capacity = 1210.0;
  }
  const model::Problem problem = model::make_problem(s);
  plan_placing(problem, "T7");
}

TEST(RelayBlocks, LastStartOnceEveryCapableUavIsFreePlacesARelayTheDelayStepsMissed) {
  // long-u2-t40-s109971: T22 (crew 1, 1500 s, two capable UAVs) was left out as `other` after
  // 16 delays, each as long as the latest relief was late, all met another UAV just late.
  const model::Problem problem = model::make_problem(long_scenario(2, 40, 109971));
  plan_placing(problem, "T22");
}

TEST(RelayBlocks, AFullUavFarFromTheWorkTopsUpAtANearerStationAndTheRotationHolds) {
  // long-u6-t40-s113934 with only its T2: a crew of 3 monitoring 3000 s, 4 capable UAVs. The
  // rotation's third member must arrive with the most a battery holds there, from a full
  // battery at the station (33.1 s away). U1 starts full 57.5 s away, and a full UAV was never
  // sent to recharge on its way: it arrived 24 s short and the task was left out as `other`.
  const model::Scenario s = only_task(long_scenario(6, 40, 113934), "T2");
  ASSERT_TRUE(one_relay_of(s, 3));
  const model::Problem problem = model::make_problem(s);
  const model::Plan plan = plan_placing(problem, "T2");
  // U1 (full at the start) recharges before its first piece of T2.
  const model::UavPlan* u1 = plan.find("U1");
  ASSERT_NE(u1, nullptr);
  bool recharged_first = false;
  for (const auto& step : u1->steps) {
    if (step.kind == model::StepKind::execute) break;
    recharged_first = recharged_first || step.kind == model::StepKind::recharge;
  }
  EXPECT_TRUE(recharged_first);
}

TEST(RelayBlocks, ASpareRestingOnTheGroundTakesTheFirstTurnOfAFittedRotation) {
  // long-u6-t40-s106914 with only its T23: a crew of 3 monitoring 1500 s, 4 capable UAVs, trips
  // of 367.7 s and visits of 1098.3 s from the station. Three trips must fit in the 1500 s, so
  // one UAV works about 1103 s in one go: only U3 (full, landed 20.3 s from the work) can. It
  // must rest until the first cut, which comes early enough (34 to 79 s after the start) that
  // the last original member still has the charge to wait for its relief. Cuts at fixed
  // multiples of the spacing, or U3 among the first members, never placed it.
  const model::Scenario s = only_task(long_scenario(6, 40, 106914), "T23");
  ASSERT_TRUE(one_relay_of(s, 3));
  const model::Problem problem = model::make_problem(s);
  const model::Plan plan = plan_placing(problem, "T23");
  double block_start = 1e18;
  for (const auto& route : plan.uavs)
    for (const auto& step : route.steps)
      if (step.kind == model::StepKind::execute) block_start = std::min(block_start, step.start);
  const model::UavPlan* u3 = plan.find("U3");
  ASSERT_NE(u3, nullptr);
  ASSERT_FALSE(u3->steps.empty());
  ASSERT_EQ(u3->steps.front().kind, model::StepKind::execute);
  EXPECT_GT(u3->steps.front().start, block_start + 30.0);  // it takes the first turn
  const check::ProblemIndex index(problem);
  const auto timeline =
      check::derive_uav_timeline(index, *index.uav("U3"), *index.state("U3"), u3->steps);
  EXPECT_GT(timeline.steps.front().departure, 0.0);  // on the ground until it must leave
  EXPECT_LE(timeline.steps.front().hover, 1e-6);
  EXPECT_GT(u3->steps.front().length, 1100.0);
}

TEST(RelayBlocks, TasksNoConstructionPlacedAreQueuedFirstInOneMorePass) {
  // The whole long-u6-t40-s106914: queued by priority, T23 meets schedules that leave no rested
  // spare, and was left out as `other`. One more pass queues it first and places it; what is
  // still left out is proven out of reach.
  const model::Problem problem = model::make_problem(long_scenario(6, 40, 106914));
  const auto result = GreedyPlanner().plan(problem, PlannerOptions{});
  EXPECT_TRUE(check::validate(problem, result.plan).empty());
  const auto* u = left_out(result.plan, "T23");
  EXPECT_EQ(u, nullptr) << u->detail;
  for (const auto& x : result.plan.unassignable)
    EXPECT_NE(x.reason, model::UnassignableReason::other) << x.task << ": " << x.detail;
}

}  // namespace
}  // namespace linecrew::planner
