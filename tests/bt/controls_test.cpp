// Multi-tick semantic tests of the control nodes (scripted leaves).
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

using bt_test::expect_steps;
using bt_test::make_run;

TEST(Sequence, ResumesAtRunningChildAndResetsOnSuccess) {
  auto run = make_run("<Sequence><A/><B/><C/></Sequence>", R"({
    "A": {"kind": "action", "returns": ["SUCCESS"]},
    "B": {"kind": "action", "returns": ["RUNNING", "SUCCESS"]},
    "C": {"kind": "action", "returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}},
                      {"SUCCESS", {"B:run:SUCCESS", "C:start:SUCCESS"}},
                      {"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS", "C:start:SUCCESS"}}});
}

TEST(Sequence, FailureResetsAndRestartsFromFirstChild) {
  auto run = make_run("<Sequence><A/><B/></Sequence>", R"({
    "A": {"returns": ["SUCCESS"]}, "B": {"returns": ["FAILURE", "SUCCESS"]}})");
  expect_steps(*run, {{"FAILURE", {"A:start:SUCCESS", "B:start:FAILURE"}},
                      {"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}}});
}

TEST(Sequence, HaltFromOutsideHaltsRunningChild) {
  auto run = make_run("<Sequence><A/><B/></Sequence>", R"({
    "A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}});
  run->tree().halt();
  EXPECT_EQ(run->tree().root_status(), linecrew::bt::Status::Idle);
  for (const auto& n : run->tree().nodes()) EXPECT_EQ(n->status(), linecrew::bt::Status::Idle);
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}});
}

TEST(SequenceWithMemory, RetriesFailedChildWithoutRestarting) {
  auto run = make_run("<SequenceWithMemory><A/><B/><C/></SequenceWithMemory>", R"({
    "A": {"returns": ["SUCCESS"]}, "B": {"returns": ["FAILURE", "SUCCESS"]},
    "C": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"FAILURE", {"A:start:SUCCESS", "B:start:FAILURE"}},
                      {"SUCCESS", {"B:start:SUCCESS", "C:start:SUCCESS"}},
                      {"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS", "C:start:SUCCESS"}}});
}

TEST(Fallback, ResumesAtRunningChildAndStopsAtSuccess) {
  auto run = make_run("<Fallback><A/><B/><C/></Fallback>", R"({
    "A": {"returns": ["FAILURE"]}, "B": {"returns": ["RUNNING", "SUCCESS"]},
    "C": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:FAILURE", "B:start:RUNNING"}},
                      {"SUCCESS", {"B:run:SUCCESS"}},
                      {"SUCCESS", {"A:start:FAILURE", "B:start:SUCCESS"}}});
}

TEST(Fallback, AllFail) {
  auto run = make_run("<Fallback><C1/><C2/></Fallback>", R"({
    "C1": {"kind": "condition", "returns": ["FAILURE"]},
    "C2": {"kind": "condition", "returns": ["FAILURE"]}})");
  expect_steps(*run, {{"FAILURE", {"C1:cond:FAILURE", "C2:cond:FAILURE"}}});
}

TEST(ReactiveSequence, HaltsRunningActionWhenEarlierConditionFails) {
  auto run = make_run("<ReactiveSequence><C/><A/></ReactiveSequence>", R"({
    "C": {"kind": "condition", "returns": ["SUCCESS", "SUCCESS", "FAILURE", "SUCCESS"]},
    "A": {"kind": "action", "returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "A:start:RUNNING"}},
                      {"RUNNING", {"C:cond:SUCCESS", "A:run:RUNNING"}},
                      {"FAILURE", {"C:cond:FAILURE", "A:halt"}},
                      {"RUNNING", {"C:cond:SUCCESS", "A:start:RUNNING"}}});
}

