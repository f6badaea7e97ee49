// Pre/post-condition attributes, Script / ScriptCondition / Precondition: multi-tick scenarios
// with the exact leaf events of every tick, and the blackboard the scripts leave behind.
#include <gtest/gtest.h>

#include "bt_test_util.hpp"
#include "linecrew/bt/factory.hpp"
#include "linecrew/bt/load_error.hpp"
#include "linecrew/bt/script.hpp"

using bt_test::expect_steps;
using bt_test::make_run;
namespace bt = linecrew::bt;

namespace {
std::string load_error(const std::string& body) {
  try {
    bt::Factory factory;
    factory.create_tree_from_text(bt_test::wrap(body));
  } catch (const bt::LoadError& e) {
    return e.what();
  }
  return "(loaded)";
}
}  // namespace

TEST(PreConditions, SkipIfSkipsWithoutTicking) {
  auto run = make_run(R"(<Sequence><A _skipIf="skip"/><B/></Sequence>)",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["SUCCESS"]},
                          "blackboard": [{"tick": 1, "key": "skip", "value": "false"},
                                         {"tick": 2, "key": "skip", "value": "true"}]})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS", "B:start:SUCCESS"}},
                      {"SUCCESS", {"B:start:SUCCESS"}}});
}

TEST(PreConditions, FailureIfIsCheckedBeforeSuccessIf) {
  auto run = make_run(R"(<A _successIf="s" _failureIf="f"/>)",
                      R"({"A": {"returns": ["RUNNING"]},
                          "blackboard": [{"tick": 1, "key": "s", "value": "true"},
                                         {"tick": 1, "key": "f", "value": "true"},
                                         {"tick": 2, "key": "f", "value": "false"},
                                         {"tick": 3, "key": "s", "value": "false"}]})");
  expect_steps(*run, {{"FAILURE", {}}, {"SUCCESS", {}}, {"RUNNING", {"A:start:RUNNING"}}});
}

TEST(PreConditions, OnlyWhileIsCheckedWhileRunning) {
  auto run = make_run(R"(<Sequence><A _skipIf="skip" _while="go"/><B/></Sequence>)",
                      R"({"A": {"returns": ["RUNNING"]}, "B": {"returns": ["SUCCESS"]},
                          "blackboard": [{"tick": 1, "key": "skip", "value": "false"},
                                         {"tick": 1, "key": "go", "value": "true"},
                                         {"tick": 2, "key": "skip", "value": "true"},
                                         {"tick": 3, "key": "go", "value": "false"},
                                         {"tick": 4, "key": "skip", "value": "false"}]})");
  // Tick 2: _skipIf is true but A is RUNNING: not looked at. Tick 3: _while turns false: A is
  // halted and skipped, the Sequence goes on. Tick 4: _while is false at the start: skipped.
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}},
                      {"SUCCESS", {"A:halt", "B:start:SUCCESS"}},
                      {"SUCCESS", {"B:start:SUCCESS"}}});
}

TEST(PreConditions, ConditionOnAControlKeepsItsChildrenUnticked) {
  auto run = make_run(R"(<Sequence _successIf="done"><A/></Sequence>)",
                      R"({"A": {"returns": ["FAILURE"]},
                          "blackboard": [{"tick": 1, "key": "done", "value": 1},
                                         {"tick": 2, "key": "done", "value": 0}]})");
  expect_steps(*run, {{"SUCCESS", {}}, {"FAILURE", {"A:start:FAILURE"}}});
}

