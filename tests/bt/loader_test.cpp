// XML loader, factory, builder, ports, blackboard and SubTree tests.
#include <gtest/gtest.h>

#include <string>

#include "bt_test_util.hpp"
#include "linecrew/bt/bt.hpp"

namespace bt = linecrew::bt;
using bt::Status;

namespace {
std::string load_error(const std::string& xml, bt::Factory factory = bt::Factory{}) {
  try {
    factory.create_tree_from_text(xml, nullptr, "t.xml");
  } catch (const bt::LoadError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(XmlLoader, UnknownTypeNamesElementAndLine) {
  EXPECT_EQ(load_error("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n"
                       "<Bogus/>\n</Sequence></BehaviorTree></root>"),
            "t.xml:4: <Bogus>: unknown node type 'Bogus'");
}

TEST(XmlLoader, MissingRequiredPort) {
  EXPECT_EQ(load_error("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Repeat>"
                       "<AlwaysSuccess/></Repeat></BehaviorTree></root>"),
            "t.xml:2: <Repeat>: missing required port 'num_cycles'");
}

TEST(XmlLoader, WrongChildCounts) {
  EXPECT_EQ(load_error(bt_test::wrap("<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>")),
            "t.xml:1: <Inverter>: 'Inverter' needs exactly 1 child, got 2");
  EXPECT_EQ(load_error(bt_test::wrap("<IfThenElse><AlwaysSuccess/></IfThenElse>")),
            "t.xml:1: <IfThenElse>: 'IfThenElse' needs 2 to 3 children, got 1");
  EXPECT_EQ(load_error(bt_test::wrap("<Sequence/>")),
            "t.xml:1: <Sequence>: 'Sequence' needs at least 1 child, got 0");
  EXPECT_EQ(load_error(bt_test::wrap("<AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess>")),
            "t.xml:1: <AlwaysSuccess>: 'AlwaysSuccess' needs no children, got 1");
}

TEST(XmlLoader, SubtreeCycleIsAnError) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="A">
<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
<BehaviorTree ID="B"><Sequence>
  <SubTree ID="A"/>
</Sequence></BehaviorTree></root>)";
  EXPECT_EQ(load_error(xml), "t.xml:4: <SubTree>: subtree cycle: A -> B -> A");
}

TEST(XmlLoader, BadPortValuesAndUnknownPorts) {
  EXPECT_EQ(load_error(bt_test::wrap(R"(<Repeat num_cycles="x"><AlwaysSuccess/></Repeat>)")),
            "t.xml:1: <Repeat>: port 'num_cycles': not an integer: 'x'");
  EXPECT_EQ(
      load_error(bt_test::wrap(R"(<Repeat num_cycles="1" cycles="2"><AlwaysSuccess/></Repeat>)")),
      "t.xml:1: <Repeat>: unknown port 'cycles' for node type 'Repeat' (ports: num_cycles)");
  EXPECT_NE(load_error(bt_test::wrap(R"(<AlwaysSuccess _skipIf="x +"/>)"))
                .find("<AlwaysSuccess>: attribute '_skipIf', column 4: expected an operand"),
            std::string::npos);
}

TEST(XmlLoader, MalformedDocuments) {
  EXPECT_EQ(load_error("<root><BehaviorTree ID=\"M\">\n<Sequence></BehaviorTree></root>")
                .rfind("t.xml:2: malformed XML", 0),
            0U);
  EXPECT_EQ(load_error("<notroot/>"),
            "t.xml:1: <notroot>: the document element must be <root BTCPP_format=\"4\">");
  EXPECT_EQ(load_error("<root BTCPP_format=\"2\"/>"),
            "t.xml:1: <root>: BTCPP_format=\"2\" is not supported (only 4)");
  EXPECT_EQ(load_error("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><SubTree ID=\"Nope\"/>"
                       "</BehaviorTree></root>"),
            "t.xml:1: <SubTree>: unknown subtree ID 'Nope'");
}

TEST(XmlLoader, GenericSpellingTreeNodesModelAndMainTree) {
  bt::Factory factory;
  int ticks = 0;
  factory.register_sync_action("Count", [&ticks](bt::TreeNode&) {
    ++ticks;
    return Status::Success;
  });
  factory.register_condition("Yes", [](bt::TreeNode&) { return Status::Success; });
  auto tree = factory.create_tree_from_text(R"(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Other"><AlwaysFailure/></BehaviorTree>
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Condition ID="Yes" name="check"/>
      <Action ID="Count"/>
      <Count/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel><Action ID="Count"/><Condition ID="Yes"/></TreeNodesModel>
</root>)");
  EXPECT_EQ(tree.tick_once(), Status::Success);
  EXPECT_EQ(ticks, 2);
  EXPECT_EQ(tree.root()->path(), "Main/seq");
  EXPECT_NE(tree.find("Main/seq/check"), nullptr);
  EXPECT_NE(tree.find("Main/seq/Count#1"), nullptr);
  EXPECT_EQ(tree.find("Main/seq/check")->kind(), bt::NodeKind::Condition);
}

namespace {
struct Agent {
  int goto_calls = 0;
  int halted = 0;
};

class GoTo final : public bt::StatefulActionNode {
 public:
  GoTo(const bt::NodeConfig& config, Agent& agent) : StatefulActionNode(config), agent_(agent) {}
  static bt::PortsList provided_ports() {
    return {bt::input_port<double>("speed").with_default("2.5"), bt::input_port<int>("steps"),
            bt::output_port<int>("done")};
  }