TEST(ReactiveSequence, EarlierChildTurningRunningHaltsLaterRunningChild) {
  const std::string body = "<ReactiveSequence><A/><B/></ReactiveSequence>";
  const std::string script = R"({
    "A": {"returns": ["SUCCESS", "RUNNING"]}, "B": {"returns": ["RUNNING"]}})";
  auto v4 = make_run(body, script);
  expect_steps(*v4, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}},
                     {"RUNNING", {"A:start:RUNNING", "B:halt"}},
                     {"RUNNING", {"A:run:RUNNING"}}});
}

TEST(ReactiveSequence, V3RuleOnlyHaltsLaterSiblings) {
  // A succeeds, B runs; next tick A runs: both rules halt B (later sibling).
  // Then the earlier child C (SUCCESS) keeps status SUCCESS in V3 and is reset in V4.
  const std::string body = "<ReactiveSequence><C/><A/></ReactiveSequence>";
  const std::string script = R"({
    "C": {"kind": "condition", "returns": ["SUCCESS"]}, "A": {"returns": ["RUNNING"]}})";
  linecrew::bt::Factory v3factory;
  v3factory.set_reactive_rule(linecrew::bt::ReactiveRule::V3);
  auto v3 = make_run(body, script, std::move(v3factory));
  v3->tick();
  EXPECT_EQ(v3->tree().nodes()[1]->status(), linecrew::bt::Status::Success);
  auto v4 = make_run(body, script);
  v4->tick();
  EXPECT_EQ(v4->tree().nodes()[1]->status(), linecrew::bt::Status::Idle);
}

TEST(ReactiveFallback, HaltsRunningActionWhenEarlierConditionSucceeds) {
  auto run = make_run("<ReactiveFallback><C/><A/></ReactiveFallback>", R"({
    "C": {"kind": "condition", "returns": ["FAILURE", "SUCCESS", "FAILURE"]},
    "A": {"returns": ["RUNNING", "RUNNING", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:FAILURE", "A:start:RUNNING"}},
                      {"SUCCESS", {"C:cond:SUCCESS", "A:halt"}},
                      {"RUNNING", {"C:cond:FAILURE", "A:start:RUNNING"}}});
}

TEST(Parallel, TwoOfThreeSucceedsAndHaltsTheRest) {
  auto run =
      make_run(R"(<Parallel success_count="2" failure_count="2"><A/><B/><C/></Parallel>)", R"({
    "A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING", "SUCCESS"]},
    "C": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING", "C:start:RUNNING"}},
                      {"SUCCESS", {"B:run:SUCCESS", "C:halt"}}});
}

TEST(Parallel, FailsWhenSuccessBecomesImpossible) {
  auto run = make_run(R"(<Parallel success_count="2" failure_count="3"><A/><B/><C/></Parallel>)",
                      R"({"A": {"returns": ["FAILURE"]}, "B": {"returns": ["FAILURE"]},
                          "C": {"returns": ["RUNNING"]}})");
  // After A and B fail only C is left: 2 successes are impossible -> FAILURE before C ticks.
  expect_steps(*run, {{"FAILURE", {"A:start:FAILURE", "B:start:FAILURE"}}});
}

TEST(Parallel, NegativeThresholdsMeanAll) {
  auto run = make_run(R"(<Parallel success_count="-1" failure_count="-1"><A/><B/></Parallel>)",
                      R"({"A": {"returns": ["RUNNING", "SUCCESS"]},
                          "B": {"returns": ["SUCCESS"]}})");
  expect_steps(
      *run, {{"RUNNING", {"A:start:RUNNING", "B:start:SUCCESS"}}, {"SUCCESS", {"A:run:SUCCESS"}}});
}

