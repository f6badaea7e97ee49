// The planner node over the in-memory bus, with agent nodes flying simulated UAVs, all on one
// stepped clock: the deployment's plumbing gives the simulator's fates; duplicates are counted
// once; every crew request is answered.
#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <variant>

#include "linecrew/dds/agent_node.hpp"
#include "linecrew/dds/memory_bus.hpp"
#include "linecrew/dds/planner_node.hpp"
#include "linecrew/dds/simulated_uav.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/sim/simulator.hpp"

namespace {
using namespace linecrew;

const std::string kScenario =
    std::string(LINECREW_SOURCE_DIR) + "/tests/dds/data/faults_scenario.json";

struct Onboard {
  std::unique_ptr<dds::Transport> link;
  std::unique_ptr<dds::SimulatedUav> uav;
  std::unique_ptr<dds::AgentNode> node;
};

struct Mission {
  model::Scenario scenario = io::load_scenario(kScenario);
  dds::MemoryBus bus;
  std::unique_ptr<dds::Transport> ground = bus.connect(dds::Endpoints::planner());
  dds::PlannerNodeConfig config;
  dds::PlannerNode planner{scenario, config, *ground};
  std::vector<Onboard> fleet;
  double now = 0.0;

  explicit Mission(dds::PlannerNodeConfig c = {}) : config(std::move(c)) {
    for (const auto& u : scenario.uavs) {
      Onboard o;
      o.link = bus.connect(dds::Endpoints::agent(u.id));
      o.uav = std::make_unique<dds::SimulatedUav>(scenario, u.id, battery::default_battery_model());
      o.node = std::make_unique<dds::AgentNode>(dds::agent_node_config(scenario, u.id),
                                                o.uav->controller(), *o.link);
      fleet.push_back(std::move(o));
    }
  }
  // One control period for everyone, as the processes do it on their own clocks.
  void step() {
    dds::Inbox inbox;
    ground->poll(inbox);
    planner.receive(inbox, now);
    planner.step(now);
    for (auto& o : fleet) {
      dds::Inbox mine;
      o.link->poll(mine);
      o.node->receive(mine);
      o.uav->advance_to(now);
      o.node->step(now);
    }
    now += 0.1;
  }
  bool run(double until) {
    while (now < until) {
      step();
      if (planner.control().has_plan() && !planner.control().work_left()) return true;
    }
    return false;
  }
};

TEST(PlannerNode, NodesOnABusGiveTheSimulatorsFates) {
  Mission m;
  ASSERT_TRUE(m.run(600.0));
  const mission::Summary deployed = m.planner.control().summary(m.now);
  const mission::Summary simulated = sim::simulate(m.scenario, {}, sim::SimConfig{});
  EXPECT_EQ(deployed.tasks_done, 16);
  ASSERT_EQ(deployed.tasks.size(), simulated.tasks.size());
  for (std::size_t i = 0; i < deployed.tasks.size(); ++i) {
    EXPECT_EQ(deployed.tasks[i].task, simulated.tasks[i].task);
    EXPECT_EQ(deployed.tasks[i].fate, simulated.tasks[i].fate);
  }
  EXPECT_NEAR(deployed.mission_time, simulated.mission_time, 0.02 * simulated.mission_time + 5.0);
  const dds::MissionStatus status = m.planner.status(m.now);
  EXPECT_TRUE(status.resolved);
  for (const auto& u : status.uavs) EXPECT_EQ(u.state, dds::UavState::active) << u.uav;
}

// `planner-node --repair`: replans after finished tasks keep the plan in force over the bus
// as they do in the simulator, and the mission still does every task.
TEST(PlannerNode, RepairKeepsThePlanInForceOverTheBus) {
  dds::PlannerNodeConfig config;
  config.mission.repair = true;
  Mission m(config);
  std::size_t plans = 0;
  std::size_t repaired = 0;
  while (m.now < 600.0) {
    m.step();
    for (auto& record : m.planner.take_records()) {
      if (auto* plan = std::get_if<mission::PlanMade>(&record)) {
        ++plans;
        repaired += plan->replan.repaired ? 1 : 0;
      }
    }
    if (m.planner.control().has_plan() && !m.planner.control().work_left()) break;
  }
  ASSERT_FALSE(m.planner.control().work_left());
  EXPECT_EQ(m.planner.control().summary(m.now).tasks_done, 16);
  EXPECT_GE(plans, 2u);
  EXPECT_GT(repaired, 0u) << "of " << plans << " plans";
  EXPECT_LT(repaired, plans);  // (the first plan is a plan, not a repair)
}

TEST(PlannerNode, AnOutcomeDeliveredTwiceIsCountedOnce) {
  Mission m;
  auto replay = m.bus.connect(dds::Endpoints::agent("UAV-1"));  // a writer replaying history
  std::vector<agent::TaskOutcome> seen;
  while (seen.empty() && m.now < 200.0) {
    m.step();
    for (auto& record : m.planner.take_records())
      if (auto* heard = std::get_if<mission::OutcomeHeard>(&record)) seen.push_back(heard->outcome);
  }
  ASSERT_FALSE(seen.empty());
  replay->send(seen.front());  // the same (uav, plan version, step index) again
  m.step();
  EXPECT_EQ(m.planner.duplicate_outcomes(), 1u);
  // Other outcomes may be heard in that step (e.g. steps halted by the replan); that one not.
  const agent::TaskOutcome& again = seen.front();
  for (auto& record : m.planner.take_records()) {
    if (auto* heard = std::get_if<mission::OutcomeHeard>(&record)) {
      EXPECT_FALSE(heard->outcome.uav == again.uav &&
                   heard->outcome.plan_version == again.plan_version &&
                   heard->outcome.step_index == again.step_index)
          << "counted twice";
    }
  }
}

TEST(PlannerNode, EveryCrewRequestIsAnsweredOnce) {
  Mission m;
  auto crew = m.bus.connect(dds::Endpoints::crew());
  m.step();
  dds::CrewRequest add{
      "tablet",
      1,
      dds::CrewRequestKind::new_action,
      {"span-C", 1.0, 0.0, std::nullopt, model::InspectRequest{{{10, 80, 18}}, 5.0}}};
  dds::CrewRequest cancel_unknown{"tablet", 2, dds::CrewRequestKind::cancel_action, {}};
  cancel_unknown.action.id = "no-such-action";
  crew->send(add);
  crew->send(cancel_unknown);
  crew->send(add);  // delivered twice: applied once, answered again
  m.step();
  dds::Inbox inbox;
  crew->poll(inbox);
  ASSERT_EQ(inbox.crew_replies.size(), 3u);
  EXPECT_TRUE(inbox.crew_replies[0].accepted);
  EXPECT_FALSE(inbox.crew_replies[1].accepted);
  EXPECT_FALSE(inbox.crew_replies[1].detail.empty());
  EXPECT_EQ(inbox.crew_replies[2], inbox.crew_replies[0]);
  EXPECT_EQ(m.planner.duplicate_requests(), 1u);
  EXPECT_NE(m.planner.control().find_task("span-C/wp0"), nullptr);
  ASSERT_TRUE(m.run(800.0));
  EXPECT_EQ(m.planner.control().summary(m.now).tasks_done, 17);
}

}  // namespace