 protected:
  Status on_start() override {
    ++agent_.goto_calls;
    left_ = *get_input<int>("steps");
    return on_running();
  }
  Status on_running() override {
    if (--left_ > 0) return Status::Running;
    set_output("done", 42);
    return Status::Success;
  }
  void on_halted() override { ++agent_.halted; }

 private:
  Agent& agent_;
  int left_ = 0;
};

class Speed final : public bt::ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  static bt::PortsList provided_ports() { return {bt::input_port<double>("min")}; }

 protected:
  Status tick() override {
    return get_input<double>("min").value_or(0) > 1.0 ? Status::Success : Status::Failure;
  }
};
}  // namespace

TEST(Factory, BuilderCallableWithUserContextAndOutputs) {
  Agent agent;
  bt::Factory factory;
  factory.register_builder(
      "GoTo", [&agent](const bt::NodeConfig& cfg) { return std::make_unique<GoTo>(cfg, agent); },
      GoTo::provided_ports());
  factory.register_node<Speed>("Speed");
  EXPECT_EQ(factory.manifest("Speed")->kind, bt::NodeKind::Condition);
  auto tree = bt::TreeBuilder("Main")
                  .open("Sequence")
                  .leaf("Speed", {{"min", "{v}"}})
                  .leaf("GoTo", {{"name", "go"}, {"steps", "{n}"}, {"done", "{result}"}})
                  .close()
                  .build(factory);
  tree.root_blackboard()->set("v", 3.0);
  tree.root_blackboard()->set("n", std::string("2"));  // strings convert on read
  EXPECT_EQ(tree.tick_once(), Status::Running);
  EXPECT_EQ(agent.goto_calls, 1);
  EXPECT_EQ(tree.tick_once(), Status::Success);
  EXPECT_EQ(tree.root_blackboard()->get<int>("result"), 42);
  EXPECT_EQ(tree.find("Main/Sequence/go")->get_input<double>("speed"), 2.5);
  tree.root_blackboard()->set("n", 5);
  EXPECT_EQ(tree.tick_once(), Status::Running);
  tree.halt();
  EXPECT_EQ(agent.halted, 1);
}

