// Unit tests of the greedy planner: queue, reasons, determinism, splits, replanning, repair.
#include <gtest/gtest.h>

#include <set>

#include "fixtures.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/replanning.hpp"

namespace linecrew::planner {
namespace {

using testing::fig3_scenario;
using testing::make_uav;

void expect_valid(const model::Problem& problem, const model::Plan& plan) {
  for (const auto& v : check::validate(problem, plan)) ADD_FAILURE() << check::describe(v);
}

const model::Unassignable* unassignable(const model::Plan& plan, const std::string& task) {
  for (const auto& u : plan.unassignable) {
    if (u.task == task) return &u;
  }
  return nullptr;
}

model::Scenario two_uav_site() {
  model::Scenario s;
  s.world.stations = {{"S1", model::Vec3(0, 0, 0)}};
  s.world.depots = {{"D1", model::Vec3(20, 0, 0), {"clamp"}}};
  s.world.workers = {{"W1", model::Vec3(50, 0, 0)}};
  s.uavs = {make_uav("U1", "InspectionACW", {"inspect", "monitor"}),
            make_uav("U2", "SafetyACW", {"monitor", "inspect"})};
  return s;
}

TEST(GreedyPlanner, RegistryMakesGreedyOnly) {
  ASSERT_NE(make_planner("greedy"), nullptr);
  EXPECT_EQ(make_planner("greedy")->name(), "greedy");
  EXPECT_EQ(make_planner("nonsense"), nullptr);
}

TEST(GreedyPlanner, HigherPriorityServedFirst) {
  model::Scenario s = two_uav_site();
  s.uavs.resize(1);
  s.actions = {
      {"low", 1.0, 0.0, std::nullopt, model::InspectRequest{{model::Vec3(30, 0, 10)}, 5.0}},
      {"high", 3.0, 0.0, std::nullopt, model::InspectRequest{{model::Vec3(-30, 0, 10)}, 5.0}}};
  const model::Problem problem = model::make_problem(s);
  PlannerOptions options;
  options.improve = false;
  const PlanResult r = GreedyPlanner().plan(problem, options);
  expect_valid(problem, r.plan);
  ASSERT_EQ(r.plan.uavs.size(), 1u);
  const auto& steps = r.plan.uavs[0].steps;
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps.front().task, "high/wp0");
}

TEST(GreedyPlanner, ReasonsForUnassignableTasks) {
  model::Scenario s = two_uav_site();
  s.actions = {
      {"d", 1.0, 0.0, std::nullopt, model::DeliverRequest{"clamp", "W1", 5.0}},
      {"far", 1.0, 0.0, std::nullopt, model::InspectRequest{{model::Vec3(5000, 0, 10)}, 5.0}},
      {"crew", 1.0, 0.0, std::nullopt, model::MonitorRequest{"W1", 3, 5.0, 3.0, 30.0}}};
  model::Task bare;
  bare.id = "wrenchwork";
  bare.action_id = "wrenchwork";
  bare.capability = "inspect";
  bare.duration = 5.0;
  bare.tool = "wrench";
  bare.position = model::Vec3(10, 10, 5);
  s.tasks = {bare};
  const model::Problem problem = model::make_problem(s);
  const PlanResult r = GreedyPlanner().plan(problem, {});
  expect_valid(problem, r.plan);
  ASSERT_NE(unassignable(r.plan, "d/deliver"), nullptr);
  EXPECT_EQ(unassignable(r.plan, "d/deliver")->reason, model::UnassignableReason::no_capable_uav);
  ASSERT_NE(unassignable(r.plan, "far/wp0"), nullptr);
  EXPECT_EQ(unassignable(r.plan, "far/wp0")->reason, model::UnassignableReason::out_of_range);
  ASSERT_NE(unassignable(r.plan, "crew/monitor"), nullptr);
  EXPECT_EQ(unassignable(r.plan, "crew/monitor")->reason,
            model::UnassignableReason::crew_unavailable);
  ASSERT_NE(unassignable(r.plan, "wrenchwork"), nullptr);
  EXPECT_EQ(unassignable(r.plan, "wrenchwork")->reason, model::UnassignableReason::tool_missing);
}

TEST(GreedyPlanner, DropsWrongToolAndPicksRightOne) {
  model::Scenario s = fig3_scenario();
  s.world.depots.push_back({"D2", model::Vec3(-20, 0, 0), {"wrench"}});
  s.uavs[0].tool = "wrench";
  s.actions = {s.actions[0]};
  const model::Problem problem = model::make_problem(s);
  const PlanResult r = GreedyPlanner().plan(problem, {});
  expect_valid(problem, r.plan);
  ASSERT_TRUE(r.plan.unassignable.empty());
  const auto& steps = r.plan.find("UAV-1")->steps;
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps[0].kind, model::StepKind::drop_tool);
  EXPECT_EQ(steps[0].tool, "wrench");
  EXPECT_EQ(steps[1].kind, model::StepKind::pick_tool);
  EXPECT_EQ(steps[1].tool, "clamp");
}

