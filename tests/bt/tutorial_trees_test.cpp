// Trees written here in each style BT.CPP's tutorials teach (tests/bt/trees/*.xml): compact
// and explicit node spellings, ports through the blackboard, scripts and enums, a tree without
// ID, pre/post-condition attributes, subtrees with every remapping form, <TreeNodesModel> as
// Groot2 saves it, reactive controls, Switch, Timeout, loops and TryCatch. Each loads and runs
// with scripted stub leaves; the events of every tick are checked exactly.
#include <gtest/gtest.h>

#include <string>

#include "bt_test_util.hpp"

using bt_test::expect_steps;
namespace bt = linecrew::bt;

namespace {
std::unique_ptr<bt::DryRun> load(const std::string& file, const std::string& script,
                                 bt::Factory factory = bt::Factory{}) {
  auto run = std::make_unique<bt::DryRun>(std::move(factory), bt::DryRunScript::parse(script));
  run->load_file(std::string(LINECREW_SOURCE_DIR) + "/tests/bt/trees/" + file);
  return run;
}

const char* kFetchScript = R"({
  "dock_free": {"kind": "condition", "returns": ["SUCCESS"]},
  "approach": {"returns": ["RUNNING", "SUCCESS"]},
  "grab": {"returns": ["FAILURE"]},
  "regrip": {"returns": ["FAILURE", "SUCCESS"]},
  "damaged": {"kind": "condition", "returns": ["FAILURE"]}})";

const std::vector<bt_test::Step> kFetchSteps = {
    {"RUNNING", {"dock_free:cond:SUCCESS", "approach:start:RUNNING"}},
    // RetryUntilSuccessful yields after a failure that happened in the tick it started in.
    {"RUNNING", {"approach:run:SUCCESS", "grab:start:FAILURE", "regrip:start:FAILURE"}},
    {"SUCCESS", {"regrip:start:SUCCESS", "damaged:cond:FAILURE"}},
};
}  // namespace

TEST(TutorialTrees, CompactAndExplicitSpellingsRunTheSame) {
  auto compact = load("basic_compact.xml", kFetchScript);
  expect_steps(*compact, kFetchSteps);
  auto explicit_form = load("basic_explicit.xml", kFetchScript);
  expect_steps(*explicit_form, kFetchSteps);
}

TEST(TutorialTrees, PortsScriptsEnumsAndATreeWithoutId) {
  bt::Factory factory;
  factory.register_scripting_enums({{"LEFT", 1}, {"RIGHT", 2}});
  auto run = load("ports_and_scripts.xml", R"({
      "ComputeRoute": {"returns": ["SUCCESS"]},
      "FollowRoute": {"returns": ["RUNNING", "SUCCESS"]},
      "Announce": {"returns": ["SUCCESS"]},
      "blackboard": [{"tick": 1, "key": "route", "value": "A;B;C"}]})",
                  std::move(factory));
  EXPECT_EQ(run->tree().id(), "BehaviorTree_0");
  expect_steps(*run, {{"RUNNING", {"ComputeRoute:start:SUCCESS", "FollowRoute:start:RUNNING"}},
                      {"SUCCESS", {"FollowRoute:run:SUCCESS", "Announce:start:SUCCESS"}}});
  const auto bb = run->tree().root_blackboard();
  EXPECT_EQ(bb->get<std::string>("planned"), "A;B;C");
  EXPECT_EQ(bb->get<int>("lane"), 1);
  EXPECT_EQ(bb->get<double>("speed"), 2.5);
}

TEST(TutorialTrees, PreAndPostConditionAttributes) {
  auto run = load("pre_post_conditions.xml", R"({
      "OpenDoor": {"returns": ["SUCCESS"]},
      "Walk": {"returns": ["RUNNING"]},
      "Photograph": {"returns": ["SUCCESS"]},
      "blackboard": [{"tick": 3, "key": "door_open", "value": "false"}]})");
  expect_steps(*run, {{"RUNNING", {"OpenDoor:start:SUCCESS", "Walk:start:RUNNING"}},
                      {"RUNNING", {"Walk:run:RUNNING"}},
                      // _while turned false: Walk is halted and skipped, the Sequence goes on.
                      {"SUCCESS", {"Walk:halt", "Photograph:start:SUCCESS"}}});
  const auto bb = run->tree().root_blackboard();
  EXPECT_EQ(bb->get<std::string>("result"), "halted");
  EXPECT_EQ(bb->get<int>("attempts"), 1);
}