TEST(Factory, OutputPortLiteralIsALoadError) {
  bt::Factory factory;
  Agent agent;
  factory.register_builder(
      "GoTo", [&agent](const bt::NodeConfig& c) { return std::make_unique<GoTo>(c, agent); },
      GoTo::provided_ports());
  EXPECT_NE(load_error(bt_test::wrap(R"(<GoTo steps="1" done="5"/>)"), factory)
                .find("output port 'done' needs a blackboard key"),
            std::string::npos);
}

namespace {
struct Point {
  int x = 0;
  int y = 0;
};
}  // namespace

template <>
struct linecrew::bt::Convert<Point> {
  static Point from_string(std::string_view text) {
    const auto comma = text.find(',');
    if (comma == std::string_view::npos) throw std::invalid_argument("expected x,y");
    return Point{Convert<int>::from_string(text.substr(0, comma)),
                 Convert<int>::from_string(text.substr(comma + 1))};
  }
};

TEST(Ports, UserTypeConversionHook) {
  bt::Factory factory;
  int seen = 0;
  factory.register_sync_action("Target",
                               [&seen](bt::TreeNode& n) {
                                 const auto p = n.get_input<Point>("at");
                                 seen = p ? p->x * 10 + p->y : -1;
                                 return Status::Success;
                               },
                               {bt::input_port<Point>("at")});
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(<Target at="3,4"/>)"));
  tree.tick_once();
  EXPECT_EQ(seen, 34);
  EXPECT_NE(load_error(bt_test::wrap(R"(<Target at="3"/>)"), factory).find("expected x,y"),
            std::string::npos);
}

TEST(SubTree, RemappingLiteralsAndAutoremap) {
  bt::Factory factory;
  factory.register_sync_action(
      "Copy",
      [](bt::TreeNode& n) {
        n.set_output("out", n.get_input<std::string>("in").value_or("?"));
        return Status::Success;
      },
      {bt::input_port<std::string>("in"), bt::output_port<std::string>("out")});
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence>
    <SubTree ID="Sub" name="first" in="{src}" out="{dst}"/>
    <SubTree ID="Sub" name="literal" in="hello" out="{dst2}"/>
    <SubTree ID="Auto" _autoremap="true"/>
    <SubTree ID="Sub" name="eq" in="{=}" out="{=}"/>
  </Sequence></BehaviorTree>
  <BehaviorTree ID="Sub"><Copy in="{in}" out="{out}"/></BehaviorTree>
  <BehaviorTree ID="Auto"><Copy in="{src}" out="{auto_out}"/></BehaviorTree>
</root>)");
  auto bb = tree.root_blackboard();
  bb->set("src", std::string("world"));
  bb->set("in", std::string("same"));
  EXPECT_EQ(tree.tick_once(), Status::Success);
  EXPECT_EQ(bb->get<std::string>("dst"), "world");
  EXPECT_EQ(bb->get<std::string>("dst2"), "hello");
  EXPECT_EQ(bb->get<std::string>("auto_out"), "world");
  EXPECT_EQ(bb->get<std::string>("out"), "same");
  EXPECT_FALSE(bb->contains("dst_internal"));
  EXPECT_NE(tree.find("Main/Sequence/first/Copy"), nullptr);
  EXPECT_EQ(tree.find("Main/Sequence/first")->kind(), bt::NodeKind::SubTree);
}

TEST(SubTree, WithoutRemapKeysArePrivate) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Sub"/></BehaviorTree>
  <BehaviorTree ID="Sub"><SetBlackboard value="1" output_key="x"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tick_once(), Status::Success);
  EXPECT_FALSE(tree.root_blackboard()->contains("x"));
}