TEST(GreedyPlanner, CoalitionStartsTogether) {
  model::Scenario s = two_uav_site();
  s.uavs[1].start_position = model::Vec3(-40, 0, 0);  // starts airborne, farther away
  s.actions = {{"m", 1.0, 0.0, std::nullopt, model::MonitorRequest{"W1", 2, 5.0, 3.0, 40.0}}};
  const model::Problem problem = model::make_problem(s);
  const PlanResult r = GreedyPlanner().plan(problem, {});
  expect_valid(problem, r.plan);
  ASSERT_TRUE(r.plan.unassignable.empty());
  std::set<double> starts;
  for (const auto& u : r.plan.uavs) {
    for (const auto& st : u.steps) {
      if (st.kind == model::StepKind::execute) starts.insert(st.start);
    }
  }
  EXPECT_EQ(starts.size(), 1u);
}

TEST(GreedyPlanner, FragmentTaskSplitAroundRecharge) {
  model::Scenario s = two_uav_site();
  s.uavs.resize(1);
  model::Task long_job;
  long_job.id = "scan";
  long_job.action_id = "scan";
  long_job.capability = "inspect";
  long_job.position = model::Vec3(30, 0, 5);
  long_job.duration = 300.0;  // 360 energy of work: more than one battery
  long_job.split = model::SplitPolicy::fragment;
  long_job.fragment_overhead = 5.0;
  s.tasks = {long_job};
  const model::Problem problem = model::make_problem(s);
  const PlanResult r = GreedyPlanner().plan(problem, {});
  expect_valid(problem, r.plan);
  ASSERT_TRUE(r.plan.unassignable.empty());
  int pieces = 0;
  int recharges = 0;
  for (const auto& st : r.plan.uavs[0].steps) {
    pieces += st.kind == model::StepKind::execute;
    recharges += st.kind == model::StepKind::recharge;
  }
  EXPECT_GE(pieces, 2);
  EXPECT_GE(recharges, 1);
}

// A UAV starting on the ground away from a station is airborne in the model: it leaves at
// once, and hovering until a late task arrives would drain it (capacity 200, hover 0.8/s,
// the task arrives at 400 s). With a full battery no recharge helps; waiting landed at the
// station does, for free (before, the task was left out as `other`).
TEST(GreedyPlanner, FullUavWaitsLandedForALateTask) {
  model::Scenario s = two_uav_site();
  s.uavs.resize(1);
  s.uavs[0].start_position = model::Vec3(-40, 0, 0);
  model::Task late;
  late.id = "late";
  late.action_id = "late";
  late.capability = "inspect";
  late.position = model::Vec3(30, 0, 5);
  late.duration = 60.0;
  late.arrival_time = 400.0;
  s.tasks = {late};
  const model::Problem problem = model::make_problem(s);
  ASSERT_FALSE(problem.state.uavs[0].landed);
  const PlanResult r = GreedyPlanner().plan(problem, {});
  expect_valid(problem, r.plan);
  ASSERT_TRUE(r.plan.unassignable.empty());
  const auto& steps = r.plan.uavs[0].steps;
  ASSERT_EQ(steps.size(), 2U);
  EXPECT_EQ(steps[0].kind, model::StepKind::wait);
  EXPECT_EQ(steps[0].station, "S1");
  EXPECT_EQ(steps[1].kind, model::StepKind::execute);
  EXPECT_DOUBLE_EQ(steps[1].start, 400.0);
}

