// One test per validator rule: a plan that breaks exactly that rule is caught; the correct
// plan passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "support/fixtures.hpp"

namespace linecrew {
namespace {

using check::Rule;
using model::StepKind;

class ValidatorTest : public ::testing::Test {
 protected:
  model::Problem problem = model::make_problem(testing::small_scenario());
  model::Plan plan = testing::small_plan(problem);

  std::vector<check::Violation> violations() const { return check::validate(problem, plan); }
  bool has(Rule rule) const {
    const auto v = violations();
    return std::any_of(v.begin(), v.end(), [&](const auto& x) { return x.rule == rule; });
  }
  /// Every violation is of `rule` (and there is at least one).
  void expect_only(Rule rule) const {
    const auto v = violations();
    ASSERT_FALSE(v.empty()) << "expected a " << check::to_string(rule) << " violation";
    for (const auto& x : v) EXPECT_EQ(x.rule, rule) << check::describe(x);
  }
  model::Step& u1(std::size_t i) { return plan.uavs[0].steps[i]; }
  model::Step& u2(std::size_t i) { return plan.uavs[1].steps[i]; }
};

TEST_F(ValidatorTest, CorrectPlanPasses) {
  const auto v = violations();
  for (const auto& x : v) ADD_FAILURE() << check::describe(x);
  EXPECT_TRUE(check::is_feasible(problem, plan));
}

TEST_F(ValidatorTest, ReportsEveryViolationNotJustTheFirst) {
  u1(0).task = "nope";                         // reference (and A1/wp0 then uncovered)
  problem.scenario.uavs[1].capabilities = {};  // capability on U2's monitor
  const auto v = violations();
  EXPECT_GE(v.size(), 3u);
}

TEST_F(ValidatorTest, UnknownReferences) {
  u1(0).task = "nope";
  EXPECT_TRUE(has(Rule::reference));
  plan = testing::small_plan(problem);
  plan.uavs[1].uav = "ghost";
  EXPECT_TRUE(has(Rule::reference));
  plan = testing::small_plan(problem);
  u1(2).tool = "hammer";
  EXPECT_TRUE(has(Rule::reference));
  plan = testing::small_plan(problem);
  plan.uavs.push_back(plan.uavs[1]);
  EXPECT_TRUE(has(Rule::reference));
}

TEST_F(ValidatorTest, Availability) {
  problem.state.uavs[1].available = false;
  expect_only(Rule::availability);
}

TEST_F(ValidatorTest, Capability) {
  problem.scenario.uavs[1].capabilities = {"inspect"};
  expect_only(Rule::capability);
}

TEST_F(ValidatorTest, HardCrewMustBeFilled) {
  plan.uavs.pop_back();  // U2 no longer holds slot 1
  expect_only(Rule::crew_size);
}

TEST_F(ValidatorTest, SlotOutsideCrew) {
  u2(0).slot = 2;
  EXPECT_TRUE(has(Rule::crew_size));
}

TEST_F(ValidatorTest, CoverageShortFragment) {
  for (auto* s : {&u1(4), &u2(0)}) {
    s->length = 90;
    s->end = s->start + 90;
  }
  expect_only(Rule::coverage);
}

TEST_F(ValidatorTest, CoverageMissingTask) {
  plan.uavs[0].steps.erase(plan.uavs[0].steps.begin() + 1);  // A1/wp1 vanishes
  const auto v = violations();
  ASSERT_EQ(v.size(), 1u) << check::describe(v.at(0));
  EXPECT_EQ(v[0].rule, Rule::coverage);
  EXPECT_EQ(v[0].task, "A1/wp1");
}

TEST_F(ValidatorTest, ListingATaskAsUnassignableCoversIt) {
  plan.uavs[0].steps.erase(plan.uavs[0].steps.begin() + 1);
  plan.unassignable.push_back({"A1/wp1", model::UnassignableReason::out_of_range, "test"});
  EXPECT_TRUE(violations().empty());
}

TEST_F(ValidatorTest, SplitOfUnsplittableTask) {
  // wp0 done in two pieces of 5 s at the same place, back to back.
  model::Step second = u1(0);
  u1(0).length = 5;
  u1(0).end = u1(0).start + 5;
  second.offset = 5;
  second.length = 5;
  second.start = u1(0).end;
  second.end = second.start + 5;
  plan.uavs[0].steps.insert(plan.uavs[0].steps.begin() + 1, second);
  expect_only(Rule::split);
}

TEST_F(ValidatorTest, CoalitionMustStartTogether) {
  u2(0).start += 1;
  u2(0).end += 1;
  expect_only(Rule::relay_continuity);
}

TEST_F(ValidatorTest, StartBeforeArrival) {
  u1(1).start = 15.5;  // arrival is 16 (10 m at 10 m/s after 15)
  u1(1).end = 25.5;
  expect_only(Rule::timing);
}

TEST_F(ValidatorTest, EndInconsistentWithLength) {
  u1(0).end = 14;
  expect_only(Rule::timing);
}

TEST_F(ValidatorTest, StartBeforeTaskArrival) {
  problem.tasks[0].arrival_time = 6.0;  // A1/wp0 starts at 5
  expect_only(Rule::timing);
}

TEST_F(ValidatorTest, Overlap) {
  u1(1).start = 14;
  u1(1).end = 24;
  expect_only(Rule::overlap);
}

TEST_F(ValidatorTest, BatteryBelowReserve) {
  problem.state.uavs[0].charge = 150;  // the plan uses about 230
  expect_only(Rule::battery);
}

TEST_F(ValidatorTest, PlanMayNotStrandAUav) {
  // Lower U1's start charge so that it ends the monitor just short of the charge to fly the
  // ~95 m (9.5 energy at 1/s, 10 m/s) home above reserve: above reserve at every instant, but
  // it could not land.
  const auto timeline = check::derive_timeline(problem, plan);
  const double home = model::distance(timeline[0].steps.back().at, model::Vec3(0, 0, 0)) / 10.0;
  ASSERT_GT(home, 5.0);
  const double spare = timeline[0].final_charge - problem.scenario.uavs[0].battery.reserve;
  const double full = problem.state.uavs[0].charge;
  problem.state.uavs[0].charge = full - spare + home - 0.01;
  expect_only(Rule::battery);
  EXPECT_EQ(violations()[0].step, 4);
  problem.state.uavs[0].charge = full - spare + home + 0.01;
  EXPECT_TRUE(violations().empty());
}

TEST_F(ValidatorTest, DeliverWithoutTool) {
  plan.uavs[0].steps.erase(plan.uavs[0].steps.begin() + 2);  // no pick
  testing::schedule_earliest(problem, plan.uavs[0]);
  u2(0).start = u1(3).start;
  u2(0).end = u1(3).end;
  expect_only(Rule::tool);
}

TEST_F(ValidatorTest, PickWhileCarrying) {
  problem.state.uavs[0].tool = "wrench";
  expect_only(Rule::tool);
}

TEST_F(ValidatorTest, DropOfToolNotCarried) {
  model::Step drop = testing::simple(StepKind::drop_tool, "wrench");
  plan.uavs[0].steps.insert(plan.uavs[0].steps.begin(), drop);
  testing::schedule_earliest(problem, plan.uavs[0]);
  u2(0).start = u1(5).start;
  u2(0).end = u1(5).end;
  expect_only(Rule::tool);
}

TEST_F(ValidatorTest, UnassignableButPlanned) {
  plan.unassignable.push_back({"A1/wp0", model::UnassignableReason::out_of_range, ""});
  expect_only(Rule::unassignable);
}

TEST_F(ValidatorTest, FalseUnassignableClaim) {
  plan.uavs[0].steps.erase(plan.uavs[0].steps.begin() + 1);
  plan.unassignable.push_back({"A1/wp1", model::UnassignableReason::no_capable_uav, ""});
  expect_only(Rule::unassignable);
}

TEST_F(ValidatorTest, TaskAlreadyFinishedIsNotPlannedAgain) {
  problem.state.progress.push_back({"A1/wp0", 10, true});
  expect_only(Rule::coverage);
}

TEST_F(ValidatorTest, WorkDoneShiftsTheFirstOffset) {
  problem.state.progress.push_back({"A1/wp0", 4, false});
  expect_only(Rule::coverage);  // still planned from offset 0 with 10 s
  u1(0).offset = 4;
  u1(0).length = 6;
  u1(0).end = u1(0).start + 6;
  EXPECT_TRUE(violations().empty());
}

// A crew-1 monitor relayed from U1 to U2 at the cut, back to back.
class RelayTest : public ::testing::Test {
 protected:
  model::Problem problem = [] {
    auto s = testing::small_scenario();
    s.actions = {s.actions[1]};
    std::get<model::MonitorRequest>(s.actions[0].request).crew_size = 1;
    return model::make_problem(s);
  }();
  model::Plan plan = [this] {
    model::Plan p;
    p.uavs.push_back(
        {"U1", {testing::exec("A2/monitor", 0, 0, 50), testing::simple(StepKind::recharge, "S1")}});
    p.uavs.push_back({"U2", {testing::exec("A2/monitor", 0, 50, 50)}});
    testing::schedule_earliest(problem, p.uavs[0]);
    auto& take_over = p.uavs[1].steps[0];
    take_over.start = p.uavs[0].steps[0].end;
    take_over.end = take_over.start + 50;
    return p;
  }();
};

TEST_F(RelayTest, BackToBackRelayPasses) {
  const auto v = check::validate(problem, plan);
  for (const auto& x : v) ADD_FAILURE() << check::describe(x);
}

TEST_F(RelayTest, GapAtTheCutIsCaught) {
  plan.uavs[1].steps[0].start += 2;
  plan.uavs[1].steps[0].end += 2;
  const auto v = check::validate(problem, plan);
  ASSERT_FALSE(v.empty());
  for (const auto& x : v) EXPECT_EQ(x.rule, Rule::relay_continuity) << check::describe(x);
}

TEST_F(RelayTest, RechargeEndMustMatchBatteryModel) {
  auto& recharge = plan.uavs[0].steps[1];
  recharge.end -= 1;
  const auto v = check::validate(problem, plan);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rule, Rule::timing);
}

TEST(FragmentPolicy, OverheadCountsPerExtraFragment) {
  auto s = testing::small_scenario();
  s.actions.clear();
  model::Task t;
  t.id = "T1";
  t.action_id = "T1";
  t.kind = model::TaskKind::inspect;
  t.capability = "inspect";
  t.position = model::Vec3(30, 0, 0);
  t.duration = 50;
  t.split = model::SplitPolicy::fragment;
  t.fragment_overhead = 2;
  s.tasks = {t};
  const auto problem = model::make_problem(s);
  model::Plan plan;
  plan.uavs.push_back({"U1",
                       {testing::exec("T1", 0, 0, 30), testing::simple(StepKind::recharge, "S1"),
                        testing::exec("T1", 0, 30, 22)}});
  testing::schedule_earliest(problem, plan.uavs[0]);
  auto v = check::validate(problem, plan);
  for (const auto& x : v) ADD_FAILURE() << check::describe(x);
  plan.uavs[0].steps[2].length = 20;  // forgets the overhead
  testing::schedule_earliest(problem, plan.uavs[0]);
  v = check::validate(problem, plan);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rule, Rule::coverage);
}

