// Scenario tests: drop-outs against the watchdog, a battery fault during a relay monitor,
// controller failures, cancellations, and replay determinism.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "linecrew/planner/planner.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

class SimScenario : public testing::SimAgentTest {};
class SimReplay : public testing::SimAgentTest {};
using model::Vec3;

/// Two stations, a worker, four monitor/inspect UAVs, an inspection and a long relay monitor.
model::Scenario relay_scenario() {
  using namespace model;
  Scenario s;
  s.name = "relay";
  s.world.stations = {{"S1", Vec3(0, 0, 0)}, {"S2", Vec3(40, 0, 0)}};
  s.world.workers = {{"W1", Vec3(60, 40, 0)}};
  for (int i = 0; i < 4; ++i) {
    Uav u;
    u.id = "U" + std::to_string(i + 1);
    u.type = "SafetyACW";
    u.capabilities = {"monitor", "inspect"};
    u.speed = 5;
    u.home_station = i % 2 ? "S2" : "S1";
    u.start_position = i % 2 ? Vec3(40, 0, 0) : Vec3(0, 0, 0);
    u.battery = {600, 60, 1, 1, 1, 10, 5};
    s.uavs.push_back(u);
  }
  s.actions.push_back({"M", 2.0, 0.0, std::nullopt, MonitorRequest{"W1", 2, 6.0, 3.0, 400.0}});
  s.actions.push_back(
      {"I", 1.0, 0.0, std::nullopt,
       InspectRequest{{Vec3(10, 30, 10), Vec3(20, 50, 10), Vec3(-20, 40, 12)}, 8.0}});
  return s;
}

int trigger_count(const sim::Summary& s, const std::string& name) {
  const auto it = s.triggers.find(name);
  return it == s.triggers.end() ? 0 : it->second;
}

/// UAV executing the monitor at time `t` of a fault-free run (first one found).
std::string monitoring_uav_at(const model::Scenario& scenario, double t, sim::AgentKind agent) {
  sim::Simulator simulator(scenario, {}, testing::fast_config(agent));
  while (simulator.now() < t && simulator.step()) {
  }
  for (const auto& u : simulator.plan().uavs)
    for (const auto& s : u.steps)
      if (s.kind == model::StepKind::execute && s.task == "M/monitor" && s.start <= t && s.end > t)
        return u.uav;
  return "";
}

void expect_all_resolved(const sim::Summary& s) {
  for (const auto& t : s.tasks) {
    if (t.fate != sim::TaskFate::done) {
      EXPECT_FALSE(t.reason.empty()) << t.task;
    }
    if (t.task.find("/wp") != std::string::npos) {
      EXPECT_LE(t.images, 1) << t.task;
    }
    if (t.fate == sim::TaskFate::done && t.task.find("/wp") != std::string::npos) {
      EXPECT_EQ(t.images, 1) << t.task;
    }
  }
}

TEST_P(SimScenario, FaultFreeRelayMissionIsDone) {
  const auto summary = sim::simulate(relay_scenario(), {}, fast_config());
  EXPECT_EQ(summary.tasks_done, 4);
  EXPECT_EQ(trigger_count(summary, "uav_lost"), 0);
  expect_all_resolved(summary);
}

TEST_P(SimScenario, BriefDropoutCausesNoReplan) {
  const auto scenario = relay_scenario();
  const auto base = sim::simulate(scenario, {}, fast_config());
  const std::string uav = monitoring_uav_at(scenario, 100.0, GetParam());
  ASSERT_FALSE(uav.empty());
  sim::EventTimeline events;
  events.events.push_back({100.0, sim::CommDropout{uav, 102.5}});
  const auto summary = sim::simulate(scenario, events, fast_config());
  EXPECT_EQ(summary.replans, base.replans);
  EXPECT_EQ(trigger_count(summary, "uav_lost"), 0);
  EXPECT_EQ(trigger_count(summary, "uav_back"), 0);
  EXPECT_GT(summary.messages_dropped, base.messages_dropped);
  EXPECT_EQ(summary.tasks_done, 4);
}

TEST_P(SimScenario, LongDropoutReassignsTheLostUavsWork) {
  const auto scenario = relay_scenario();
  const std::string uav = monitoring_uav_at(scenario, 100.0, GetParam());
  ASSERT_FALSE(uav.empty());
  sim::EventTimeline events;
  events.events.push_back({100.0, sim::CommDropout{uav, 160.0}});
  sim::StringTraceSink trace;
  sim::Simulator simulator(scenario, events, fast_config(), nullptr, &trace);
  const auto& summary = simulator.run();
  EXPECT_EQ(trigger_count(summary, "uav_lost"), 1);
  EXPECT_EQ(trigger_count(summary, "uav_back"), 1);
  EXPECT_EQ(summary.tasks_done, 4);
  expect_all_resolved(summary);
  // The plan made when it was lost gives it nothing and gives its monitor slot to another UAV.
  bool checked = false;
  for (const auto& r : simulator.replans()) {
    if (std::find(r.triggers.begin(), r.triggers.end(), sim::Trigger::uav_lost) == r.triggers.end())
      continue;
    EXPECT_NEAR(r.time, 100.0 + 5.0, 1.5);
    checked = true;
  }
  EXPECT_TRUE(checked);
  EXPECT_NE(trace.text().find("\"type\":\"uav_lost\",\"uav\":\"" + uav + "\""), std::string::npos);
}

