// The agent node over the in-memory bus, flying the simulated UAV on an injected clock: it
// executes its queue, reports outcomes and beacons, resumes after a restart without redoing
// finished steps, and a cut link holds its outcomes until the link is back.
#include <gtest/gtest.h>

#include "linecrew/dds/agent_node.hpp"
#include "linecrew/dds/link_gate.hpp"
#include "linecrew/dds/memory_bus.hpp"
#include "linecrew/dds/mission_clock.hpp"
#include "linecrew/dds/simulated_uav.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"

namespace {
using namespace linecrew;

model::Scenario two_waypoints() {
  return io::scenario_from_json(nlohmann::json::parse(R"({
    "name": "two waypoints",
    "world": {"stations": [{"id": "S", "position": [0, 0, 0]}]},
    "uavs": [{"id": "U", "type": "InspectionACW", "capabilities": ["inspect"], "speed": 5,
              "start_position": [0, 0, 0], "home_station": "S"}],
    "actions": [{"id": "a", "kind": "inspect", "waypoints": [[10, 0, 0], [20, 0, 0]],
                 "time_per_waypoint": 5}]})"));
}

// The queue a planner would send: both waypoints, 2 s of travel before each.
agent::TaskQueue plan_queue(const model::Scenario& scenario) {
  const auto tasks = model::lower_tasks(scenario);
  agent::TaskQueue q;
  q.uav = "U";
  q.plan_version = 1;
  double t = 0.0;
  for (const auto& task : tasks) {
    agent::QueuedStep s;
    s.step = {model::StepKind::execute, task.id, 0, 0, 5, "", "", t + 2, t + 7};
    s.place = task.position;
    s.task = task;
    q.steps.push_back(s);
    t += 7;
  }
  return q;
}

struct Harness {
  model::Scenario scenario = two_waypoints();
  dds::MemoryBus bus;
  std::unique_ptr<dds::Transport> planner = bus.connect(dds::Endpoints::planner());
  std::unique_ptr<dds::Transport> link = bus.connect(dds::Endpoints::agent("U"));
  dds::SimulatedUav uav{scenario, "U", battery::default_battery_model()};
  std::unique_ptr<dds::LinkGate> gate = std::make_unique<dds::LinkGate>(*link);
  dds::AgentNode node{dds::agent_node_config(scenario, "U"), uav.controller(), *gate};
  dds::Inbox at_planner;

