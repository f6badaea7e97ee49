#pragma once
// Plans to draw in viz tests: the shared fixture, a crew-1 relay (as in the validator's
// RelayTest) and a Fig.-3-like mission with a crew-2 monitor, a relay and recharges.

#include <map>

#include "linecrew/check/timeline.hpp"
#include "support/fixtures.hpp"

namespace linecrew::testing {

/// Schedule each step at its earliest arrival, but not before `not_before[i]` when given
/// (used to synchronise coalitions and put a relay take-over exactly at the cut).
inline void schedule_with(const model::Problem& problem, model::UavPlan& plan,
                          const std::map<std::size_t, double>& not_before) {
  const check::ProblemIndex index(problem);
  const model::Uav& uav = *index.uav(plan.uav);
  const model::UavState& state = *index.state(plan.uav);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    std::vector<model::Step> prefix(plan.steps.begin(),
                                    plan.steps.begin() + static_cast<long>(i) + 1);
    prefix.back().start = -1e9;
    prefix.back().end = -1e9;
    auto timeline = check::derive_uav_timeline(index, uav, state, prefix);
    double start = timeline.steps.back().arrival;
    if (i == 0 && state.landed) {
      start = std::max(problem.state.time, state.ready_time) + timeline.steps.back().travel_time;
    }
    if (const auto it = not_before.find(i); it != not_before.end())
      start = std::max(start, it->second);
    plan.steps[i].start = start;
    prefix.back().start = start;
    timeline = check::derive_uav_timeline(index, uav, state, prefix);
    plan.steps[i].end = timeline.steps.back().expected_end;
  }
}

/// Crew-1 monitor relayed from U1 (0–50 s of work, then recharge) to U2 (50–100 s).
struct RelayCase {
  model::Problem problem;
  model::Plan plan;
};

inline RelayCase relay_case() {
  using model::StepKind;
  auto s = small_scenario();
  s.actions = {s.actions[1]};
  std::get<model::MonitorRequest>(s.actions[0].request).crew_size = 1;
  RelayCase c{model::make_problem(s), {}};
  c.plan.uavs.push_back({"U1", {exec("A2/monitor", 0, 0, 50), simple(StepKind::recharge, "S1")}});
  c.plan.uavs.push_back({"U2", {exec("A2/monitor", 0, 50, 50)}});
  schedule_earliest(c.problem, c.plan.uavs[0]);
  auto& take_over = c.plan.uavs[1].steps[0];
  take_over.start = c.plan.uavs[0].steps[0].end;
  take_over.end = take_over.start + 50;
  return c;
}

/// A Fig.-3-like mission: four UAVs, a crew-2 monitor of W1 started together by U2 and U4,
/// U4 handing slot 1 over to U3 (after U3's inspections and a recharge) to recharge, U1 delivering
/// a wrench to W2 and recharging.
inline model::Scenario fig3_scenario() {
  using namespace model;
  Scenario s = small_scenario();
  s.name = "Fig. 3 - relayed crew-2 monitoring";
  s.world.stations = {{"S1", Vec3(0, 0, 0)}, {"S2", Vec3(200, 40, 0)}};
  s.world.depots = {{"D1", Vec3(100, 0, 0), {"wrench"}}};
  s.world.workers = {{"W1", Vec3(0, 100, 0)}, {"W2", Vec3(170, 110, 0)}};
  s.world.towers = {
      {"T1", Vec3(-20, 60, 0), 25}, {"T2", Vec3(80, 70, 0), 25}, {"T3", Vec3(180, 80, 0), 25}};
  s.world.wires = {{"T1", "T2"}, {"T2", "T3"}};
  for (auto& u : s.uavs) u.battery = {400, 40, 1, 1, 1, 10, 10};
  s.uavs[1].id = "U2";
  Uav u3 = s.uavs[0];
  u3.id = "U3";
  u3.type = "InspectionACW";
  u3.capabilities = {"inspect", "monitor"};
  Uav u4 = s.uavs[1];
  u4.id = "U4";
  u4.start_position = Vec3(200, 40, 0);
  u4.home_station = "S2";
  s.uavs = {s.uavs[0], s.uavs[1], u3, u4};
  s.actions = {{"A1", 1.0, 0.0, std::nullopt,
                InspectRequest{{Vec3(50, 20, 0), Vec3(65, 30, 0), Vec3(80, 45, 0)}, 15.0}},
               {"A2", 2.0, 0.0, std::nullopt, MonitorRequest{"W1", 2, 6.0, 0.0, 300.0}},
               {"A3", 1.0, 0.0, std::nullopt, DeliverRequest{"wrench", "W2", 5.0}}};
  return s;
}

inline model::Plan fig3_plan(const model::Problem& problem) {
  using model::StepKind;
  model::Plan plan;
  plan.uavs = {{"U1",
                {simple(StepKind::pick_tool, "wrench"), exec("A3/deliver", 0, 0, 5),
                 simple(StepKind::recharge, "S2")}},
               {"U2", {exec("A2/monitor", 0, 0, 300), simple(StepKind::recharge, "S1")}},
               {"U3",
                {exec("A1/wp0", 0, 0, 15), exec("A1/wp1", 0, 0, 15), exec("A1/wp2", 0, 0, 15),
                 simple(StepKind::recharge, "S1"), exec("A2/monitor", 1, 150, 150),
                 simple(StepKind::recharge, "S1")}},
               {"U4", {exec("A2/monitor", 1, 0, 150), simple(StepKind::recharge, "S2")}}};
  // The coalition starts when the farther member (U4, from S2) can be there.
  schedule_with(problem, plan.uavs[3], {});
  const double sync = plan.uavs[3].steps[0].start;
  schedule_with(problem, plan.uavs[1], {{0, sync}});
  schedule_with(problem, plan.uavs[0], {});
  schedule_with(problem, plan.uavs[2], {{4, sync + 150}});
  return plan;
}

}  // namespace linecrew::testing