TEST(Blackboard, RootPrefixAndConversions) {
  auto root = bt::Blackboard::create();
  auto child = bt::Blackboard::create(root);
  child->set("@g", 7);
  EXPECT_EQ(root->get<int>("g"), 7);
  EXPECT_EQ(root->get<std::string>("g"), "7");
  EXPECT_EQ(root->get<double>("g"), 7.0);
  root->set("s", "true");
  EXPECT_EQ(root->get<bool>("s"), true);
  EXPECT_EQ(root->get<int>("s"), std::nullopt);
  EXPECT_FALSE(child->contains("s"));
  child->set_auto_remap(true);
  EXPECT_TRUE(child->contains("s"));
}

TEST(Builder, UnbalancedIsALogicError) {
  EXPECT_THROW(bt::TreeBuilder().open("Sequence").spec(), std::logic_error);
  EXPECT_THROW(bt::TreeBuilder().close(), std::logic_error);
  EXPECT_THROW(bt::TreeBuilder().leaf("A").leaf("B"), std::logic_error);
}

TEST(Observer, RecordsStatusChangesWithPathsAndTicks) {
  bt::Factory factory;
  auto tree = bt::TreeBuilder("T").open("Sequence").leaf("AlwaysSuccess").close().build(factory);
  bt::RecordingObserver rec;
  tree.set_observer(&rec);
  tree.tick_once();
  EXPECT_EQ(rec.lines(),
            (std::vector<std::string>{
                "1 T/Sequence IDLE->RUNNING", "1 T/Sequence/AlwaysSuccess IDLE->SUCCESS",
                "1 T/Sequence/AlwaysSuccess SUCCESS->IDLE", "1 T/Sequence RUNNING->SUCCESS",
                "1 T/Sequence SUCCESS->IDLE",  // a finished root is reset
            }));
  std::ostringstream out;
  bt::JsonLinesObserver json(out);
  tree.set_observer(&json);
  tree.tick_once();
  EXPECT_EQ(
      out.str().substr(0, out.str().find('\n')),
      R"({"tick":2,"uid":0,"path":"T/Sequence","name":"Sequence","from":"IDLE","to":"RUNNING"})");
  tree.set_observer(nullptr);
  tree.tick_once();
  EXPECT_EQ(rec.events().size(), 5U);
  EXPECT_EQ(tree.root_status(), Status::Success);  // what the last tick returned
  EXPECT_EQ(tree.root()->status(), Status::Idle);
}

TEST(Halt, TopDownOnlyRunningNodesGetCallbacks) {
  auto run = bt_test::make_run("<Parallel><Sequence><A/><B/></Sequence><C/><D/></Parallel>",
                               R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING"]},
          "C": {"returns": ["SUCCESS"]}, "D": {"returns": ["RUNNING"]}})");
  bt_test::expect_steps(
      *run,
      {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING", "C:start:SUCCESS", "D:start:RUNNING"}}});
  bt::RecordingObserver rec;
  run->tree().set_observer(&rec);
  run->tree().halt();
  EXPECT_EQ(rec.lines(), (std::vector<std::string>{
                             "1 Main/Parallel/Sequence/A SUCCESS->IDLE",
                             "1 Main/Parallel/Sequence/B RUNNING->IDLE",
                             "1 Main/Parallel/Sequence RUNNING->IDLE",
                             "1 Main/Parallel/C SUCCESS->IDLE",
                             "1 Main/Parallel/D RUNNING->IDLE",
                             "1 Main/Parallel RUNNING->IDLE",
                         }));
}

TEST(DryRun, ScriptErrors) {
  EXPECT_THROW(bt::DryRunScript::parse(R"({"A": {"returns": []}})"), bt::ScriptError);
  EXPECT_THROW(bt::DryRunScript::parse(R"({"A": {"kind": "condition", "returns": ["RUNNING"]}})"),
               bt::ScriptError);
  EXPECT_THROW(bt::DryRunScript::parse("[1]"), bt::ScriptError);
  bt::DryRun run(bt::Factory{}, bt::DryRunScript::parse("{}"));
  EXPECT_THROW(run.load_text(bt_test::wrap("<Unknown/>")), bt::LoadError);
}
