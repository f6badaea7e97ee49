// Numeric ranges (docs/model.md, include/linecrew/io/limits.hpp): every loader accepts values at
// its bounds and rejects values beyond them at the field's pointer. The case table
// tests/data/bounds/cases.json is shared with validate_with_jsonschema.py, so the JSON Schemas
// are held to the same bounds.
#include <gtest/gtest.h>

#include <string>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"
#include "linecrew/io/limits.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/sim/events_json.hpp"

namespace linecrew::io {
namespace {

using nlohmann::json;
using testing::data_dir;
using testing::expect_input_error;

void load_as(const std::string& schema, const json& doc) {
  if (schema == "scenario") {
    scenario_from_json(doc);
  } else if (schema == "plan") {
    plan_from_json(doc);
  } else if (schema == "fleet_state") {
    fleet_state_from_json(doc);
  } else if (schema == "events") {
    sim::events_from_json(doc, load_scenario(data_dir() / "scenarios" / "two_uavs.json"));
  } else {
    FAIL() << "unknown schema " << schema;
  }
}

TEST(Bounds, EveryCaseOfTheTableIsAcceptedOrRejectedAtItsPointer) {
  const json table = read_json_file(data_dir() / "bounds" / "cases.json");
  int accepted = 0, rejected = 0;
  for (const json& c : table.at("cases")) {
    const std::string pointer = c.at("pointer").get<std::string>();
    SCOPED_TRACE(c.dump());
    json doc = read_json_file(data_dir() / c.at("base").get<std::string>());
    doc[json::json_pointer(pointer)] = c.at("value");
    const std::string schema = c.at("schema").get<std::string>();
    if (c.contains("error")) {
      expect_input_error([&] { load_as(schema, doc); }, pointer, c.at("error").get<std::string>());
      ++rejected;
    } else {
      EXPECT_NO_THROW(load_as(schema, doc));
      ++accepted;
    }
  }
  EXPECT_GE(accepted, 10);
  EXPECT_GE(rejected, 40);
}

// The case files of the hostile campaign: huge finite numbers are refused where they stand.
TEST(Bounds, CampaignScenariosWithHugeNumbersAreRefusedWithPointers) {
  const auto dir = data_dir() / "reliability";
  expect_input_error([&] { load_scenario(dir / "gantt-hang-huge-time" / "start_1e17.json"); },
                     "/start_time", "must be <= 1e9");
  expect_input_error([&] { load_plan(dir / "gantt-hang-huge-time" / "start_1e17.plan.json"); },
                     "/start_time", "must be <= 1e15");
  expect_input_error([&] { load_scenario(dir / "sim-hang-frozen-clock" / "start_1e16.json"); },
                     "/start_time", "must be <= 1e9");
  const auto extreme = dir / "extreme-numbers-svg-trace";
  expect_input_error([&] { load_scenario(extreme / "start_neg_1e308.json"); }, "/start_time",
                     "must be >= -1e9");
  expect_input_error([&] { load_scenario(extreme / "capacity_1e308.json"); },
                     "/uavs/0/battery/capacity", "must be <= 1e9");
  expect_input_error([&] { load_scenario(extreme / "priority_1e308.json"); }, "/actions/0/priority",
                     "must be <= 1e6");
}

TEST(Bounds, MessagesPrintBoundsReadably) {
  EXPECT_EQ(format_bound(1e9), "1e9");
  EXPECT_EQ(format_bound(-1e7), "-1e7");
  EXPECT_EQ(format_bound(1e15), "1e15");
  EXPECT_EQ(format_bound(0.001), "0.001");
  EXPECT_EQ(format_bound(1e-6), "1e-6");
  EXPECT_EQ(format_bound(1000), "1000");
  EXPECT_EQ(format_bound(0), "0");
  EXPECT_EQ(format_bound(2.5e9), "2500000000");
}

TEST(Bounds, CursorHelpersUseTheLimits) {
  const json doc = {{"t", limits::kMaxTime}, {"p", {0, 0, -limits::kMaxCoordinate}}, {"d", -1}};
  const JsonCursor c(doc);
  EXPECT_EQ(c.at("t").time(), limits::kMaxTime);
  EXPECT_EQ(c.at("p").position().z(), -limits::kMaxCoordinate);
  expect_input_error([&] { c.at("d").duration(); }, "/d", "must be >= 0");
  expect_input_error([&] { c.at("t").positive(1.0, 2.0); }, "/t", "must be <= 2");
  const json negative = {{"x", -0.5}};
  expect_input_error([&] { JsonCursor(negative).at("x").positive(0.001, 1.0); }, "/x",
                     "must be > 0");
}

// A scenario at every bound at once still lowers and gives a finite problem: the bounds are
// usable, not only refusals.
TEST(Bounds, ScenarioAtTheBoundsLoads) {
  json doc = read_json_file(data_dir() / "scenarios" / "two_uavs.json");
  doc["start_time"] = limits::kMaxTime;
  doc["uavs"][0]["battery"]["capacity"] = limits::kMaxEnergy;
  doc["uavs"][0]["speed"] = limits::kMaxSpeed;
  doc["actions"][0]["priority"] = limits::kMaxPriority;
  doc["world"]["stations"][0]["position"] = {limits::kMaxCoordinate, -limits::kMaxCoordinate, 0};
  const model::Problem problem = model::make_problem(scenario_from_json(doc));
  EXPECT_EQ(problem.scenario.start_time, limits::kMaxTime);
  EXPECT_FALSE(problem.tasks.empty());
}

}  // namespace
}  // namespace linecrew::io