TEST(GreedyPlanner, Deterministic) {
  GeneratorOptions g;
  g.uavs = 10;
  g.tasks = 50;
  g.seed = 7;
  const model::Problem problem = model::make_problem(generate_scenario(g));
  const PlanResult a = GreedyPlanner().plan(problem, {});
  const PlanResult b = GreedyPlanner().plan(problem, {});
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(a.stats.objective, b.stats.objective);
}

TEST(GreedyPlanner, ImprovementNeverWorse) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GeneratorOptions g;
    g.uavs = 4;
    g.tasks = 20;
    g.seed = seed;
    const model::Problem problem = model::make_problem(generate_scenario(g));
    PlannerOptions off;
    off.improve = false;
    const double base = GreedyPlanner().plan(problem, off).stats.objective;
    const PlanResult on = GreedyPlanner().plan(problem, {});
    EXPECT_LE(on.stats.objective, base + 1e-9) << "seed " << seed;
    EXPECT_DOUBLE_EQ(on.stats.objective, check::evaluate(problem, on.plan).total);
  }
}

TEST(GreedyPlanner, ZeroTimeLimitMeansNoLimit) {
  GeneratorOptions g;
  g.uavs = 3;
  g.tasks = 6;
  g.seed = 2;
  const auto problem = model::make_problem(generate_scenario(g));
  GreedyPlanner greedy;
  const PlanResult unlimited = greedy.plan(problem, {});
  // A clock that jumps a second per reading: any positive limit below that stops at once.
  double now = 0.0;
  PlannerOptions options;
  options.clock = [&now] { return now += 1.0; };
  options.time_limit_seconds = 0.0;
  const PlanResult zero = greedy.plan(problem, options);
  EXPECT_EQ(io::to_json(zero.plan).dump(), io::to_json(unlimited.plan).dump());
  options.time_limit_seconds = 0.5;
  const PlanResult cut = greedy.plan(problem, options);
  expect_valid(problem, cut.plan);
  EXPECT_GE(cut.stats.objective, unlimited.stats.objective - 1e-9);
  EXPECT_LT(cut.stats.nodes, unlimited.stats.nodes);  // fewer passes, no improvement pass
}

TEST(GreedyPlanner, MakespanOnlyWeights) {
  GeneratorOptions g;
  g.uavs = 3;
  g.tasks = 10;
  const model::Problem problem = model::make_problem(generate_scenario(g));
  PlannerOptions options;
  options.weights = model::ObjectiveWeights::makespan_only();
  const PlanResult r = GreedyPlanner().plan(problem, options);
  expect_valid(problem, r.plan);
  EXPECT_DOUBLE_EQ(
      r.stats.objective,
      check::evaluate(problem, r.plan, model::ObjectiveWeights::makespan_only()).total);
}

TEST(Replanning, ContinuesWorkInProgressAndSkipsFinished) {
  model::Problem problem = model::make_problem(fig3_scenario());
  problem.state.time = 20.0;
  auto& u2 = problem.state.uavs[1];
  u2.landed = false;
  u2.position = problem.find_task("A2-inspect/wp0")->position;
  u2.charge = 150.0;
  u2.ready_time = 20.0;
  u2.current_task = "A2-inspect/wp0";
  problem.state.uavs[0].ready_time = 20.0;
  problem.state.progress = {{"A2-inspect/wp0", 2.0, false}, {"A4-inspect/wp0", 5.0, true}};
  PlannerOptions options;
  options.plan_version = 7;
  const PlanResult r = replan(problem, options);
  expect_valid(problem, r.plan);
  EXPECT_EQ(r.plan.version, 7u);
  const auto& first = r.plan.find("UAV-2")->steps.front();
  EXPECT_EQ(first.task, "A2-inspect/wp0");
  EXPECT_DOUBLE_EQ(first.start, 20.0);
  EXPECT_DOUBLE_EQ(first.offset, 2.0);
  EXPECT_EQ(check::evaluate(problem, r.plan).interruption, 0.0);
  for (const auto& u : r.plan.uavs) {
    for (const auto& s : u.steps) EXPECT_NE(s.task, "A4-inspect/wp0");
  }
}

