// Cheap schema ⇄ loader consistency: the schemas parse, and every object the writer produces
// (a scenario, plan and state with every optional field set) has exactly the properties its
// schema definition lists. A full validator runs in io_schemas_validate_examples when
// python3-jsonschema is installed.
#include <gtest/gtest.h>

#include <set>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/limits.hpp"

namespace linecrew::io {
namespace {

using nlohmann::json;
using testing::data_dir;

json schema(const std::string& name) {
  return read_json_file(data_dir().parent_path().parent_path() / "schemas" /
                        (name + ".schema.json"));
}

std::set<std::string> keys(const json& object) {
  std::set<std::string> out;
  for (auto it = object.begin(); it != object.end(); ++it) out.insert(it.key());
  return out;
}

// Properties of $defs/<def> (or the root when def is empty).
std::set<std::string> properties(const json& s, const std::string& def) {
  const json& node = def.empty() ? s : s.at("$defs").at(def);
  EXPECT_EQ(node.at("additionalProperties"), false) << def;
  return keys(node.at("properties"));
}

std::set<std::string> without(std::set<std::string> s, const std::string& key) {
  s.erase(key);
  return s;
}

TEST(Schemas, ScenarioMatchesWriter) {
  const json s = schema("scenario");
  EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  model::Scenario sc = load_scenario(data_dir() / "scenarios" / "two_uavs.json");
  sc.uavs[0].tool = "insulator_tester";
  sc.uavs[0].initial_charge = 10;
  sc.uavs[0].start_landed = true;
  model::Task t = model::lower_tasks(sc)[4];  // the monitor task: has viewpoints and a worker
  t.id = "bare";
  t.tool = "insulator_tester";
  t.deadline = 9;
  sc.tasks.push_back(t);
  sc.actions[0].deadline = 5;
  sc.actions[1].deadline = 5;
  sc.actions[2].deadline = 5;
  const json j = to_json(sc);
  EXPECT_EQ(keys(j), properties(s, ""));
  EXPECT_EQ(keys(j.at("world")), properties(s, "world"));
  EXPECT_EQ(keys(j.at("world").at("stations").at(0)), properties(s, "station"));
  EXPECT_EQ(keys(j.at("world").at("depots").at(0)), properties(s, "depot"));
  EXPECT_EQ(keys(j.at("world").at("workers").at(0)), properties(s, "worker"));
  EXPECT_EQ(keys(j.at("world").at("towers").at(0)), properties(s, "tower"));
  EXPECT_EQ(keys(j.at("world").at("wires").at(0)), properties(s, "wire"));
  EXPECT_EQ(keys(j.at("uavs").at(0)), properties(s, "uav"));
  EXPECT_EQ(keys(j.at("uavs").at(0).at("battery")), properties(s, "battery"));
  EXPECT_EQ(keys(j.at("actions").at(0)), properties(s, "deliver_action"));
  EXPECT_EQ(keys(j.at("actions").at(1)), properties(s, "inspect_action"));
  EXPECT_EQ(keys(j.at("actions").at(2)), properties(s, "monitor_action"));
  EXPECT_EQ(keys(j.at("tasks").at(0)), properties(s, "task"));
  EXPECT_EQ(keys(j.at("weights")), properties(s, "weights"));
  EXPECT_EQ(keys(j.at("type_costs")), properties(s, "type_costs"));
}

TEST(Schemas, PlanMatchesWriter) {
  const json s = schema("plan");
  model::Plan p = load_plan(data_dir() / "plans" / "two_uavs_plan.json");
  const json j = to_json(p);
  EXPECT_EQ(keys(j), properties(s, ""));
  EXPECT_EQ(keys(j.at("uavs").at(0)), properties(s, "uav_plan"));
  const auto& u1 = j.at("uavs").at(0).at("steps");
  const auto& u2 = j.at("uavs").at(1).at("steps");
  // Steps may also carry the ignored "timeline".
  EXPECT_EQ(keys(u1.at(0)), without(properties(s, "tool_step"), "timeline"));
  EXPECT_EQ(keys(u1.at(1)), without(properties(s, "execute_step"), "timeline"));
  EXPECT_EQ(keys(u1.at(2)), without(properties(s, "recharge_step"), "timeline"));
  EXPECT_EQ(keys(u2.at(0)), without(properties(s, "wait_step"), "timeline"));
  EXPECT_EQ(keys(j.at("unassignable").at(0)), properties(s, "unassignable"));
}

TEST(Schemas, FleetStateMatchesWriter) {
  const json s = schema("fleet_state");
  model::FleetState st;
  model::UavState u;
  u.uav = "U";
  u.tool = "t";
  u.current_task = "x";
  st.uavs.push_back(u);
  st.progress.push_back({"x", 1, false});
  const json j = to_json(st);
  EXPECT_EQ(keys(j), properties(s, ""));
  EXPECT_EQ(keys(j.at("uavs").at(0)), properties(s, "uav_state"));
  EXPECT_EQ(keys(j.at("progress").at(0)), properties(s, "progress"));
}

// The schemas state the loaders' numeric bounds (include/linecrew/io/limits.hpp); changing one
// without the other fails here even where python3-jsonschema is not installed.
TEST(Schemas, NumericBoundsAreTheLoadersLimits) {
  const json s = schema("scenario");
  const json& defs = s.at("$defs");
  const auto max = [](const json& node) { return node.at("maximum").get<double>(); };
  const auto min = [](const json& node) { return node.at("minimum").get<double>(); };
  EXPECT_EQ(max(s.at("properties").at("start_time")), limits::kMaxTime);
  EXPECT_EQ(min(s.at("properties").at("start_time")), -limits::kMaxTime);
  EXPECT_EQ(max(defs.at("vec3").at("items")), limits::kMaxCoordinate);
  EXPECT_EQ(min(defs.at("vec3").at("items")), -limits::kMaxCoordinate);
  const json& battery = defs.at("battery").at("properties");
  EXPECT_EQ(max(battery.at("capacity")), limits::kMaxEnergy);
  EXPECT_EQ(max(battery.at("travel_rate")), limits::kMaxRate);
  EXPECT_EQ(min(battery.at("recharge_rate")), limits::kMinRechargeRate);
  EXPECT_EQ(max(battery.at("recharge_rate")), limits::kMaxRechargeRate);
  EXPECT_EQ(max(battery.at("recharge_fixed_time")), limits::kMaxTime);
  const json& uav = defs.at("uav").at("properties");
  EXPECT_EQ(min(uav.at("speed")), limits::kMinSpeed);
  EXPECT_EQ(max(uav.at("speed")), limits::kMaxSpeed);
  for (const char* kind : {"inspect_action", "monitor_action", "deliver_action", "task"}) {
    SCOPED_TRACE(kind);
    const json& p = defs.at(kind).at("properties");
    EXPECT_EQ(max(p.at("priority")), limits::kMaxPriority);
    EXPECT_EQ(max(p.at("arrival_time")), limits::kMaxTime);
    EXPECT_EQ(min(p.at("deadline")), -limits::kMaxTime);
  }
  for (const auto& [name, weight] : defs.at("weights").at("properties").items()) {
    EXPECT_EQ(max(weight), limits::kMaxWeight) << name;
  }
  EXPECT_EQ(max(defs.at("type_costs").at("properties").at("default")), limits::kMaxTypeCost);

  const json plan = schema("plan");
  EXPECT_EQ(max(plan.at("properties").at("start_time")), limits::kMaxPlanTime);
  EXPECT_EQ(max(plan.at("$defs").at("execute_step").at("properties").at("length")),
            limits::kMaxPlanTime);
  const json state = schema("fleet_state");
  EXPECT_EQ(max(state.at("properties").at("time")), limits::kMaxTime);
  EXPECT_EQ(max(state.at("$defs").at("uav_state").at("properties").at("charge")),
            limits::kMaxEnergy);
  const json events = schema("events");
  EXPECT_EQ(max(events.at("properties").at("events").at("items").at("properties").at("time")),
            limits::kMaxTime);
}

}  // namespace
}  // namespace linecrew::io