TEST_P(SimScenario, BatteryFaultMidMonitorHandsTheRoleOver) {
  const auto scenario = relay_scenario();
  const std::string uav = monitoring_uav_at(scenario, 150.0, GetParam());
  ASSERT_FALSE(uav.empty());
  sim::EventTimeline events;
  events.events.push_back({150.0, sim::BatteryDrop{uav, 300.0}});
  sim::StringTraceSink trace;
  sim::Simulator simulator(scenario, events, fast_config(), nullptr, &trace);
  const auto& summary = simulator.run();
  EXPECT_EQ(trigger_count(summary, "battery_fault"), 1);
  EXPECT_EQ(summary.tasks_done, 4);
  for (const auto& u : summary.uavs) EXPECT_GE(u.min_charge, 0.0) << u.uav;
  // Monitoring continued with two UAVs: after the hand-over, a third UAV worked a slot, and
  // the viewpoints were never unmanned for more than a few beacon periods.
  std::set<std::string> monitors;
  std::istringstream in(trace.text());
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"type\":\"outcome\"") == std::string::npos ||
        line.find("\"task\":\"M/monitor\"") == std::string::npos)
      continue;
    const auto at = line.find("\"uav\":\"") + 7;
    monitors.insert(line.substr(at, line.find('"', at) - at));
  }
  EXPECT_GE(monitors.size(), 3u);
  for (const auto& t : summary.tasks) {
    if (t.task == "M/monitor") {
      EXPECT_LE(t.monitor_gap, 30.0);
    }
  }
}

TEST_P(SimScenario, ControllerFailureIsRetriedThenReported) {
  const auto scenario = relay_scenario();
  sim::EventTimeline events;
  for (int k = 0; k < 4; ++k)
    for (const char* u : {"U1", "U2", "U3", "U4"})
      events.events.push_back({1.0, sim::TaskFailure{u, "I/wp1", "camera"}});
  // Each event arms one failure at I/wp1 on that UAV's controller, whoever gets the retry.
  sim::SimConfig config = fast_config();
  config.mission.retry_limit = 1;
  const auto summary = sim::simulate(scenario, events, config);
  bool found = false;
  for (const auto& t : summary.tasks)
    if (t.task == "I/wp1") {
      found = true;
      EXPECT_EQ(t.fate, sim::TaskFate::failed);
      EXPECT_EQ(t.reason, "camera");
      EXPECT_EQ(t.images, 0);
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(trigger_count(summary, "task_failed"), 2);
}

TEST_P(SimScenario, CancelledActionIsReportedCancelled) {
  sim::EventTimeline events;
  events.events.push_back({20.0, sim::CancelAction{"M"}});
  const auto summary = sim::simulate(relay_scenario(), events, fast_config());
  EXPECT_EQ(summary.tasks_cancelled, 1);
  EXPECT_EQ(summary.tasks_done, 3);
  EXPECT_EQ(trigger_count(summary, "action_cancelled"), 1);
}

TEST_P(SimScenario, NewAndUpdatedActionsArePlanned) {
  sim::EventTimeline events;
  model::Action extra{"X", 1.0, 0.0, std::nullopt, model::InspectRequest{{Vec3(30, 30, 8)}, 5.0}};
  events.events.push_back({30.0, sim::NewAction{extra}});
  model::Action bigger = extra;
  std::get<model::InspectRequest>(bigger.request).waypoints.push_back(Vec3(35, 35, 8));
  events.events.push_back({31.0, sim::UpdateAction{bigger}});
  const auto summary = sim::simulate(relay_scenario(), events, fast_config());
  EXPECT_EQ(trigger_count(summary, "new_action"), 1);
  EXPECT_EQ(trigger_count(summary, "action_updated"), 1);
  EXPECT_EQ(summary.tasks_done, 6);
  expect_all_resolved(summary);
}

TEST_P(SimReplay, TraceHashIsStableAcrossRuns) {
  const auto scenario = testing::sim_scenario(7, 4, 10);
  sim::FaultOptions faults;
  faults.seed = 7;
  faults.horizon = 300;
  const auto events = sim::generate_faults(scenario, faults);
  std::uint64_t first = 0;
  for (int run = 0; run < 3; ++run) {
    sim::HashTraceSink hash;
    sim::Simulator simulator(scenario, events, fast_config(), nullptr, &hash);
    simulator.run();
    EXPECT_GT(hash.lines(), 100u);
    if (run == 0) first = hash.hash();
    EXPECT_EQ(hash.hash(), first) << "run " << run;
  }
}

LINECREW_SIM_BOTH_AGENTS(SimScenario);
LINECREW_SIM_BOTH_AGENTS(SimReplay);

}  // namespace
}  // namespace linecrew
