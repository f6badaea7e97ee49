// The agents' landing margin in the simulator (reliability case uav-depleted-without-fault, in
// tests/data/reliability/): no UAV runs dry without an injected battery fault, a UAV starting
// airborne at charge 0 lands where it is instead of falling, a hand-over chasing a walking
// worker is bounded, and fault-free missions raise no battery-fault trigger. Every test runs
// with both agents (the simulator gives each its battery and battery model).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "linecrew/check/tolerance.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/sim/behavior_tree_agent.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "linecrew/util/rng.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

const std::string kCase = LINECREW_SOURCE_DIR "/tests/data/reliability/uav-depleted-without-fault/";

class SimLandingMargin : public testing::SimAgentTest {
 protected:
  sim::SimConfig default_config() const {
    sim::SimConfig config;
    config.agent = GetParam();
    return config;
  }
};

/// Keeps the UAV named by every battery_fault line, and the longest hand-over per UAV.
class TriggerSink final : public sim::TraceSink {
 public:
  std::vector<std::string> battery_faults;
  double longest_handover = 0.0;

  void write_line(std::string_view line) override {
    if (line.find("\"type\":\"battery_fault\"") != std::string_view::npos) {
      battery_faults.push_back(nlohmann::json::parse(line).at("uav").get<std::string>());
    } else if (line.find("\"type\":\"state\"") != std::string_view::npos) {
      const auto j = nlohmann::json::parse(line);
      const std::string uav = j.at("uav").get<std::string>();
      const double t = j.at("t").get<double>();
      if (j.value("command", "") == "hand_over_tool") {
        if (!since_.count(uav)) since_[uav] = t;
        longest_handover = std::max(longest_handover, t - since_[uav]);
      } else {
        since_.erase(uav);
      }
    }
  }

 private:
  std::map<std::string, double> since_;
};

sim::Summary run(const model::Scenario& scenario, const sim::EventTimeline& events,
                 sim::SimConfig config, TriggerSink* sink = nullptr) {
  sim::Simulator simulator(scenario, events, config, nullptr, sink);
  simulator.set_validate_plans(true);
  return simulator.run();
}

TEST_P(SimLandingMargin, ReliabilityCaseNoLongerRunsAUavDry) {
  // U3 fails at 164.5 s; U1 (tight battery, carrying a tool, sent to recharge) used to make its
  // own drop detour, strand, be given nothing and fall 1.3 s short of a station (charge -0.039).
  const model::Scenario scenario = io::load_scenario(kCase + "scenario.json");
  const sim::EventTimeline events = sim::load_events(kCase + "events.json", scenario);
  TriggerSink sink;
  const sim::Summary s = run(scenario, events, default_config(), &sink);
  EXPECT_EQ(s.plan_violations, 0);
  EXPECT_FALSE(s.timed_out);
  for (const auto& u : s.uavs) {
    EXPECT_GE(u.min_charge, 0.0) << u.uav;
    EXPECT_FALSE(u.depleted) << u.uav;
  }
  EXPECT_TRUE(sink.battery_faults.empty()) << sink.battery_faults.front();
  EXPECT_EQ(s.tasks_done + s.tasks_unassignable, static_cast<int>(s.tasks.size()));
}

TEST_P(SimLandingMargin, UavStartingAirborneAtChargeZeroLandsWhereItIs) {
  // U2 starts 20 m up with an empty battery: it used to fall at once (charge -0.1). U1 starts
  // below its reserve but within reach of S1.
  const model::Scenario scenario = io::load_scenario(kCase + "start_airborne_empty.json");
  sim::Simulator simulator(scenario, {}, default_config());
  const sim::Summary& s = simulator.run();
  ASSERT_EQ(s.uavs.size(), 2U);
  for (const auto& u : s.uavs) {
    EXPECT_GE(u.min_charge, 0.0) << u.uav;
    EXPECT_FALSE(u.depleted) << u.uav;
    EXPECT_FALSE(u.failed) << u.uav;
  }
  EXPECT_TRUE(simulator.world().uavs[1].landed);
  EXPECT_DOUBLE_EQ(simulator.world().uavs[1].charge, 0.0);
  EXPECT_EQ(s.tasks_done, 2);  // U1 does the inspection after recharging
}