TEST(Parallel, ThresholdAboveChildCountThrows) {
  auto run = make_run(R"(<Parallel success_count="3"><A/><B/></Parallel>)",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  EXPECT_THROW(run->tick(), std::logic_error);
}

TEST(ParallelAll, WaitsForAllAndCountsFailures) {
  auto run = make_run(R"(<ParallelAll max_failures="2"><A/><B/><C/></ParallelAll>)", R"({
    "A": {"returns": ["FAILURE"]}, "B": {"returns": ["RUNNING", "SUCCESS"]},
    "C": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:FAILURE", "B:start:RUNNING", "C:start:SUCCESS"}},
                      {"SUCCESS", {"B:run:SUCCESS"}}});
  auto fail =
      make_run(R"(<ParallelAll><A/><B/></ParallelAll>)",
               R"({"A": {"returns": ["FAILURE"]}, "B": {"returns": ["RUNNING", "SUCCESS"]}})");
  expect_steps(
      *fail, {{"RUNNING", {"A:start:FAILURE", "B:start:RUNNING"}}, {"FAILURE", {"B:run:SUCCESS"}}});
}

TEST(IfThenElse, BranchesAndIsNotReactive) {
  auto run = make_run("<IfThenElse><C/><T/><E/></IfThenElse>", R"({
    "C": {"kind": "condition", "returns": ["SUCCESS", "FAILURE"]},
    "T": {"returns": ["RUNNING", "SUCCESS"]}, "E": {"returns": ["FAILURE"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "T:start:RUNNING"}},
                      {"SUCCESS", {"T:run:SUCCESS"}},
                      {"FAILURE", {"C:cond:FAILURE", "E:start:FAILURE"}}});
  auto two = make_run("<IfThenElse><C/><T/></IfThenElse>",
                      R"({"C": {"kind": "condition", "returns": ["FAILURE"]},
                          "T": {"returns": ["SUCCESS"]}})");
  expect_steps(*two, {{"FAILURE", {"C:cond:FAILURE"}}});
}

TEST(WhileDoElse, ConditionChangeHaltsRunningBranch) {
  auto run = make_run("<WhileDoElse><C/><D/><E/></WhileDoElse>", R"({
    "C": {"kind": "condition", "returns": ["SUCCESS", "SUCCESS", "FAILURE", "FAILURE"]},
    "D": {"returns": ["RUNNING"]}, "E": {"returns": ["RUNNING", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "D:start:RUNNING"}},
                      {"RUNNING", {"C:cond:SUCCESS", "D:run:RUNNING"}},
                      {"RUNNING", {"C:cond:FAILURE", "D:halt", "E:start:RUNNING"}},
                      {"SUCCESS", {"C:cond:FAILURE", "E:run:SUCCESS"}}});
}

TEST(WhileDoElse, TwoChildrenFailWhenConditionFails) {
  auto run = make_run("<WhileDoElse><C/><D/></WhileDoElse>", R"({
    "C": {"kind": "condition", "returns": ["SUCCESS", "FAILURE"]}, "D": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "D:start:RUNNING"}},
                      {"FAILURE", {"C:cond:FAILURE", "D:halt"}}});
}

TEST(Switch, SelectsCaseReactivelyAndHaltsPreviousBranch) {
  auto run = make_run(
      R"(<Switch3 variable="{v}" case_1="1" case_2="two" case_3="3.0"><A/><B/><C/><D/></Switch3>)",
      R"({"A": {"returns": ["RUNNING"]}, "B": {"returns": ["RUNNING"]},
          "C": {"returns": ["SUCCESS"]}, "D": {"returns": ["SUCCESS"]},
          "blackboard": [{"tick": 1, "key": "v", "value": "1"}, {"tick": 2, "key": "v", "value": "two"},
                         {"tick": 3, "key": "v", "value": 3}, {"tick": 4, "key": "v", "value": "x"}]})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:halt", "B:start:RUNNING"}},
                      {"SUCCESS", {"B:halt", "C:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}}});
}

TEST(Switch, MissingVariableSelectsDefault) {
  auto run =
      make_run(R"(<Switch2 variable="{nothing}" case_1="a" case_2="b"><A/><B/><D/></Switch2>)",
               R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]},
                          "D": {"returns": ["FAILURE"]}})");
  expect_steps(*run, {{"FAILURE", {"D:start:FAILURE"}}});
}
