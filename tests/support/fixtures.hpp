#pragma once
// A small hand-made scenario and a feasible plan for it, shared by model / check tests.
//
// World: station S1 at the origin, depot D1 (wrench) at (100,0,0), worker W1 at (0,100,0).
// U1 (PhysicalACW: deliver, inspect, monitor) and U2 (SafetyACW: monitor, inspect), 10 m/s,
// capacity 1000, reserve 100, all rates 1, recharge 10 s + missing/10.
// Actions: A1 inspect (50,0,0), (60,0,0) × 10 s; A2 monitor W1 crew 2, standoff 5, height 0,
// 100 s; A3 deliver wrench to W1, 5 s.

#include "linecrew/check/timeline.hpp"
#include "linecrew/model/lowering.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::testing {

inline model::Scenario small_scenario() {
  using namespace model;
  Scenario s;
  s.name = "small";
  s.world.stations = {{"S1", Vec3(0, 0, 0)}};
  s.world.depots = {{"D1", Vec3(100, 0, 0), {"wrench"}}};
  s.world.workers = {{"W1", Vec3(0, 100, 0)}};
  Uav u1;
  u1.id = "U1";
  u1.type = "PhysicalACW";
  u1.capabilities = {"deliver", "inspect", "monitor"};
  u1.speed = 10;
  u1.home_station = "S1";
  u1.battery = {1000, 100, 1, 1, 1, 10, 10};
  Uav u2 = u1;
  u2.id = "U2";
  u2.type = "SafetyACW";
  u2.capabilities = {"monitor", "inspect"};
  s.uavs = {u1, u2};
  Action a1{"A1", 1.0, 0.0, std::nullopt, InspectRequest{{Vec3(50, 0, 0), Vec3(60, 0, 0)}, 10.0}};
  Action a2{"A2", 2.0, 0.0, std::nullopt, MonitorRequest{"W1", 2, 5.0, 0.0, 100.0}};
  Action a3{"A3", 1.0, 0.0, std::nullopt, DeliverRequest{"wrench", "W1", 5.0}};
  s.actions = {a1, a2, a3};
  return s;
}

inline model::Step exec(std::string task, int slot, double offset, double length) {
  model::Step step;
  step.kind = model::StepKind::execute;
  step.task = std::move(task);
  step.slot = slot;
  step.offset = offset;
  step.length = length;
  return step;
}

inline model::Step simple(model::StepKind kind, std::string what) {
  model::Step step;
  step.kind = kind;
  if (kind == model::StepKind::recharge || kind == model::StepKind::wait)
    step.station = what;
  else
    step.tool = std::move(what);
  return step;
}

/// Give each step its earliest start (arrival) and the end its kind implies; waits keep
/// `wait_length` seconds. Uses the library's timeline, one step at a time.
inline void schedule_earliest(const model::Problem& problem, model::UavPlan& plan,
                              double wait_length = 10.0) {
  const check::ProblemIndex index(problem);
  const model::Uav& uav = *index.uav(plan.uav);
  const model::UavState& state = *index.state(plan.uav);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    std::vector<model::Step> prefix(plan.steps.begin(),
                                    plan.steps.begin() + static_cast<long>(i) + 1);
    prefix.back().start = -1e9;  // so the derived arrival is not clamped by the step's own start
    prefix.back().end = -1e9;
    auto timeline = check::derive_uav_timeline(index, uav, state, prefix);
    double arrival = timeline.steps.back().arrival;
    if (i == 0 && state.landed)
      arrival = std::max(problem.state.time, state.ready_time) + timeline.steps.back().travel_time;
    plan.steps[i].start = arrival;
    prefix.back().start = arrival;
    timeline = check::derive_uav_timeline(index, uav, state, prefix);
    plan.steps[i].end = plan.steps[i].kind == model::StepKind::wait
                            ? arrival + wait_length
                            : timeline.steps.back().expected_end;
  }
}

/// A feasible plan for small_scenario(): U1 inspects both waypoints, fetches the wrench,
/// delivers it, then monitors slot 0; U2 monitors slot 1; the monitor starts together.
inline model::Plan small_plan(const model::Problem& problem) {
  using model::StepKind;
  model::Plan plan;
  plan.uavs.push_back(
      {"U1",
       {exec("A1/wp0", 0, 0, 10), exec("A1/wp1", 0, 0, 10), simple(StepKind::pick_tool, "wrench"),
        exec("A3/deliver", 0, 0, 5), exec("A2/monitor", 0, 0, 100)}});
  plan.uavs.push_back({"U2", {exec("A2/monitor", 1, 0, 100)}});
  schedule_earliest(problem, plan.uavs[0]);
  schedule_earliest(problem, plan.uavs[1]);
  // Synchronise the coalition on the later arrival.
  auto& m1 = plan.uavs[0].steps[4];
  auto& m2 = plan.uavs[1].steps[0];
  const double start = std::max(m1.start, m2.start);
  m1.start = m2.start = start;
  m1.end = m2.end = start + 100;
  return plan;
}

}  // namespace linecrew::testing