/// UAV-2 airborne 31.6 m (6.3 energy) from the station with `charge`: the replan must send it
/// to recharge first, and be valid.
void expect_recharge_first(double charge) {
  model::Problem problem = model::make_problem(fig3_scenario());
  problem.state.uavs[1].charge = charge;
  problem.state.uavs[1].landed = false;
  problem.state.uavs[1].position = model::Vec3(30, 0, 10);
  const PlanResult r = replan(problem, {});
  expect_valid(problem, r.plan);
  const model::UavPlan* u2 = r.plan.find("UAV-2");
  ASSERT_NE(u2, nullptr);
  EXPECT_EQ(u2->steps.front().kind, model::StepKind::recharge);
}

TEST(Replanning, BatteryFaultRechargesFirst) {
  expect_recharge_first(10.0);  // below reserve 20
}

TEST(Replanning, StrandedUavAboveReserveRechargesFirst) {
  // Above its reserve of 20, but working first, or doing nothing, would leave it unable to land
  // above reserve.
  expect_recharge_first(24.0);
}

TEST(Repair, NewActionIsInsertedIncrementally) {
  GeneratorOptions g;
  g.uavs = 10;
  g.tasks = 50;
  g.seed = 3;
  model::Scenario s = generate_scenario(g);
  const model::Problem before = model::make_problem(s);
  const PlanResult first = GreedyPlanner().plan(before, {});
  s.actions.push_back(testing::new_inspect_action());
  const model::Problem after = model::make_problem(s);
  const PlanResult r = repair(after, first.plan, NewAction{{"NEW/wp0", "NEW/wp1"}}, {});
  expect_valid(after, r.plan);
  EXPECT_TRUE(r.stats.repaired);
  EXPECT_EQ(r.plan.version, first.plan.version + 1);
  EXPECT_EQ(unassignable(r.plan, "NEW/wp0"), nullptr);
}

TEST(Repair, UavLostReassignsItsWork) {
  GeneratorOptions g;
  g.uavs = 10;
  g.tasks = 50;
  g.seed = 4;
  const model::Scenario s = generate_scenario(g);
  const model::Problem before = model::make_problem(s);
  const PlanResult first = GreedyPlanner().plan(before, {});
  ASSERT_FALSE(first.plan.uavs.empty());
  const std::string lost = first.plan.uavs.front().uav;
  model::Problem after = before;
  after.state.find(lost);
  for (auto& u : after.state.uavs) {
    if (u.uav == lost) u.available = false;
  }
  const PlanResult r = repair(after, first.plan, UavLost{lost}, {});
  expect_valid(after, r.plan);
  EXPECT_EQ(r.plan.find(lost), nullptr);
  std::set<std::string> covered;
  for (const auto& u : r.plan.uavs) {
    for (const auto& st : u.steps) covered.insert(st.task);
  }
  for (const auto& u : r.plan.unassignable) covered.insert(u.task);
  for (const auto& t : after.tasks) EXPECT_TRUE(covered.count(t.id)) << t.id;
}

