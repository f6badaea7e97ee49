// BT.CPP 4.x conformance: multi-tick scenarios with the exact leaf events of every tick and the
// root status of every tick. Expectations come from BT.CPP 4.x's documented semantics and its
// source (docs/bt.md states each rule and every place where linecrew differs on purpose).
// Notation in comments: A(RRS) = stateful action returning RUNNING, RUNNING, then SUCCESS and
// repeating the last entry.
#include <gtest/gtest.h>

#include "bt_test_util.hpp"
#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/controls/switch_node.hpp"

using bt_test::expect_steps;
using bt_test::make_run;
using bt_test::make_run_doc;
namespace bt = linecrew::bt;

// --- Issue item 1: Timeout msec="0" means "no timer" ------------------------------------------
TEST(Conformance, TimeoutZeroIsNoTimer) {
  auto run = make_run(R"(<Timeout msec="0"><A/></Timeout>)",
                      R"({"A": {"returns": ["RUNNING", "RUNNING", "SUCCESS"]}, "tick_ms": 100})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}},
                      {"SUCCESS", {"A:run:SUCCESS"}}});
}

TEST(Conformance, TimeoutFiresOnInjectedTime) {
  // 250 ms timeout, ticks 100 ms apart: ticks at 0, 100, 200 run the child; at 300 it is halted.
  auto run = make_run(R"(<Timeout msec="250"><A/></Timeout>)",
                      R"({"A": {"returns": ["RUNNING"]}, "tick_ms": 100})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}},
                      {"FAILURE", {"A:halt"}},
                      {"RUNNING", {"A:start:RUNNING"}}});
}

// --- Issue item 2: skipped children count against the resolved Parallel threshold -------------
TEST(Conformance, ParallelNegativeSuccessCountCountsSkippedChildren) {
  auto run = make_run(R"(<Parallel success_count="-2">
      <RunOnce><A/></RunOnce><RunOnce><B/></RunOnce><X/></Parallel>)",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]},
                          "X": {"returns": ["RUNNING"]}})");
  // N = 3, threshold -2 -> 2. Tick 1: A and B succeed (2 >= 2) before X is ticked.
  // Tick 2: both RunOnce are skipped: 0 successes + 2 skipped >= 2 -> SUCCESS, X never ticked.
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}}, {"SUCCESS", {}}});
}

TEST(Conformance, ParallelAllChildrenSkipped) {
  auto run = make_run("<Parallel><RunOnce><A/></RunOnce></Parallel>",
                      R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}}, {"SUCCESS", {}}});
  // success_count -1 with N = 1: 0 + 1 skipped >= 1 -> SUCCESS (not SKIPPED): the threshold
  // check runs after each child, before "all skipped" is looked at, as in BT.CPP.
}