TEST(Emergency, UavBelowReserveMayFlyStraightToRecharge) {
  auto s = testing::small_scenario();
  s.actions.clear();
  s.uavs[0].start_position = model::Vec3(0, 50, 0);
  s.uavs[0].initial_charge = 60;  // below the reserve of 100
  const auto problem = model::make_problem(s);
  model::Plan plan;
  plan.uavs.push_back({"U1", {testing::simple(StepKind::recharge, "S1")}});
  testing::schedule_earliest(problem, plan.uavs[0]);
  EXPECT_TRUE(check::validate(problem, plan).empty());
  // but it may not go working first
  s.actions = {testing::small_scenario().actions[0]};
  const auto problem2 = model::make_problem(s);
  plan.uavs[0].steps.insert(plan.uavs[0].steps.begin(), testing::exec("A1/wp0", 0, 0, 10));
  plan.uavs[0].steps.push_back(testing::exec("A1/wp1", 0, 0, 10));
  testing::schedule_earliest(problem2, plan.uavs[0]);
  const auto v = check::validate(problem2, plan);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].rule, Rule::battery);
}

TEST(LandedStart, AUavOnTheGroundAwayFromAStationWaitsForFreeAndHoversOnceAirborne) {
  // U1 starts 50 m from S1 with 300: on the ground it leaves just in time for work at 500;
  // airborne it leaves at once and hovers until then, and cannot afford it.
  auto s = testing::small_scenario();
  s.actions = {testing::small_scenario().actions[0]};
  s.uavs[0].start_position = model::Vec3(0, 50, 0);
  s.uavs[0].initial_charge = 300;
  s.uavs[0].start_landed = true;
  const auto landed = model::make_problem(s);
  model::Plan plan;
  plan.uavs.push_back({"U1",
                       {testing::exec("A1/wp0", 0, 0, 10), testing::exec("A1/wp1", 0, 0, 10),
                        testing::simple(StepKind::recharge, "S1")}});
  plan.uavs.push_back({"U2", {}});
  testing::schedule_earliest(landed, plan.uavs[0]);
  const double shift = 500.0 - plan.uavs[0].steps[0].start;
  for (auto& step : plan.uavs[0].steps) {
    step.start += shift;
    step.end += shift;
  }
  const check::ProblemIndex index(landed);
  const auto timeline =
      check::derive_uav_timeline(index, s.uavs[0], landed.state.uavs[0], plan.uavs[0].steps);
  // (50² + 50²)^½ m at 10 m/s: 7.07 s of flight, no hover.
  EXPECT_NEAR(timeline.steps[0].charge_at_start, 300 - std::sqrt(5000.0) / 10, 1e-9);
  EXPECT_NEAR(timeline.steps[0].departure, 500 - std::sqrt(5000.0) / 10, 1e-9);
  for (const auto& v : check::validate(landed, plan)) ADD_FAILURE() << check::describe(v);
  s.uavs[0].start_landed.reset();  // default: not on its home station, so airborne
  const auto airborne = model::make_problem(s);
  const auto v = check::validate(airborne, plan);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].rule, Rule::battery);
}

