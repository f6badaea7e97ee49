// The demo as a real deployment: `linecrew launch` with the planner and three agents on the
// demo site (tests/dds/data/demo3_*.json: the demo's towers, crew requests and UAV types, three
// UAVs, W1 watched by one) at 20× real time. Every task done, the same fates as the
// deterministic simulator, completion times within a stated tolerance.
#include <fstream>
#include <string>

#include "deployment.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/simulator.hpp"

namespace linecrew::testing {
namespace {

/// The JSON summary a `launch --summary` printed (not an object when none parses).
nlohmann::json printed_summary(const Node& launch) {
  std::string json_text;
  bool in_summary = false;
  for (const auto& line : launch.lines) {
    in_summary = in_summary || line == "{";
    if (in_summary) json_text += line + "\n";
  }
  return nlohmann::json::parse(json_text, nullptr, false);
}

TEST_F(Deployment, LaunchOfTheDemoMatchesTheSimulator) {
  const fs::path scenario_path = kTestData / "demo3_scenario.json";
  const fs::path events_path = kTestData / "demo3_events.json";
  Node& launch =
      start("launch", {"launch", scenario_path.string(), "--events", events_path.string(),
                       "--time-scale", "20", "--domain", domain, "--summary"});
  ASSERT_EQ(wait_exit(launch, 150), 0);
  const nlohmann::json deployed = printed_summary(launch);
  ASSERT_TRUE(deployed.is_object()) << "no summary printed";

  const model::Scenario scenario = io::load_scenario(scenario_path);
  const sim::Summary simulated =
      sim::simulate(scenario, sim::load_events(events_path, scenario), sim::SimConfig{});
  const nlohmann::json expected = sim::to_json(simulated);
  ASSERT_EQ(expected["tasks_done"], 15);
  EXPECT_EQ(deployed["tasks_done"], expected["tasks_done"]);
  EXPECT_EQ(fates(deployed), fates(expected));
  // Completion times. The nodes tick on a loaded wall clock and mission control plans from
  // beacons up to one beacon period old (the simulator asks every agent right before planning),
  // so the greedy planner may take the waypoints of a span in another, equally good order:
  // single tasks move, each action's completion (its last task) does not. Tolerance: 2 % of
  // the mission time plus 5 s, on each action's completion and on the mission time.
  const double tolerance = 0.02 * simulated.mission_time + 5.0;
  auto completion = [](const nlohmann::json& summary) {
    std::map<std::string, double> done;
    for (const auto& t : summary["tasks"])
      done[t["action"]] = std::max(done[t["action"]], t.value("finished_at", 0.0));
    return done;
  };
  const auto sim_actions = completion(expected);
  for (const auto& [action, at] : completion(deployed))
    EXPECT_NEAR(at, sim_actions.at(action), tolerance) << action;
  EXPECT_NEAR(deployed["mission_time"].get<double>(), simulated.mission_time, tolerance);
  std::cout << "mission time: deployed " << deployed["mission_time"] << " s, simulated "
            << simulated.mission_time << " s\n";
  // The planner's energy and distance come from the beacons: every UAV that flew in the
  // simulator shows some in the deployment too (they were 0 before they were summed).
  ASSERT_EQ(deployed["uavs"].size(), expected["uavs"].size());
  for (std::size_t i = 0; i < expected["uavs"].size(); ++i) {
    const auto& d = deployed["uavs"][i];
    const auto& e = expected["uavs"][i];
    std::cout << e["uav"] << ": energy deployed " << d["energy_used"] << ", simulated "
              << e["energy_used"] << "; distance deployed " << d["distance"] << " m, simulated "
              << e["distance"] << " m\n";
    if (e["distance"].get<double>() <= 0.0) continue;
    EXPECT_GT(d["distance"].get<double>(), 0.0) << e["uav"];
    EXPECT_GT(d["energy_used"].get<double>(), 0.0) << e["uav"];
  }
}

// `launch --repair`: the planner-node repairs over DDS as the simulator does (docs/mission.md),
// and every task is still done.
TEST_F(Deployment, LaunchWithRepairDoesEveryTaskAndKeepsPlansInForce) {
  const fs::path scenario_path = kTestData / "demo3_scenario.json";
  const fs::path events_path = kTestData / "demo3_events.json";
  const fs::path trace_path = dir / "trace.jsonl";
  Node& launch = start(
      "launch", {"launch", scenario_path.string(), "--events", events_path.string(), "--time-scale",
                 "20", "--domain", domain, "--summary", "--repair", "-o", trace_path.string()});
  ASSERT_EQ(wait_exit(launch, 150), 0);
  const nlohmann::json deployed = printed_summary(launch);
  ASSERT_TRUE(deployed.is_object()) << "no summary printed";
  EXPECT_EQ(deployed["tasks_done"], 15);
  std::ifstream trace(trace_path);
  std::size_t replans = 0;
  std::size_t repaired = 0;
  for (std::string line; std::getline(trace, line);) {
    if (line.find("\"type\":\"replan\"") == std::string::npos) continue;
    ++replans;
    repaired += line.find("\"repaired\":true") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(repaired, 0u) << "of " << replans << " replans";
  EXPECT_LT(repaired, replans);  // (the first plan is a plan, not a repair)
}

}  // namespace
}  // namespace linecrew::testing