// --- Issue item 3: a finished root is reset to IDLE --------------------------------------------
TEST(Conformance, FinishedRootIsResetSoAllSkippedIsRearmed) {
  auto seq = make_run("<Sequence><RunOnce><A/></RunOnce><RunOnce><B/></RunOnce></Sequence>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  expect_steps(
      *seq,
      {{"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}}, {"SKIPPED", {}}, {"SKIPPED", {}}});
  // As in BT.CPP, a control that set itself RUNNING and then returned SKIPPED keeps RUNNING
  // (SKIPPED is never recorded); it has no running child, so halting it is harmless.
  EXPECT_EQ(seq->tree().root()->status(), bt::Status::Running);
  auto fb = make_run("<Fallback><RunOnce><A/></RunOnce><RunOnce><B/></RunOnce></Fallback>",
                     R"({"A": {"returns": ["FAILURE"]}, "B": {"returns": ["FAILURE"]}})");
  expect_steps(
      *fb, {{"FAILURE", {"A:start:FAILURE", "B:start:FAILURE"}}, {"SKIPPED", {}}, {"SKIPPED", {}}});
}

TEST(Conformance, StatefulRootIsRestartedEveryTickAfterFinishing) {
  auto run = make_run("<A/>", R"({"A": {"returns": ["SUCCESS", "FAILURE"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}}, {"FAILURE", {"A:start:FAILURE"}}});
}

TEST(Conformance, SkippedNodeKeepsItsStatus) {
  auto run = make_run("<Sequence><RunOnce><A/></RunOnce><B/></Sequence>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}});
  run->tree().halt();
  expect_steps(*run, {{"RUNNING", {"B:start:RUNNING"}}});
  // The RunOnce returned SKIPPED in tick 2 but was never recorded as SKIPPED.
  EXPECT_EQ(run->tree().nodes()[1]->status(), bt::Status::Idle);
}

// --- Issue item 4: finished stateful nodes are latched inside running parents ------------------
TEST(Conformance, WhileDoElseLatchesFinishedStatefulCondition) {
  auto run = make_run("<WhileDoElse><A/><D/><E/></WhileDoElse>",
                      R"({"A": {"returns": ["SUCCESS", "FAILURE"]},
                          "D": {"returns": ["RUNNING"]}, "E": {"returns": ["RUNNING"]}})");
  // Tick 2: A still holds SUCCESS (WhileDoElse does not reset it while running): no user code
  // is called, D keeps running.
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "D:start:RUNNING"}},
                      {"RUNNING", {"D:run:RUNNING"}},
                      {"RUNNING", {"D:run:RUNNING"}}});
}

TEST(Conformance, WhileDoElseConditionNodesAreReEvaluated) {
  auto run = make_run("<WhileDoElse><C/><D/><E/></WhileDoElse>",
                      R"({"C": {"kind": "condition", "returns": ["SUCCESS", "FAILURE"]},
                          "D": {"returns": ["RUNNING"]}, "E": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "D:start:RUNNING"}},
                      {"RUNNING", {"C:cond:FAILURE", "D:halt", "E:start:RUNNING"}}});
}

TEST(Conformance, ReactiveRuleV3ReproducesBtCpp38LatchedChild) {
  const std::string body = "<ReactiveSequence><A/><B/></ReactiveSequence>";
  const std::string script =
      R"({"A": {"returns": ["SUCCESS", "FAILURE"]}, "B": {"returns": ["RUNNING"]}})";
  // BT.CPP 3.8: only later siblings are halted, so A keeps SUCCESS and, being a stateful
  // action, is not restarted: B keeps running.
  bt::Factory v3;
  v3.set_reactive_rule(bt::ReactiveRule::V3);
  auto old = make_run(body, script, std::move(v3));
  expect_steps(
      *old, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}, {"RUNNING", {"B:run:RUNNING"}}});
  // BT.CPP 4.x: every other child is reset when B runs, so A starts again and fails.
  auto now = make_run(body, script);
  expect_steps(*now, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}},
                      {"FAILURE", {"A:start:FAILURE", "B:halt"}}});
}

// --- Issue item 5: Switch case matching ---------------------------------------------------------
TEST(Conformance, SwitchMatchesNumbersOnlyWhenBothParseCompletely) {
  auto run = make_run(
      R"(<Switch2 variable="{v}" case_1="1" case_2="inf"><A/><B/><D/></Switch2>)",
      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}, "D": {"returns": ["SUCCESS"]},
          "blackboard": [{"tick": 1, "key": "v", "value": "1.0000001"},
                         {"tick": 2, "key": "v", "value": " 1"},
                         {"tick": 3, "key": "v", "value": "+1"},
                         {"tick": 4, "key": "v", "value": "0x1"},
                         {"tick": 5, "key": "v", "value": "INF"},
                         {"tick": 6, "key": "v", "value": "1.0"},
                         {"tick": 7, "key": "v", "value": "inf"},
                         {"tick": 8, "key": "v", "value": "1abc"}]})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}},
                      {"SUCCESS", {"A:start:SUCCESS"}},
                      {"SUCCESS", {"B:start:SUCCESS"}},
                      {"SUCCESS", {"D:start:SUCCESS"}}});
}