TEST(Emergency, StrandedUavMustBeSentToAStation) {
  auto s = testing::small_scenario();
  s.actions.clear();
  s.uavs[0].start_position = model::Vec3(0, 500, 0);  // 50 s = 50 energy from S1
  s.uavs[0].initial_charge = 140;                     // reserve 100: above it, but stranded
  auto problem = model::make_problem(s);
  model::Plan plan;  // U1 not mentioned: an empty plan
  auto v = check::validate(problem, plan);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rule, Rule::battery);
  EXPECT_EQ(v[0].uav, "U1");
  // Flying straight to the station may use the reserve (it arrives at 90).
  plan.uavs.push_back({"U1", {testing::simple(StepKind::recharge, "S1")}});
  testing::schedule_earliest(problem, plan.uavs[0]);
  v = check::validate(problem, plan);
  for (const auto& x : v) ADD_FAILURE() << check::describe(x);
  // A UAV that cannot reach any station even on its reserve is beyond any plan: not blamed.
  problem.state.uavs[0].charge = 40;
  EXPECT_TRUE(check::validate(problem, model::Plan{}).empty());
  // Unavailable UAVs are not planned at all.
  problem.state.uavs[0].charge = 140;
  problem.state.uavs[0].available = false;
  EXPECT_TRUE(check::validate(problem, model::Plan{}).empty());
}

}  // namespace
}  // namespace linecrew