TEST(PostConditions, RunAfterFinishedTicksAndHalts) {
  auto run = make_run(R"(<ReactiveSequence>
        <C/>
        <A _onSuccess="r := 'ok'; n += 1" _onFailure="r := 'ko'" _post="posts += 1"
           _onHalted="halted := true"/>
      </ReactiveSequence>)",
                      R"({"C": {"kind": "condition", "returns": ["SUCCESS", "SUCCESS", "SUCCESS",
                                                                  "FAILURE", "SUCCESS"]},
                          "A": {"returns": ["SUCCESS", "FAILURE", "RUNNING", "RUNNING", "RUNNING"]},
                          "blackboard": [{"tick": 1, "key": "n", "value": 0},
                                         {"tick": 1, "key": "posts", "value": 0}]})");
  auto& bb = *run->tree().root_blackboard();
  expect_steps(*run, {{"SUCCESS", {"C:cond:SUCCESS", "A:start:SUCCESS"}}});
  EXPECT_EQ(bb.get<std::string>("r"), "ok");
  EXPECT_EQ(bb.get<int>("n"), 1);
  expect_steps(*run, {{"FAILURE", {"C:cond:SUCCESS", "A:start:FAILURE"}}});
  EXPECT_EQ(bb.get<std::string>("r"), "ko");
  EXPECT_EQ(bb.get<int>("posts"), 2);
  expect_steps(*run, {{"RUNNING", {"C:cond:SUCCESS", "A:start:RUNNING"}},
                      {"FAILURE", {"C:cond:FAILURE", "A:halt"}}});
  EXPECT_EQ(bb.get<bool>("halted"), true);
  EXPECT_EQ(bb.get<int>("posts"), 2);  // RUNNING and halted ticks run no _post
}

TEST(PostConditions, AlsoAfterAPreconditionDecidedTheResult) {
  auto run = make_run(R"(<A _successIf="true" _onSuccess="hit := 1"/>)",
                      R"({"A": {"returns": ["FAILURE"]}})");
  expect_steps(*run, {{"SUCCESS", {}}});
  EXPECT_EQ(run->tree().root_blackboard()->get<int>("hit"), 1);
}

TEST(Conditions, SubtreeNodeConditionsUseTheParentScope) {
  auto run = bt_test::make_run_doc(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <Sequence>
        <Script code="go := false; count := 0"/>
        <SubTree ID="Sub" _skipIf="!go" _onSuccess="count += 1"/>
        <Script code="go := true"/>
        <SubTree ID="Sub" _skipIf="!go" _onSuccess="count += 1"/>
      </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Sub"><A/></BehaviorTree></root>)",
                                   R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SUCCESS", {"A:start:SUCCESS"}}});
  EXPECT_EQ(run->tree().root_blackboard()->get<int>("count"), 1);
}

TEST(Conditions, LatchedNodeIsNotRechecked) {
  // A sits at SUCCESS inside a running WhileDoElse: no pre-condition is evaluated for it (its
  // _failureIf would now be true), it returns its latched status, and its _post runs again.
  auto run = make_run(R"(<WhileDoElse><A _failureIf="stop" _post="posts += 1"/><D/></WhileDoElse>)",
                      R"({"A": {"returns": ["SUCCESS"]}, "D": {"returns": ["RUNNING"]},
                          "blackboard": [{"tick": 1, "key": "stop", "value": "false"},
                                         {"tick": 1, "key": "posts", "value": 0},
                                         {"tick": 2, "key": "stop", "value": "true"}]})");
  expect_steps(
      *run, {{"RUNNING", {"A:start:SUCCESS", "D:start:RUNNING"}}, {"RUNNING", {"D:run:RUNNING"}}});
  EXPECT_EQ(run->tree().root_blackboard()->get<int>("posts"), 2);
}

TEST(ScriptNodes, ScriptAndScriptCondition) {
  auto run = make_run(R"(<Sequence>
      <Script code="x := 40; label := 'go'"/>
      <Script code="x += 2"/>
      <ScriptCondition code="x == 42 &amp;&amp; label == 'go'"/>
      <A/>
      <ScriptCondition code="x &gt; 100"/>
    </Sequence>)",
                      R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"FAILURE", {"A:start:SUCCESS"}}});
  EXPECT_EQ(run->tree().root_blackboard()->get<int>("x"), 42);
}

TEST(ScriptNodes, PreconditionDecorator) {
  auto run = make_run(R"(<Precondition if="ready" else="SKIPPED"><A/></Precondition>)",
                      R"({"A": {"returns": ["RUNNING", "RUNNING", "SUCCESS"]},
                          "blackboard": [{"tick": 1, "key": "ready", "value": "false"},
                                         {"tick": 2, "key": "ready", "value": "true"},
                                         {"tick": 3, "key": "ready", "value": "false"}]})");
  // Tick 3: the child is RUNNING, so the condition is not evaluated again (BT.CPP 4.x).
  expect_steps(*run, {{"SKIPPED", {}},
                      {"RUNNING", {"A:start:RUNNING"}},
                      {"RUNNING", {"A:run:RUNNING"}},
                      {"SUCCESS", {"A:run:SUCCESS"}},
                      {"SKIPPED", {}}});
  auto failing = make_run(R"(<Precondition if="1 &gt; 2"><A/></Precondition>)",
                          R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*failing, {{"FAILURE", {}}});  // else defaults to FAILURE
}