TEST(Conformance, SwitchCaseMatchingRule) {
  EXPECT_TRUE(bt::switch_case_matches("1.0000001", "1", nullptr));
  EXPECT_FALSE(bt::switch_case_matches("1.001", "1", nullptr));
  EXPECT_FALSE(bt::switch_case_matches(" 1", "1", nullptr));
  EXPECT_FALSE(bt::switch_case_matches("+1", "1", nullptr));
  EXPECT_FALSE(bt::switch_case_matches("0x1", "1", nullptr));
  EXPECT_FALSE(bt::switch_case_matches("INF", "inf", nullptr));
  EXPECT_FALSE(bt::switch_case_matches("", "0", nullptr));
  EXPECT_TRUE(bt::switch_case_matches("3", "3.0", nullptr));
  EXPECT_TRUE(bt::switch_case_matches("-2", "-2.0000000", nullptr));
  const bt::ScriptingEnums enums{{"RED", 1}, {"BLUE", 2}};
  EXPECT_TRUE(bt::switch_case_matches("1", "RED", &enums));
  EXPECT_TRUE(bt::switch_case_matches("BLUE", "2", &enums));
  EXPECT_FALSE(bt::switch_case_matches("BLUE", "RED", &enums));
  EXPECT_FALSE(bt::switch_case_matches("1", "RED", nullptr));
}

TEST(Conformance, SwitchSkippedCaseSkipsTheSwitch) {
  auto run = make_run(
      R"(<Switch2 variable="x" case_1="x" case_2="y"><RunOnce><A/></RunOnce><B/><D/></Switch2>)",
      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}, "D": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}}, {"SKIPPED", {}}});
}

// --- Issue item 6: private keys under _autoremap -----------------------------------------------
TEST(Conformance, AutoremapKeepsUnderscoreKeysPrivateBothWays) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetBlackboard value="parent" output_key="_v"/>
      <SetBlackboard value="parent" output_key="v"/>
      <SubTree ID="Writer" _autoremap="true"/>
      <SubTree ID="Reader" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Writer">
    <Sequence>
      <SetBlackboard value="child" output_key="_v"/>
      <SetBlackboard value="{_v}" output_key="copied"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Reader">
    <SetBlackboard value="{_v}" output_key="seen"/>
  </BehaviorTree></root>)");
  // Reader's own _v is unset: copying it fails, so the whole Sequence fails.
  EXPECT_EQ(tree.tick_once(), bt::Status::Failure);
  const auto bb = tree.root_blackboard();
  EXPECT_EQ(bb->get<std::string>("_v"), "parent");     // the child's write stayed private
  EXPECT_EQ(bb->get<std::string>("copied"), "child");  // a public key reaches the parent
  EXPECT_FALSE(bb->contains("seen"));
}

// --- Issue item 7: SetBlackboard output_key="{k}" writes the entry named by k -------------------
TEST(Conformance, SetBlackboardOutputKeyRemappedNamesTheDestination) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <SetBlackboard value="v" output_key="k"/>
      <SetBlackboard value="42" output_key="{k}"/>
      <SetBlackboard value="w" output_key="k"/>
      <SetBlackboard value="{v}" output_key="{k}"/>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
  const auto bb = tree.root_blackboard();
  EXPECT_EQ(bb->get<std::string>("k"), "w");
  EXPECT_EQ(bb->get<std::string>("v"), "42");  // named by the value of k ("v")
  EXPECT_EQ(bb->get<std::string>("w"), "42");  // {v} copied into the entry now named by k
}

TEST(Conformance, SetBlackboardCopiesTypedValues) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
      <SetBlackboard value="{src}" output_key="dst"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tick_once(), bt::Status::Failure);  // src unset
  tree.root_blackboard()->set("src", 2.5);
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
  const auto entry = tree.root_blackboard()->find_entry("dst");
  ASSERT_NE(entry, nullptr);
  EXPECT_NE(std::any_cast<double>(&entry->value), nullptr);  // the type is kept
}

TEST(Conformance, SetBlackboardWithUnsetKeyEntryIsAnError) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
      <SetBlackboard value="1" output_key="{k}"/></BehaviorTree></root>)");
  EXPECT_THROW(tree.tick_once(), std::runtime_error);
}

