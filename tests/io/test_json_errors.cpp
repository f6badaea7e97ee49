// Bad input: every class of mistake is an InputError with the exact pointer and a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"

namespace linecrew::io {
namespace {

using nlohmann::json;
using testing::data_dir;
using testing::expect_input_error;

json two_uavs() {
  return read_json_file(data_dir() / "scenarios" / "two_uavs.json");
}

TEST(JsonErrors, EveryBadFileMatchesItsExpectation) {
  const json expected = read_json_file(data_dir() / "bad" / "expected.json");
  ASSERT_FALSE(expected.empty());
  for (const auto& [name, want] : expected.items()) {
    SCOPED_TRACE(name);
    const std::string file = name + ".json";  // clang 14 cannot capture a structured binding
    expect_input_error([&] { load_scenario(data_dir() / "bad" / file); },
                       want.at("pointer").get<std::string>(), want.at("reason").get<std::string>());
  }
}

TEST(JsonErrors, EveryBadFileIsListed) {
  const json expected = read_json_file(data_dir() / "bad" / "expected.json");
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "bad")) {
    const std::string stem = entry.path().stem().string();
    if (stem == "expected" || stem == "syntax_error") continue;
    EXPECT_TRUE(expected.contains(stem)) << stem;
  }
}

TEST(JsonErrors, SyntaxErrorNamesLineAndColumn) {
  try {
    load_scenario(data_dir() / "bad" / "syntax_error.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_NE(e.reason().find("syntax_error.json"), std::string::npos) << e.reason();
    EXPECT_NE(e.reason().find("line 3, column 17"), std::string::npos) << e.reason();
  }
  expect_input_error([] { parse_json_text("{\n  \"a\": tru\n}"); }, "", "line 2, column");
  expect_input_error([] { parse_json_text(""); }, "", "syntax error");
}

TEST(JsonErrors, MissingFileMentionsPath) {
  expect_input_error([] { read_json_file("/nonexistent/x.json"); }, "", "/nonexistent/x.json");
}

TEST(JsonErrors, NonFiniteNumbersBuiltInCode) {
  json j = two_uavs();
  j["uavs"][1]["battery"]["capacity"] = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/1/battery/capacity", "must be finite");
  j = two_uavs();
  j["world"]["stations"][0]["position"][2] = std::numeric_limits<double>::infinity();
  expect_input_error([&] { scenario_from_json(j); }, "/world/stations/0/position/2",
                     "must be finite");
  j = two_uavs();
  j["actions"][3]["deadline"] = -std::numeric_limits<double>::infinity();
  expect_input_error([&] { scenario_from_json(j); }, "/actions/3/deadline", "must be finite");
}

TEST(JsonErrors, TypesAndShapes) {
  expect_input_error([] { scenario_from_json(json::array()); }, "", "expected object, got array");
  json j = two_uavs();
  j["uavs"] = json::object();
  expect_input_error([&] { scenario_from_json(j); }, "/uavs", "expected array, got object");
  j = two_uavs();
  j["world"].erase("stations");
  expect_input_error([&] { scenario_from_json(j); }, "/world/stations", "missing required field");
  j = two_uavs();
  j["uavs"][0]["id"] = "";
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/id", "must not be empty");
  j = two_uavs();
  j["actions"][2]["crew_size"] = 1.5;
  expect_input_error([&] { scenario_from_json(j); }, "/actions/2/crew_size", "expected integer");
  j["actions"][2]["crew_size"] = 2.0;  // integral floats are integers, as in JSON Schema
  EXPECT_NO_THROW(scenario_from_json(j));
  j["actions"][2]["crew_size"] = 100000;
  expect_input_error([&] { scenario_from_json(j); }, "/actions/2/crew_size", "must be <= 1000");
  j = two_uavs();
  j["uavs"][0]["start_position"] = {1, "2", 3};
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/start_position/1",
                     "expected number, got string");
  j = two_uavs();
  j["uavs"][0]["capabilities"] = {"thermal"};
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/capabilities",
                     "at least one of inspect");
  j = two_uavs();
  j["actions"][1]["waypoints"] = json::array();
  expect_input_error([&] { scenario_from_json(j); }, "/actions/1/waypoints", "must not be empty");
  j = two_uavs();
  j["world"]["stations"][0]["id"] = "S1";
  j["world"]["stations"].push_back({{"id", "S1"}, {"position", {1, 1, 1}}});
  expect_input_error([&] { scenario_from_json(j); }, "/world/stations/1/id",
                     "duplicate id \"S1\" (first at /world/stations/0)");
  j = two_uavs();
  j["actions"].push_back(j["actions"][0]);
  expect_input_error([&] { scenario_from_json(j); }, "/actions/4/id",
                     "duplicate id \"bring_tester\" (first at /actions/0)");
}

TEST(JsonErrors, UnknownFieldsListTheAllowedOnes) {
  json j = two_uavs();
  j["colour"] = "red";
  expect_input_error([&] { scenario_from_json(j); }, "/colour", "allowed: name, start_time, world");
  j = two_uavs();
  j["uavs"][0]["battery"]["colour"] = 1;
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/battery/colour",
                     "unknown field \"colour\"");
  // Pointer tokens are escaped per RFC 6901.
  j = two_uavs();
  j["weights"] = {{"a/b~c", 1}};
  expect_input_error([&] { scenario_from_json(j); }, "/weights/a~1b~0c", "unknown field \"a/b~c\"");
}