  // Run the node from `from` to `to` in control periods, the planner beaconing every second.
  void run(double from, double to) {
    for (double now = from; now <= to + 1e-9; now += 0.1) {
      if (std::fmod(now + 1e-9, 1.0) < 0.1) planner->send(agent::PlannerBeacon{now, 1});
      gate->update(now);
      dds::Inbox inbox;
      gate->poll(inbox);
      node.receive(inbox);
      uav.advance_to(now);
      node.step(now);
      planner->poll(at_planner);
    }
  }
  std::vector<int> outcome_steps() const {
    std::vector<int> steps;
    for (const auto& o : at_planner.outcomes) steps.push_back(o.step_index);
    return steps;
  }
};

TEST(AgentNode, FliesItsQueueAndReportsEveryStep) {
  Harness h;
  h.planner->send(plan_queue(h.scenario));
  h.run(0.0, 30.0);
  ASSERT_EQ(h.outcome_steps(), (std::vector<int>{0, 1}));
  for (const auto& o : h.at_planner.outcomes) {
    EXPECT_EQ(o.outcome, agent::OutcomeKind::success);
    EXPECT_DOUBLE_EQ(o.work_done, 5.0);
  }
  EXPECT_NEAR(h.at_planner.outcomes[0].time, 7.0, 0.25);  // 2 s travel + 5 s image
  EXPECT_GE(h.at_planner.beacons.size(), 30u);            // once a second, and after each outcome
  EXPECT_EQ(h.node.progress(), (dds::ResumePoint{1, 2}));
  EXPECT_EQ(h.uav.world().images.size(), 2u);
}

TEST(AgentNode, AfterARestartItResumesWhereItWas) {
  Harness h;
  h.planner->send(plan_queue(h.scenario));  // transient-local: the restarted node gets it
  h.node.resume_from({1, 1});
  h.run(0.0, 30.0);
  ASSERT_EQ(h.outcome_steps(), (std::vector<int>{1}));  // the queue's own index
  EXPECT_EQ(h.uav.world().images.size(), 1u);
  bool saw_step_1 = false;
  for (const auto& b : h.at_planner.beacons) saw_step_1 |= b.current_step == 1;
  EXPECT_TRUE(saw_step_1);
  EXPECT_EQ(h.node.progress(), (dds::ResumePoint{1, 2}));
}

TEST(AgentNode, ACutLinkHoldsOutcomesAndLosesBeacons) {
  Harness h;
  h.planner->send(plan_queue(h.scenario));
  h.run(0.0, 1.0);  // the queue arrives
  h.gate->cut_until(20.0);
  const std::size_t beacons_before = h.at_planner.beacons.size();
  h.run(1.1, 19.8);
  EXPECT_TRUE(h.at_planner.outcomes.empty());
  EXPECT_EQ(h.at_planner.beacons.size(), beacons_before);
  EXPECT_GT(h.gate->dropped(), 10u);
  h.run(19.9, 21.0);
  EXPECT_EQ(h.outcome_steps(), (std::vector<int>{0, 1}));  // both, once, in order
}

TEST(AgentNode, ItsBeaconsCarryWhatThePlatformMeasures) {
  Harness h;
  h.uav.apply(sim::DrainFactor{"", 1.5});
  h.node.set_beacon_completion(
      [&](agent::Beacon& b) { b.drain_factor = h.uav.body().drain_factor; });
  h.run(0.0, 1.0);
  ASSERT_FALSE(h.at_planner.beacons.empty());
  EXPECT_DOUBLE_EQ(h.at_planner.beacons.back().drain_factor, 1.5);
}

// World faults act on the body as in the simulator, addressed to this UAV whatever UAV they
// name (a node flies only its own): a charge drop, a compounding drain factor, a failure.
TEST(SimulatedUav, WorldFaultsActOnItsOwnBodyAsInTheSimulator) {
  const model::Scenario scenario = two_waypoints();
  dds::SimulatedUav uav{scenario, "U", battery::default_battery_model()};
  const double charge = uav.body().charge;
  ASSERT_TRUE(uav.body().landed);
  uav.apply(sim::BatteryDrop{"", charge + 10});
  EXPECT_DOUBLE_EQ(uav.body().charge, -10);
  EXPECT_DOUBLE_EQ(uav.body().fault_energy, charge + 10);
  EXPECT_DOUBLE_EQ(uav.body().min_charge, -10);
  EXPECT_FALSE(uav.body().depleted);  // landed: it does not fall
  EXPECT_TRUE(uav.body().alive);
  uav.apply(sim::DrainFactor{"someone else", 2.0});
  uav.apply(sim::DrainFactor{"", 1.5});
  EXPECT_DOUBLE_EQ(uav.body().drain_factor, 3.0);
  uav.apply(dds::TaskCommandFailure{{model::Vec3(10, 0, 0)}, "camera"});
  EXPECT_TRUE(uav.body().alive);
  uav.apply(sim::UavFailure{});
  EXPECT_FALSE(uav.body().alive);
}

TEST(MissionClock, RunsScaledFollowsItsReferenceNeverStepsBack) {
  dds::MissionClock clock(100.0, 20.0);
  EXPECT_DOUBLE_EQ(clock.now(5.0), 100.0);  // not running: the start
  clock.start(5.0);
  EXPECT_DOUBLE_EQ(clock.now(6.0), 120.0);
  clock.sync(119.0, 6.05);  // the reference is 2 s behind: hold, never step back
  EXPECT_DOUBLE_EQ(clock.now(6.05), 120.0);
  EXPECT_DOUBLE_EQ(clock.now(6.1), 120.0);
  EXPECT_DOUBLE_EQ(clock.now(6.15), 121.0);  // caught up: runs on from the reference
  EXPECT_DOUBLE_EQ(clock.wall_at(141.0, 6.15), 7.15);
  EXPECT_THROW(dds::MissionClock(0.0, 0.0), std::invalid_argument);
}

TEST(MemoryBus, LateEndpointsGetTransientLocalHistoryOnly) {
  dds::MemoryBus bus;
  auto planner = bus.connect(dds::Endpoints::planner());
  agent::TaskQueue q1;
  q1.uav = "U1";
  q1.plan_version = 1;
  agent::TaskQueue q2 = q1;
  q2.plan_version = 2;
  planner->send(q1);
  planner->send(q2);
  planner->send(agent::PlannerBeacon{1, 2});  // best-effort volatile: not kept
  auto late = bus.connect(dds::Endpoints::agent("U1"));
  auto other = bus.connect(dds::Endpoints::agent("U2"));
  dds::Inbox inbox, other_inbox;
  late->poll(inbox);
  other->poll(other_inbox);
  ASSERT_EQ(inbox.queues.size(), 1u);
  EXPECT_EQ(inbox.queues[0].plan_version, 2u);
  EXPECT_TRUE(inbox.planner_beacons.empty());
  EXPECT_TRUE(other_inbox.empty());
  EXPECT_EQ(planner->matched(dds::Topic::task_queue), 2u);
  EXPECT_THROW(late->send(agent::PlannerBeacon{}), std::logic_error);
}

}  // namespace