TEST(ScriptNodes, PreconditionHaltForgetsTheRunningChild) {
  auto run = make_run(R"(<Precondition if="ok"><A/></Precondition>)",
                      R"({"A": {"returns": ["RUNNING"]},
                          "blackboard": [{"tick": 1, "key": "ok", "value": "true"},
                                         {"tick": 2, "key": "ok", "value": "false"}]})");
  expect_steps(*run, {{"RUNNING", {"A:start:RUNNING"}}});
  run->tree().halt();
  expect_steps(*run, {{"FAILURE", {}}});
}

TEST(ScriptNodes, RuntimeErrorNamesNodeAttributeAndScript) {
  auto run = make_run(R"(<Sequence><A _skipIf="missing == 1"/></Sequence>)",
                      R"({"A": {"returns": ["SUCCESS"]}})");
  try {
    run->tick();
    FAIL() << "no error";
  } catch (const bt::ScriptRuntimeError& e) {
    EXPECT_STREQ(e.what(),
                 "node 'Main/Sequence/A' (A), _skipIf=\"missing == 1\": column 1: 'missing' is "
                 "not set");
  }
}

TEST(ScriptLoading, ErrorsNameElementAttributeAndColumn) {
  EXPECT_EQ(load_error("<Sequence>\n<AlwaysSuccess _skipIf=\"a &amp;&amp;\"/></Sequence>"),
            "<text>:2: <AlwaysSuccess>: attribute '_skipIf', column 5: expected an operand, got "
            "the end of the script");
  EXPECT_EQ(load_error(R"(<Script code="x := := 1"/>)"),
            "<text>:1: <Script>: attribute 'code', column 6: expected an operand, got ':='");
  EXPECT_EQ(load_error(R"(<Script code="{key}"/>)"),
            "<text>:1: <Script>: attribute 'code' must be the script itself, not a blackboard "
            "key {key} (scripts are parsed once, when the tree is loaded)");
  EXPECT_EQ(load_error(R"(<Precondition if=""><AlwaysSuccess/></Precondition>)"),
            "<text>:1: <Precondition>: attribute 'if', column 1: empty script");
  EXPECT_EQ(load_error(R"(<Precondition if="true" else="IDLE"><AlwaysSuccess/></Precondition>)"),
            "<text>:1: <Precondition>: port 'else': not a status (SUCCESS, FAILURE, SKIPPED or "
            "RUNNING): 'IDLE'");
  EXPECT_NE(load_error(R"(<AlwaysSuccess _skipif="true"/>)")
                .find("<AlwaysSuccess>: unknown attribute '_skipif' (special attributes: _skipIf,"),
            std::string::npos);
  EXPECT_NE(
      load_error(R"(<AlwaysSuccess _autoremap="true"/>)").find("unknown attribute '_autoremap'"),
      std::string::npos);
}

TEST(ScriptLoading, EnumsRegisteredOnTheFactory) {
  bt::Factory factory;
  factory.register_scripting_enums({{"RED", 1}, {"GREEN", 2}});
  factory.register_scripting_enum("THE_ANSWER", 42);
  EXPECT_NO_THROW(factory.register_scripting_enum("RED", 1));
  EXPECT_THROW(factory.register_scripting_enum("RED", 3), std::invalid_argument);
  EXPECT_THROW(factory.register_scripting_enum("not valid", 3), std::invalid_argument);
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(<Sequence>
      <Script code="color := GREEN; answer := THE_ANSWER"/>
      <Switch2 variable="{color}" case_1="RED" case_2="GREEN">
        <AlwaysFailure/><Script code="picked := 'green'"/><AlwaysFailure/>
      </Switch2>
      <Repeat num_cycles="GREEN"><AlwaysSuccess/></Repeat>
    </Sequence>)"));
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);  // the Repeat yields between cycles
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
  EXPECT_EQ(tree.root_blackboard()->get<std::string>("picked"), "green");
  EXPECT_EQ(tree.root_blackboard()->get<int>("answer"), 42);
}