TEST(JsonErrors, RangesAndReferences) {
  json j = two_uavs();
  j["uavs"][0]["battery"]["reserve"] = -1;
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/battery/reserve", "must be >= 0");
  j = two_uavs();
  j["uavs"][1]["initial_charge"] = -1;
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/1/initial_charge", "must be >= 0");
  j = two_uavs();
  j["uavs"][1]["start_landed"] = "yes";
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/1/start_landed",
                     "expected boolean, got string");
  j = two_uavs();
  j["uavs"][0]["battery"] = {{"capacity", 50}};  // default reserve 0 < 50 fine; now make it invalid
  j["uavs"][0]["battery"]["reserve"] = 50;
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/battery/reserve",
                     "must be < capacity (50)");
  j = two_uavs();
  j["uavs"][0]["tool"] = "wrench";
  expect_input_error([&] { scenario_from_json(j); }, "/uavs/0/tool",
                     "unknown tool \"wrench\" (no depot keeps it)");
  j = two_uavs();
  j["actions"][0]["worker"] = "nobody";
  expect_input_error([&] { scenario_from_json(j); }, "/actions/0/worker",
                     "unknown worker \"nobody\"");
  j = two_uavs();
  j["tasks"] = {
      {{"id", "t"}, {"kind", "deliver"}, {"position", {0, 0, 0}}, {"duration", 1}, {"tool", "x"}}};
  expect_input_error([&] { scenario_from_json(j); }, "/tasks/0/tool", "unknown tool \"x\"");
  j["tasks"][0].erase("tool");
  j["tasks"][0]["worker"] = "W2";
  expect_input_error([&] { scenario_from_json(j); }, "/tasks/0/worker", "unknown worker \"W2\"");
  j["tasks"][0]["worker"] = "W1";
  j["tasks"][0]["id"] = "watch_w1";  // an action's id
  expect_input_error([&] { scenario_from_json(j); }, "/tasks/0/id",
                     "duplicate id \"watch_w1\" (first at /actions/2)");
  j["tasks"][0]["id"] = "watch_w1/monitor";
  expect_input_error([&] { scenario_from_json(j); }, "/tasks/0/id", "(first at /actions/2)");
  j["tasks"][0]["id"] = "t";
  j["tasks"][0]["split"] = "halves";
  expect_input_error([&] { scenario_from_json(j); }, "/tasks/0/split",
                     "unknown split policy \"halves\" (allowed: none, relay, fragment)");
  j = two_uavs();
  j["type_costs"] = {{"types", {{"PhysicalACW", {{"flying", 1}}}}}};
  expect_input_error([&] { scenario_from_json(j); }, "/type_costs/types/PhysicalACW/flying",
                     "unknown task kind \"flying\"");
  j = two_uavs();
  j["tool_handling_time"] = -0.5;
  expect_input_error([&] { scenario_from_json(j); }, "/tool_handling_time", "must be >= 0");
  j = two_uavs();
  j["actions"][1]["time_per_waypoint"] = 0;
  expect_input_error([&] { scenario_from_json(j); }, "/actions/1/time_per_waypoint", "must be > 0");
}

TEST(JsonErrors, ActionAndTaskPointersArePrefixed) {
  expect_input_error(
      [] {
        action_from_json(json{{"id", "a"}, {"kind", "inspect"}}, "/events/3/action");
      },
      "/events/3/action/waypoints", "missing required field");
  expect_input_error(
      [] {
        task_from_json(json{{"id", "t"}, {"kind", "inspect"}, {"position", {0, 0}}}, "/x");
      },
      "/x/position", "expected 3 coordinates");
}

TEST(JsonReader, CursorBasics) {
  const json j = {{"n", 3}, {"s", "x"}, {"big", 18446744073709551615ULL}};
  const JsonCursor c(j, "/root");
  EXPECT_EQ(c.required<int>("n"), 3);
  EXPECT_EQ(c.optional<double>("missing", 2.5), 2.5);
  EXPECT_EQ(c.maybe<std::string>("s"), "x");
  EXPECT_EQ(c.required<std::uint64_t>("big"), 18446744073709551615ULL);
  expect_input_error([&] { c.required<int>("big"); }, "/root/big", "must be <=");
  EXPECT_NO_THROW(c.finish());
  const JsonCursor d(j);
  d.required<int>("n");
  expect_input_error([&] { d.finish(); }, "/big", "unknown field \"big\" (allowed: n)");
  EXPECT_EQ(append_pointer("", "a/b"), "/a~1b");
  EXPECT_EQ(append_pointer("/x", std::size_t{4}), "/x/4");
}

}  // namespace
}  // namespace linecrew::io

namespace linecrew::io {
namespace {
TEST(JsonErrors, NumberOverflowIsAnInputError) {
  // Found by fuzz_scenario: nlohmann throws out_of_range (not parse_error) for this.
  testing::expect_input_error([] { parse_json_text("{\"name\": 1e99999}"); }, "",
                              "number overflow");
}

TEST(JsonErrors, UnreadableInputFilesSayWhy) {
  using testing::expect_input_error;
  const std::filesystem::path dir = testing::data_dir() / "scenarios";
  expect_input_error([&] { read_json_file(dir); }, "",
                     dir.string() + ": is a directory, not a file");
  expect_input_error([&] { load_scenario(dir / "missing.json"); }, "",
                     (dir / "missing.json").string() + ": cannot open: No such file or directory");
  expect_input_error([&] { open_input_file(dir); }, "", "is a directory, not a file");
}

}  // namespace
}  // namespace linecrew::io