TEST_P(SimLandingMargin, HandOverChasingAWorkerWhoWalksAwayIsBounded) {
  // The worker walks off at 6 m/s, faster than the UAV (5 m/s), just as it arrives: the
  // controller would chase for as long as the path lasts. The agent gives up after 15 m or
  // 10 s beyond the hand-over's 5 s, the planner tries again with the worker where they are.
  model::Scenario scenario;
  scenario.name = "chase";
  scenario.world.stations.push_back({"S1", model::Vec3(0, 0, 0)});
  scenario.world.depots.push_back({"D1", model::Vec3(10, 0, 0), {"clamp"}});
  scenario.world.workers.push_back({"W1", model::Vec3(60, 0, 0)});
  model::Uav uav;
  uav.id = "U1";
  uav.type = "PhysicalACW";
  uav.capabilities = {"deliver"};
  uav.speed = 5.0;
  uav.home_station = "S1";
  uav.tool = "clamp";
  uav.battery.capacity = 600.0;
  uav.battery.reserve = 60.0;
  scenario.uavs.push_back(uav);
  model::Action action;
  action.id = "A1";
  action.request = model::DeliverRequest{"clamp", "W1", 5.0};
  scenario.actions.push_back(action);
  sim::EventTimeline events;
  events.events.push_back({11.5, sim::WorkerMove{"W1", {model::Vec3(60, 200, 0)}, 6.0}});
  sim::SimConfig config = fast_config();
  config.trace_state_period = 0.0;  // every step: the hand-over's length is measured exactly
  TriggerSink sink;
  const sim::Summary s = run(scenario, events, config, &sink);
  ASSERT_EQ(s.tasks.size(), 1U);
  EXPECT_GT(s.tasks[0].failures, 0);  // given up at least once
  if (s.tasks[0].fate != sim::TaskFate::done) {
    EXPECT_NE(s.tasks[0].reason.find("worker out of reach"), std::string::npos);
  }
  EXPECT_LE(sink.longest_handover, 5.0 + 10.0 + 0.2);
  EXPECT_GE(s.uavs[0].min_charge, uav.battery.reserve);
  EXPECT_FALSE(s.timed_out);
}

/// Fault-free missions of the campaign's shape (3-6 UAVs, 4-12 tasks) and of the shape the
/// reliability campaign found the failures in (8 UAVs, 24 tasks).
TEST_P(SimLandingMargin, FaultFreeMissionsRaiseNoBatteryFaultAndNeverRunDry) {
  for (const std::uint64_t seed : testing::campaign_seeds(1, 40)) {
    util::Rng rng(seed);
    const bool big = seed > 30;
    const int uavs = big ? 8 : static_cast<int>(rng.integer(3, 6));
    const int tasks = big ? 24 : static_cast<int>(rng.integer(4, 12));
    SCOPED_TRACE("seed " + std::to_string(seed));
    const model::Scenario scenario = testing::sim_scenario(seed, uavs, tasks);
    TriggerSink sink;
    const sim::Summary s = run(scenario, {}, fast_config(), &sink);
    EXPECT_EQ(s.plan_violations, 0);
    EXPECT_TRUE(sink.battery_faults.empty());
    EXPECT_EQ(s.triggers.count("battery_fault"), 0U);
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      EXPECT_FALSE(s.uavs[i].depleted) << s.uavs[i].uav;
      // Timed monitors and holds end on time within a step, a queue is applied at the tick of
      // the state it was planned from, and plans keep one control tick of the highest rate
      // above the reserve (the execution allowance): no dip below the reserve at all.
      EXPECT_GE(s.uavs[i].min_charge, scenario.uavs[i].battery.reserve - check::kTolerance)
          << s.uavs[i].uav;
    }
    if (::testing::Test::HasFailure()) break;
  }
}

/// With faults (drop-outs, failures, controller failures, new and cancelled actions, battery
/// faults), a battery-fault trigger only ever names a UAV that got an injected battery fault or
/// a drop-out: in a drop-out the agent pauses its image (the planner could not hear of it) and
/// takes it again once heard, energy the plan did not give, which the trigger rightly sees.
TEST_P(SimLandingMargin, BatteryFaultTriggersNameOnlyUavsWithAnInjectedBatteryFault) {
  for (const std::uint64_t seed : testing::campaign_seeds(1, 60)) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    util::Rng rng(seed);
    const model::Scenario scenario = testing::sim_scenario(
        seed, static_cast<int>(rng.integer(3, 6)), static_cast<int>(rng.integer(4, 12)));
    sim::FaultOptions faults;
    faults.seed = seed;
    faults.horizon = 400;
    faults.battery_drops = static_cast<int>(rng.integer(0, 2));
    faults.drain_faults = static_cast<int>(rng.integer(0, 1));
    faults.short_dropouts = static_cast<int>(rng.integer(0, 2));
    faults.long_dropouts = static_cast<int>(rng.integer(0, 1));
    faults.uav_failures = static_cast<int>(rng.integer(0, 1));
    faults.task_failures = static_cast<int>(rng.integer(0, 2));
    faults.new_actions = static_cast<int>(rng.integer(0, 2));
    faults.cancellations = static_cast<int>(rng.integer(0, 1));
    const sim::EventTimeline events = sim::generate_faults(scenario, faults);
    std::set<std::string> faulted, dropped;
    for (const auto& e : events.events) {
      if (const auto* drop = std::get_if<sim::BatteryDrop>(&e.body)) faulted.insert(drop->uav);
      if (const auto* drain = std::get_if<sim::DrainFactor>(&e.body)) faulted.insert(drain->uav);
      if (const auto* dropout = std::get_if<sim::CommDropout>(&e.body))
        dropped.insert(dropout->uav);
    }
    TriggerSink sink;
    const sim::Summary s = run(scenario, events, fast_config(), &sink);
    EXPECT_EQ(s.plan_violations, 0);
    for (const auto& uav : sink.battery_faults)
      EXPECT_TRUE(faulted.count(uav) || dropped.count(uav)) << uav;
    for (const auto& u : s.uavs) {
      if (!faulted.count(u.uav)) {
        EXPECT_GE(u.min_charge, 0.0) << u.uav;
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
}

LINECREW_SIM_BOTH_AGENTS(SimLandingMargin);

}  // namespace
}  // namespace linecrew