TEST(TutorialTrees, SubtreesWithEveryRemappingFormAndGroot2Models) {
  auto run = load("subtrees_remapping.xml", R"({
      "FlyTo": {"returns": ["SUCCESS"]},
      "TakePhoto": {"returns": ["SUCCESS"]},
      "Touchdown": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS",
                       {"FlyTo:start:SUCCESS", "FlyTo:start:SUCCESS", "TakePhoto:start:SUCCESS",
                        "Touchdown:start:SUCCESS"}}});
  const auto bb = run->tree().root_blackboard();
  EXPECT_EQ(bb->get<std::string>("flight_report"), "tower-3@40");  // {key} remapping
  EXPECT_EQ(bb->get<std::string>("second_report"), "depot@15");    // literal and {=}
  EXPECT_EQ(bb->get<std::string>("inspected"), "tower-3");         // _autoremap both ways
  EXPECT_EQ(bb->get<std::string>("_secret"), "parent");            // private under autoremap
  EXPECT_FALSE(bb->contains("pad"));  // the model default stayed inside Land
}

TEST(TutorialTrees, ReactiveSwitchLoopAndTryCatch) {
  const auto factory = [] {
    bt::Factory f;
    f.register_scripting_enums({{"SURVEY", 1}, {"RETURN", 2}});
    return f;
  };
  auto run = load("reactive_and_more.xml", R"({
      "BatteryOk": {"kind": "condition", "returns": ["SUCCESS"]},
      "MoveArm": {"returns": ["RUNNING", "RUNNING", "SUCCESS"]},
      "Survey": {"returns": ["SUCCESS"]}, "ReturnHome": {"returns": ["SUCCESS"]},
      "Idle": {"returns": ["SUCCESS"]},
      "ScanSide": {"returns": ["SUCCESS", "FAILURE"]}, "Cleanup": {"returns": ["SUCCESS"]},
      "tick_ms": 100, "blackboard": [{"tick": 1, "key": "mode", "value": 2}]})",
                  factory());
  expect_steps(*run, {{"RUNNING", {"BatteryOk:cond:SUCCESS", "MoveArm:start:RUNNING"}},
                      {"RUNNING", {"BatteryOk:cond:SUCCESS", "MoveArm:run:RUNNING"}},
                      {"RUNNING",
                       {"BatteryOk:cond:SUCCESS", "MoveArm:run:SUCCESS", "ReturnHome:start:SUCCESS",
                        "ScanSide:start:SUCCESS"}},
                      {"FAILURE", {"ScanSide:start:FAILURE", "Cleanup:start:SUCCESS"}}});
  // The same tree with an arm that never finishes: the 250 ms Timeout halts it at t = 0.3 s.
  auto stuck = load("reactive_and_more.xml", R"({
      "BatteryOk": {"kind": "condition", "returns": ["SUCCESS"]},
      "MoveArm": {"returns": ["RUNNING"]},
      "Survey": {"returns": ["SUCCESS"]}, "ReturnHome": {"returns": ["SUCCESS"]},
      "Idle": {"returns": ["SUCCESS"]},
      "ScanSide": {"returns": ["SUCCESS"]}, "Cleanup": {"returns": ["SUCCESS"]},
      "tick_ms": 100})",
                    factory());
  expect_steps(*stuck, {{"RUNNING", {"BatteryOk:cond:SUCCESS", "MoveArm:start:RUNNING"}},
                        {"RUNNING", {"BatteryOk:cond:SUCCESS", "MoveArm:run:RUNNING"}},
                        {"RUNNING", {"BatteryOk:cond:SUCCESS", "MoveArm:run:RUNNING"}},
                        {"FAILURE", {"BatteryOk:cond:SUCCESS", "MoveArm:halt"}}});
}
