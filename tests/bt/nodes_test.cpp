// TryCatch, LoopInt/LoopDouble/LoopString/LoopBool, SkipUnlessUpdated / WaitValueUpdate /
// WasEntryUpdated, UnsetBlackboard: multi-tick scenarios with exact leaf events.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "bt_test_util.hpp"
#include "linecrew/bt/decorators/loop.hpp"
#include "linecrew/bt/script.hpp"

using bt_test::expect_steps;
using bt_test::make_run;
namespace bt = linecrew::bt;

TEST(TryCatch, TryBlockSucceedsWithoutCatch) {
  auto run = make_run("<TryCatch><A/><B/><C/></TryCatch>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["RUNNING", "SUCCESS"]},
                          "C": {"returns": ["SUCCESS"]}})");
  expect_steps(
      *run, {{"RUNNING", {"A:start:SUCCESS", "B:start:RUNNING"}}, {"SUCCESS", {"B:run:SUCCESS"}}});
}

TEST(TryCatch, FailureRunsTheCatchChildThenFails) {
  auto run = make_run("<TryCatch><A/><B/><C/></TryCatch>",
                      R"({"A": {"returns": ["SUCCESS"]}, "B": {"returns": ["FAILURE"]},
                          "C": {"returns": ["RUNNING", "SUCCESS"]}})");
  // The catch child starts in the tick the try block failed in; its result is replaced by
  // FAILURE.
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS", "B:start:FAILURE", "C:start:RUNNING"}},
                      {"FAILURE", {"C:run:SUCCESS"}},
                      {"FAILURE", {"A:start:SUCCESS", "B:start:FAILURE", "C:start:SUCCESS"}}});
}

TEST(TryCatch, CatchOnHaltRunsTheCatchChildOnce) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(
      <TryCatch catch_on_halt="true"><Sleep msec="1000"/><Script code="cleaned := true"/></TryCatch>)"));
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);
  tree.halt();
  EXPECT_EQ(tree.root_blackboard()->get<bool>("cleaned"), true);
  auto plain = factory.create_tree_from_text(bt_test::wrap(R"(
      <TryCatch><Sleep msec="1000"/><Script code="cleaned := true"/></TryCatch>)"));
  plain.tick_once();
  plain.halt();
  EXPECT_FALSE(plain.root_blackboard()->contains("cleaned"));
}

TEST(TryCatch, NeedsTwoChildren) {
  bt::Factory factory;
  EXPECT_THROW(
      factory.create_tree_from_text(bt_test::wrap("<TryCatch><AlwaysSuccess/></TryCatch>")),
      bt::LoadError);
}

TEST(Loop, LiteralQueueRunsTheChildOncePerElement) {
  auto run = make_run(R"(<LoopInt queue="1;2;3" value="{v}"><A/></LoopInt>)",
                      R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"A:start:SUCCESS"}},
                      {"RUNNING", {"A:start:SUCCESS"}},
                      {"SUCCESS", {}},
                      {"RUNNING", {"A:start:SUCCESS"}}});  // a literal queue starts afresh
  EXPECT_EQ(run->tree().root_blackboard()->get<int>("v"), 1);
}

TEST(Loop, ValuesReachTheChildAndFailureStops) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(<Sequence>
      <Script code="sum := 0.0; words := ''"/>
      <LoopDouble queue="0.5;1.5;2" value="{x}"><Script code="sum += x"/></LoopDouble>
      <LoopString queue="a;b" value="{w}"><Script code="words := words .. w"/></LoopString>
      <LoopBool queue="true;false" value="{b}"><ScriptCondition code="b"/></LoopBool>
    </Sequence>)"));
  bt::Status s = bt::Status::Running;
  int ticks = 0;
  while (s == bt::Status::Running && ticks < 20) {
    s = tree.tick_once();
    ++ticks;
  }
  EXPECT_EQ(s, bt::Status::Failure);  // the second LoopBool element fails the condition
  // Ticks 1-3 pop the doubles; 4: empty, first string; 5: second; 6: empty, first bool;
  // 7: the second bool fails.
  EXPECT_EQ(ticks, 7);
  EXPECT_EQ(tree.root_blackboard()->get<double>("sum"), 4.0);
  EXPECT_EQ(tree.root_blackboard()->get<std::string>("words"), "ab");
}

TEST(Loop, BlackboardQueueIsPoppedInPlace) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(
      bt_test::wrap(R"(<LoopInt queue="{q}" if_empty="FAILURE"><AlwaysSuccess/></LoopInt>)"));
  auto queue = std::make_shared<std::deque<int>>(std::deque<int>{7, 8});
  tree.root_blackboard()->set("q", bt::SharedQueue<int>(queue));
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);
  EXPECT_EQ(queue->size(), 1U);
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);
  EXPECT_EQ(tree.tick_once(), bt::Status::Failure);  // empty: if_empty
  EXPECT_TRUE(queue->empty());
  tree.root_blackboard()->set("q", std::string("4;5"));  // text is parsed when the loop starts
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);
}

