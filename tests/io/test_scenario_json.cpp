// Scenario JSON: loading the test scenarios, defaults, and exact round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::io {
namespace {

using testing::data_dir;

TEST(ScenarioJson, LoadsTwoUavs) {
  const model::Scenario s = load_scenario(data_dir() / "scenarios" / "two_uavs.json");
  EXPECT_EQ(s.name, "two_uavs");
  ASSERT_EQ(s.uavs.size(), 2u);
  EXPECT_EQ(s.world.stations.size(), 1u);
  EXPECT_EQ(s.world.depots.size(), 1u);
  EXPECT_EQ(s.world.workers.size(), 1u);
  ASSERT_EQ(s.actions.size(), 4u);
  EXPECT_EQ(s.actions[0].kind(), model::ActionKind::deliver);
  EXPECT_EQ(s.actions[1].kind(), model::ActionKind::inspect);
  EXPECT_EQ(s.actions[2].kind(), model::ActionKind::monitor);
  EXPECT_EQ(std::get<model::MonitorRequest>(s.actions[2].request).crew_size, 2);
  EXPECT_EQ(std::get<model::InspectRequest>(s.actions[1].request).waypoints.size(), 3u);
  // Defaults are the model's.
  EXPECT_EQ(s.uavs[1].battery.travel_rate, model::BatterySpec{}.travel_rate);
  EXPECT_FALSE(s.uavs[0].initial_charge.has_value());
  EXPECT_EQ(s.uavs[1].initial_charge, 500.0);
  EXPECT_EQ(s.weights, model::ObjectiveWeights{});
  EXPECT_EQ(s.type_costs, model::TypeCostTable::paper_defaults());
  EXPECT_EQ(s.tool_handling_time, 5.0);
  EXPECT_EQ(std::get<model::InspectRequest>(s.actions[3].request).time_per_waypoint, 5.0);
  EXPECT_EQ(s.actions[3].deadline, 600.0);

  const auto tasks = model::lower_tasks(s);
  EXPECT_EQ(tasks.size(), 1u + 3u + 1u + 1u);
}

TEST(ScenarioJson, LoadsBareFragmentTasks) {
  const model::Scenario s = load_scenario(data_dir() / "scenarios" / "fragments.json");
  ASSERT_EQ(s.tasks.size(), 3u);
  EXPECT_EQ(s.tasks[0].split, model::SplitPolicy::fragment);
  EXPECT_EQ(s.tasks[0].action_id, "wash_span");  // bare tasks are their own action
  EXPECT_EQ(s.tasks[0].tool, "sprayer");
  EXPECT_EQ(s.tasks[1].capability, "thermal");
  EXPECT_EQ(s.tasks[2].capability, "monitor");  // defaults to the kind
  EXPECT_FALSE(s.tasks[2].hard_crew);
  EXPECT_EQ(s.tasks[2].viewpoints.size(), 2u);
  EXPECT_EQ(s.type_costs.default_cost, 0.25);
  EXPECT_EQ(s.type_costs.cost("InspectionACW", model::TaskKind::monitor), 0.5);
  EXPECT_EQ(s.type_costs.cost("PhysicalACW", model::TaskKind::monitor), 0.25);  // table replaced
  EXPECT_EQ(s.tool_handling_time, 8.0);
  EXPECT_EQ(s.uavs[1].battery.travel_rate, 1.5);
}

TEST(ScenarioJson, RoundTripsEveryTestScenario) {
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "scenarios")) {
    SCOPED_TRACE(entry.path().string());
    const model::Scenario s = load_scenario(entry.path());
    const nlohmann::json written = to_json(s);
    EXPECT_EQ(scenario_from_json(written), s);
    // Writing is byte-stable: the same value always prints the same bytes.
    EXPECT_EQ(written.dump(2), to_json(scenario_from_json(written)).dump(2));
    // And through text, as files are.
    EXPECT_EQ(scenario_from_json(parse_json_text(written.dump(2))), s);
  }
}

TEST(ScenarioJson, DoublesRoundTripExactly) {
  model::Scenario s = load_scenario(data_dir() / "scenarios" / "two_uavs.json");
  const double awkward[] = {0.1 + 0.2,
                            1.0 / 3.0,
                            std::nextafter(1.0, 2.0),
                            5e-324,
                            std::nextafter(1e7, 0.0),  // just inside the coordinate bound
                            -2.2250738585072014e-308,
                            1234567.891234567,
                            -0.0};
  for (const double v : awkward) {
    model::Scenario t = s;
    t.start_time = v;
    t.uavs[0].start_position = model::Vec3(v, -v, v / 7.0);
    t.world.workers[0].position = model::Vec3(v, v, v);
    t.actions[3].deadline = v;
    const model::Scenario back = scenario_from_json(parse_json_text(to_json(t).dump()));
    EXPECT_EQ(back, t) << v;
    EXPECT_EQ(std::signbit(back.start_time), std::signbit(v));
  }
}

TEST(ScenarioJson, CodeBuiltScenarioRoundTrips) {
  model::Scenario s;
  s.name = "code";
  s.world.stations.push_back({"S", model::Vec3(1, 2, 3)});
  s.world.depots.push_back({"D", model::Vec3(4, 5, 6), {"t1", "t2"}});
  s.world.workers.push_back({"W", model::Vec3(7, 8, 9)});
  model::Uav u;
  u.id = "U";
  u.type = "X";
  u.capabilities = {"inspect", "custom/tag"};
  u.home_station = "S";
  u.tool = "t2";
  u.initial_charge = 12.5;
  u.start_landed = true;
  s.uavs.push_back(u);
  model::Task t;
  t.id = "bare";
  t.action_id = "group";
  t.kind = model::TaskKind::deliver;
  t.capability = "deliver";
  t.duration = 3;
  t.tool = "t1";
  t.worker = "W";
  t.deadline = 44;
  t.waypoint_index = 2;
  s.tasks.push_back(t);
  s.type_costs.costs["X"][model::TaskKind::deliver] = 0.75;
  s.weights = model::ObjectiveWeights::makespan_only();
  EXPECT_EQ(scenario_from_json(to_json(s)), s);
}

TEST(ScenarioJson, ActionAndTaskAlone) {
  const model::Scenario s = load_scenario(data_dir() / "scenarios" / "two_uavs.json");
  for (const auto& a : s.actions) EXPECT_EQ(action_from_json(to_json(a)), a);
  for (const auto& t : model::lower_tasks(s)) EXPECT_EQ(task_from_json(to_json(t)), t);
}

}  // namespace
}  // namespace linecrew::io