TEST(Replanning, RelayTaskInProgressContinuesFromNow) {
  model::Problem problem = model::make_problem(fig3_scenario());
  const model::Task* monitor = problem.find_task("A3-monitor/monitor");
  problem.state.time = 50.0;
  for (auto& u : problem.state.uavs) u.ready_time = 50.0;
  auto& u2 = problem.state.uavs[1];
  u2.landed = false;
  u2.position = monitor->slot_position(0);
  u2.charge = 150.0;
  u2.current_task = monitor->id;
  problem.state.progress = {{monitor->id, 20.0, false}};
  const PlanResult r = replan(problem, {});
  expect_valid(problem, r.plan);
  const auto& first = r.plan.find("UAV-2")->steps.front();
  EXPECT_EQ(first.task, monitor->id);
  EXPECT_DOUBLE_EQ(first.start, 50.0);
  EXPECT_DOUBLE_EQ(first.offset, 20.0);
  EXPECT_EQ(check::evaluate(problem, r.plan).interruption, 0.0);
}

/// A 4 x 12 plan, and the same problem with the first planned UAV at 1 above its reserve.
struct DrainedUav {
  model::Problem before;
  PlanResult first;
  model::Problem after;
  std::string uav;
};

DrainedUav drained_uav() {
  GeneratorOptions g;
  g.uavs = 4;
  g.tasks = 12;
  g.seed = 5;
  DrainedUav d;
  d.before = model::make_problem(generate_scenario(g));
  d.first = GreedyPlanner().plan(d.before, {});
  d.after = d.before;
  if (d.first.plan.uavs.empty()) return d;
  d.uav = d.first.plan.uavs.front().uav;
  for (auto& u : d.after.state.uavs) {
    if (u.uav == d.uav) u.charge = d.before.scenario.find_uav(u.uav)->battery.reserve + 1.0;
  }
  return d;
}

TEST(Repair, TasksTheOldPlanNoLongerFitsAreInsertedAgain) {
  // The drained UAV's old steps cannot stand: its tasks are dropped and inserted again, the
  // rest of the plan is kept.
  const DrainedUav d = drained_uav();
  ASSERT_FALSE(d.uav.empty());
  const PlanResult r = repair(d.after, d.first.plan, NewAction{}, {});
  expect_valid(d.after, r.plan);
  EXPECT_TRUE(r.stats.repaired);
  EXPECT_EQ(r.plan.version, d.first.plan.version + 1);
  EXPECT_TRUE(r.plan.unassignable.empty());
  std::set<std::string> covered;
  for (const auto& u : r.plan.uavs)
    for (const auto& st : u.steps) covered.insert(st.task);
  for (const auto& t : d.after.tasks) EXPECT_TRUE(covered.count(t.id)) << t.id;
  // Another UAV's plan is the one in force (nothing of it had to change).
  const model::UavPlan* kept = nullptr;
  for (const auto& u : d.first.plan.uavs)
    if (u.uav != d.uav) kept = &u;
  ASSERT_NE(kept, nullptr);
  const model::UavPlan* now = r.plan.find(kept->uav);
  ASSERT_NE(now, nullptr);
  ASSERT_GE(now->steps.size(), kept->steps.size());
  for (std::size_t i = 0; i < kept->steps.size(); ++i)
    EXPECT_EQ(now->steps[i].task, kept->steps[i].task) << kept->uav << " step " << i;
}

TEST(Repair, FallsBackWhenWorkInProgressNoLongerFits) {
  // The same, but the drained UAV reports working on its first task: only a full replan may
  // decide how that work goes on.
  DrainedUav d = drained_uav();
  ASSERT_FALSE(d.uav.empty());
  const model::UavPlan* p = d.first.plan.find(d.uav);
  std::string first_task;
  for (const auto& st : p->steps)
    if (first_task.empty() && st.kind == model::StepKind::execute) first_task = st.task;
  ASSERT_FALSE(first_task.empty());
  for (auto& u : d.after.state.uavs)
    if (u.uav == d.uav) u.current_task = first_task;
  const PlanResult r = repair(d.after, d.first.plan, NewAction{}, {});
  expect_valid(d.after, r.plan);
  EXPECT_FALSE(r.stats.repaired);
  EXPECT_EQ(r.plan.version, d.first.plan.version + 1);
}

}  // namespace
}  // namespace linecrew::planner