TEST(Loop, EmptyQueueReturnsIfEmptyWithoutTicking) {
  auto run = make_run(R"(<LoopString queue="" if_empty="SKIPPED"><A/></LoopString>)",
                      R"({"A": {"returns": ["SUCCESS"]}})");
  expect_steps(*run, {{"SKIPPED", {}}});
}

TEST(EntryUpdated, SkipUnlessUpdatedAndWaitValueUpdate) {
  const std::string script = R"({"A": {"returns": ["RUNNING", "SUCCESS"]},
      "blackboard": [{"tick": 1, "key": "x", "value": "1"}, {"tick": 4, "key": "x", "value": "2"}]})";
  auto skip = make_run(R"(<SkipUnlessUpdated entry="{x}"><A/></SkipUnlessUpdated>)", script);
  // A RUNNING child is ticked without looking at the entry.
  expect_steps(*skip, {{"RUNNING", {"A:start:RUNNING"}},
                       {"SUCCESS", {"A:run:SUCCESS"}},
                       {"SKIPPED", {}},
                       {"SUCCESS", {"A:start:SUCCESS"}}});
  auto wait = make_run(R"(<WaitValueUpdate entry="x"><A/></WaitValueUpdate>)", script);
  expect_steps(*wait, {{"RUNNING", {"A:start:RUNNING"}},
                       {"SUCCESS", {"A:run:SUCCESS"}},
                       {"RUNNING", {}},
                       {"SUCCESS", {"A:start:SUCCESS"}}});
}

TEST(EntryUpdated, WasEntryUpdated) {
  auto run = make_run(R"(<WasEntryUpdated entry="{x}"/>)",
                      R"({"blackboard": [{"tick": 2, "key": "x", "value": "1"},
                                         {"tick": 4, "key": "x", "value": "1"}]})");
  expect_steps(*run, {{"FAILURE", {}}, {"SUCCESS", {}}, {"FAILURE", {}}, {"SUCCESS", {}}});
}

TEST(UnsetBlackboardNode, ClearsTheEntry) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(<Sequence>
      <Script code="a := 1; name := 'b'; b := 2"/>
      <UnsetBlackboard key="a"/>
      <UnsetBlackboard key="{name}"/>
      <ScriptCondition code="name == 'b'"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
  EXPECT_FALSE(tree.root_blackboard()->contains("a"));
  EXPECT_FALSE(tree.root_blackboard()->contains("b"));
}

// Found by fuzz_bt_xml: a script error while halting (here the catch child of a TryCatch with
// catch_on_halt) must reach the caller as an exception, not terminate the process.
TEST(TryCatch, ScriptErrorWhileHaltingReachesTheCaller) {
  bt::Factory factory;
  auto tree = factory.create_tree_from_text(bt_test::wrap(R"(
      <TryCatch catch_on_halt="true"><Sleep msec="1000"/><Script code="x := missing"/></TryCatch>)"));
  EXPECT_EQ(tree.tick_once(), bt::Status::Running);
  EXPECT_THROW(tree.halt(), bt::ScriptRuntimeError);
}

namespace {
// 1 + 3 * (1 + 20) = 64 nodes: a Sequence of three Fallbacks of 20 leaves each.
std::string wide_tree_xml() {
  std::string body = "<Sequence>";
  for (int f = 0; f < 3; ++f) {
    body += "<Fallback>";
    for (int leaf = 0; leaf < 20; ++leaf) body += "<AlwaysFailure/>";
    body += "</Fallback>";
  }
  body += "<AlwaysSuccess/></Sequence>";
  return bt_test::wrap(body);
}
// Pairs of pre-order neighbours whose addresses are not close and ascending.
int scattered_neighbours(const bt::Tree& tree) {
  int breaks = 0;
  const auto nodes = tree.nodes();
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const auto prev = reinterpret_cast<std::uintptr_t>(nodes[i - 1].get());
    const auto next = reinterpret_cast<std::uintptr_t>(nodes[i].get());
    if (next <= prev || next - prev > 1024) ++breaks;
  }
  return breaks;
}
}  // namespace

TEST(NodeMemory, FactoryPlacesATreesNodesConsecutivelyInPreOrder) {
  bt::Factory factory;
  // Heap allocations in between (other trees, strings) must not separate a tree's nodes.
  std::vector<bt::Tree> trees;
  for (int i = 0; i < 4; ++i) trees.push_back(factory.create_tree_from_text(wide_tree_xml()));
  for (bt::Tree& tree : trees) {
    ASSERT_EQ(tree.nodes().size(), 65U);
    // Only a new arena chunk may start elsewhere.
    EXPECT_LE(scattered_neighbours(tree), 1);
    EXPECT_EQ(tree.tick_once(), bt::Status::Failure);
  }
  // Move assignment destroys the old nodes before the memory that holds them.
  trees[0] = std::move(trees[1]);
  EXPECT_EQ(trees[0].tick_once(), bt::Status::Failure);
  trees[2] = bt::Tree{};
  EXPECT_EQ(trees[2].root(), nullptr);
}

