// Plan and fleet-state JSON: round trips, kind-specific step fields, and state cross-checks.
#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"

namespace linecrew::io {
namespace {

using nlohmann::json;
using testing::data_dir;
using testing::expect_input_error;

json plan_file() {
  return read_json_file(data_dir() / "plans" / "two_uavs_plan.json");
}

TEST(PlanJson, LoadsAndRoundTrips) {
  const model::Plan p = load_plan(data_dir() / "plans" / "two_uavs_plan.json");
  EXPECT_EQ(p.version, 3u);
  ASSERT_EQ(p.uavs.size(), 2u);
  ASSERT_EQ(p.uavs[0].steps.size(), 3u);
  EXPECT_EQ(p.uavs[0].steps[1].kind, model::StepKind::execute);
  EXPECT_EQ(p.uavs[0].steps[1].length, 5.0);
  EXPECT_EQ(p.uavs[1].steps[0].station, "S1");
  EXPECT_EQ(p.uavs[1].steps[1].station, "");
  ASSERT_EQ(p.unassignable.size(), 1u);
  EXPECT_EQ(p.unassignable[0].reason, model::UnassignableReason::crew_unavailable);
  EXPECT_EQ(plan_from_json(to_json(p)), p);
  EXPECT_EQ(plan_from_json(parse_json_text(to_json(p).dump(2))), p);
  // Only the fields of each kind are written.
  const json j = to_json(p);
  EXPECT_FALSE(j["uavs"][0]["steps"][0].contains("task"));
  EXPECT_FALSE(j["uavs"][0]["steps"][2].contains("tool"));
  EXPECT_FALSE(j["uavs"][1]["steps"][1].contains("station"));
}

TEST(PlanJson, AcceptsAndIgnoresTimeline) {
  json j = plan_file();
  j["uavs"][0]["steps"][0]["timeline"] = {{"arrival", 4.0}, {"anything", "goes"}};
  EXPECT_EQ(plan_from_json(j), plan_from_json(plan_file()));
}

TEST(PlanJson, Errors) {
  json j = plan_file();
  j["uavs"][0]["steps"][0]["task"] = "x";  // a pick has no task
  expect_input_error([&] { plan_from_json(j); }, "/uavs/0/steps/0/task", "unknown field \"task\"");
  j = plan_file();
  j["uavs"][0]["steps"][1]["kind"] = "fly";
  expect_input_error(
      [&] { plan_from_json(j); }, "/uavs/0/steps/1/kind",
      "unknown step kind \"fly\" (allowed: execute, recharge, pick_tool, drop_tool, wait)");
  j = plan_file();
  j["uavs"][0]["steps"][1]["slot"] = -1;
  expect_input_error([&] { plan_from_json(j); }, "/uavs/0/steps/1/slot", "must be >= 0");
  j = plan_file();
  j["uavs"][0]["steps"][1]["length"] = -1;
  expect_input_error([&] { plan_from_json(j); }, "/uavs/0/steps/1/length", "must be >= 0");
  j = plan_file();
  j["uavs"][0]["steps"][2].erase("station");
  expect_input_error([&] { plan_from_json(j); }, "/uavs/0/steps/2/station",
                     "missing required field");
  j = plan_file();
  j["version"] = -3;
  expect_input_error([&] { plan_from_json(j); }, "/version", "must be >= 0");
  j = plan_file();
  j["unassignable"][0]["reason"] = "lazy";
  expect_input_error([&] { plan_from_json(j); }, "/unassignable/0/reason",
                     "unknown reason \"lazy\"");
}

model::FleetState sample_state() {
  model::FleetState s;
  s.time = 42.5;
  model::UavState a;
  a.uav = "U1";
  a.position = model::Vec3(1.25, -3, 10);
  a.charge = 321.125;
  a.tool = "insulator_tester";
  a.ready_time = 50;
  a.current_task = "watch_w1/monitor";
  a.current_slot = 1;
  model::UavState b;
  b.uav = "U2";
  b.charge = 7;
  b.available = false;
  b.landed = true;
  b.ready_time = 42.5;
  s.uavs = {a, b};
  s.progress = {{"span_1/wp0", 8.0, true}, {"watch_w1/monitor", 17.75, false}};
  return s;
}

TEST(FleetStateJson, RoundTripsAndChecksAgainstProblem) {
  const model::FleetState s = sample_state();
  EXPECT_EQ(fleet_state_from_json(to_json(s)), s);
  EXPECT_EQ(fleet_state_from_json(parse_json_text(to_json(s).dump())), s);
  const model::Problem problem =
      model::make_problem(load_scenario(data_dir() / "scenarios" / "two_uavs.json"));
  EXPECT_NO_THROW(check_fleet_state(problem, s));

  model::FleetState bad = s;
  bad.uavs[1].uav = "U7";
  expect_input_error([&] { check_fleet_state(problem, bad); }, "/uavs/1/uav", "unknown uav \"U7\"");
  bad = s;
  bad.uavs[0].current_slot = 2;
  expect_input_error([&] { check_fleet_state(problem, bad); }, "/uavs/0/current_slot",
                     "must be < crew_size (2)");
  bad = s;
  bad.progress[0].task = "nope";
  expect_input_error([&] { check_fleet_state(problem, bad); }, "/progress/0/task",
                     "unknown task \"nope\"");
  bad = s;
  bad.uavs[0].charge = 601;
  expect_input_error([&] { check_fleet_state(problem, bad); }, "/uavs/0/charge",
                     "must be <= capacity (600)");
}

TEST(FleetStateJson, Errors) {
  json j = to_json(sample_state());
  j["uavs"][1]["ready_time"] = 1;
  expect_input_error([&] { fleet_state_from_json(j); }, "/uavs/1/ready_time",
                     "must be >= time (42.5)");
  j = to_json(sample_state());
  j["uavs"][1]["uav"] = "U1";
  expect_input_error([&] { fleet_state_from_json(j); }, "/uavs/1/uav",
                     "duplicate uav \"U1\" (first at /uavs/0)");
  j = to_json(sample_state());
  j["uavs"][1]["current_slot"] = 0;
  expect_input_error([&] { fleet_state_from_json(j); }, "/uavs/1/current_slot",
                     "only allowed with current_task");
  j = to_json(sample_state());
  j["uavs"][0].erase("ready_time");
  EXPECT_EQ(fleet_state_from_json(j).uavs[0].ready_time,
            42.5);  // absent: ready at the state's time
}

}  // namespace
}  // namespace linecrew::io