// --- Issue item 9: SequenceWithMemory and IfThenElse rules (docs/bt.md, differences table) ------
TEST(Conformance, SequenceWithMemoryRunsSynchronousChildrenInOneTick) {
  // linecrew's rule (BT.CPP yields RUNNING after A under tickExactlyOnce; docs/bt.md).
  auto run = make_run("<SequenceWithMemory><A/><B/></SequenceWithMemory>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}}});
}

TEST(Conformance, SequenceWithMemoryKeepsItsIndexAcrossHalt) {
  auto run = make_run("<SequenceWithMemory><A/><B/></SequenceWithMemory>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}});
  run->tree().halt();
  expect_steps(*run, {{"RUNNING", {"B:start:RUNNING"}}});
}

TEST(Conformance, IfThenElseResetsAFailedConditionWithoutElse) {
  // linecrew's rule: the failed condition is reset and re-run next time. BT.CPP leaves a
  // stateful condition at FAILURE, so it returns FAILURE forever without calling it (docs/bt.md).
  auto run =
      make_run("<IfThenElse><A/><B/></IfThenElse>",
               R"({"A": {"returns": ["FAILURE", "SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"FAILURE", {"A:start:FAILURE"}},
                      {"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}}});
}

// --- Async controls ------------------------------------------------------------------------------
TEST(Conformance, AsyncSequenceYieldsAfterSynchronousChildren) {
  auto run = make_run("<AsyncSequence><A/><B/><C/></AsyncSequence>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING", "SUCCESS"]},
                          "C": {"returns": ["SUCCESS"]}})");
  // B finished in a later tick than it started in: no yield after it.
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"B:start:RUNNING"}},
                      {"SUCCESS", {"B:run:SUCCESS", "C:start:SUCCESS"}},
                      {"RUNNING", {"A:start:SUCCESS"}}});
}

TEST(Conformance, AsyncSequenceCanBeInterruptedBetweenChildren) {
  auto run =
      make_run("<ReactiveSequence><C/><AsyncSequence><A/><B/></AsyncSequence></ReactiveSequence>",
               R"({"C": {"kind": "condition", "returns": ["SUCCESS", "FAILURE"]},
          "A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "A:start:SUCCESS"}},
                      {"FAILURE", {"C:cond:FAILURE"}},
                      {"FAILURE", {"C:cond:FAILURE"}}});
}

TEST(Conformance, AsyncFallbackYieldsAfterSynchronousFailures) {
  auto run =
      make_run("<AsyncFallback><A/><B/></AsyncFallback>",
               R"({"A": {"returns": ["FAILURE"]}, "B": {"returns": ["FAILURE", "SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:FAILURE"}},
                      {"FAILURE", {"B:start:FAILURE"}},
                      {"RUNNING", {"A:start:FAILURE"}},
                      {"SUCCESS", {"B:start:SUCCESS"}}});
}

// --- Time-based nodes on the dry run's injected clock (tick_ms) ----------------------------------
TEST(Conformance, SleepAndDelayOnInjectedTime) {
  auto sleep = make_run(R"(<Sequence><Sleep msec="250"/><A/></Sequence>)",
                        R"({"A": {"returns": ["SUCCESS"]}, "tick_ms": 100})");
  expect_steps(*sleep, {{"RUNNING", {}},
                        {"RUNNING", {}},
                        {"RUNNING", {}},
                        {"SUCCESS", {"A:start:SUCCESS"}},
                        {"RUNNING", {}}});
  auto delay = make_run(R"(<Delay delay_msec="150"><A/></Delay>)",
                        R"({"A": {"returns": ["RUNNING", "SUCCESS"]}, "tick_ms": 100})");
  expect_steps(*delay, {{"RUNNING", {}},
                        {"RUNNING", {}},
                        {"RUNNING", {"A:start:RUNNING"}},
                        {"SUCCESS", {"A:run:SUCCESS"}}});
}