TEST(NodeMemory, AControlsChildListFollowsTheNode) {
  bt::Factory factory;
  // Small enough for the first arena chunk.
  bt::Tree tree = factory.create_tree_from_text(
      bt_test::wrap("<Sequence><AlwaysSuccess/><Fallback><AlwaysFailure/><AlwaysSuccess/></"
                    "Fallback></Sequence>"));
  int lists = 0;
  for (const auto& node : tree.nodes()) {
    const auto kids = node->children();
    if (node->kind() != bt::NodeKind::Control || kids.empty()) continue;
    const auto at = reinterpret_cast<std::uintptr_t>(node.get());
    const auto list = reinterpret_cast<std::uintptr_t>(kids.data());
    // After the node, before its first child.
    EXPECT_GT(list, at);
    EXPECT_LT(list, reinterpret_cast<std::uintptr_t>(kids.front()));
    ++lists;
  }
  EXPECT_EQ(lists, 2);
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
}

namespace {
struct PlainAction : bt::TreeNode {
  using TreeNode::TreeNode;
  bt::NodeKind kind() const override { return bt::NodeKind::Action; }
  bt::Status tick() override { return bt::Status::Success; }
};
struct alignas(64) OverAlignedAction : PlainAction {
  using PlainAction::PlainAction;
};
}  // namespace

TEST(NodeMemory, NodesBuiltInCodeAndOverAlignedNodesUseTheHeap) {
  // An over-aligned node type built by a factory keeps its alignment (global heap).
  bt::Factory factory;
  factory.register_node<OverAlignedAction>("Aligned");
  bt::Tree built = factory.create_tree_from_text(
      bt_test::wrap("<Sequence><AlwaysSuccess/><Aligned/><Aligned/></Sequence>"));
  for (const auto& node : built.nodes()) {
    if (node->type_id() == "Aligned") {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(node.get()) % 64, 0U);
    }
  }
  EXPECT_EQ(built.tick_once(), bt::Status::Success);
  // A tree assembled from nodes made in code.
  bt::NodeConfig config;
  config.name = "aligned";
  auto aligned = std::make_unique<OverAlignedAction>(config);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(aligned.get()) % 64, 0U);
  std::vector<std::unique_ptr<bt::TreeNode>> nodes;
  nodes.push_back(std::move(aligned));
  bt::Tree tree("Main", std::move(nodes), {bt::Blackboard::create()});
  EXPECT_EQ(tree.tick_once(), bt::Status::Success);
  // The nothrow and placement forms of new still work for node types.
  std::unique_ptr<bt::TreeNode> nothrow(new (std::nothrow) PlainAction(config));
  ASSERT_NE(nothrow, nullptr);
  EXPECT_EQ(nothrow->execute_tick(), bt::Status::Success);
  alignas(PlainAction) std::byte place[sizeof(PlainAction)];
  auto* placed = new (place) PlainAction(config);
  EXPECT_EQ(placed->execute_tick(), bt::Status::Success);
  placed->~PlainAction();
}

TEST(BlackboardMemory, EntriesOfOneScopeAreStoredSideBySideAndOutliveIt) {
  auto board = bt::Blackboard::create();
  std::vector<std::shared_ptr<bt::Blackboard::Entry>> entries;
  for (int i = 0; i < 32; ++i) {
    const char key[] = {'k', static_cast<char>('A' + i), '\0'};
    entries.push_back(board->get_or_create_entry(key));
  }
  int adjacent = 0;
  for (std::size_t i = 1; i < entries.size(); ++i) {
    const auto prev = reinterpret_cast<std::uintptr_t>(entries[i - 1].get());
    const auto next = reinterpret_cast<std::uintptr_t>(entries[i].get());
    if (next == prev + sizeof(bt::Blackboard::Entry)) ++adjacent;
  }
  // Only a new block of the store may start elsewhere.
  EXPECT_GE(adjacent, 28);
  const std::string text(100, 'x');  // a heap-held value
  board->set("kD", text);            // entries[3]
  auto child = bt::Blackboard::create(board);
  child->add_remap("alias", "kD");
  auto alias = child->find_entry("alias");
  EXPECT_EQ(alias.get(), entries[3].get());
  // Entries handed out keep their values when every scope is gone.
  board.reset();
  child.reset();
  EXPECT_EQ(bt::detail::read_any<std::string>(alias->value), text);
  entries.clear();
  EXPECT_EQ(bt::detail::read_any<std::string>(alias->value), text);
}
