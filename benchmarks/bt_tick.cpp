// Google Benchmark: ns per node per tick of the behavior-tree engine (no observer attached).
#include <benchmark/benchmark.h>

#include <string>

#include "linecrew/bt/actions/action_node.hpp"
#include "linecrew/bt/actions/stateful_action_node.hpp"
#include "linecrew/bt/builder.hpp"
#include "linecrew/bt/factory.hpp"

namespace bt = linecrew::bt;

namespace {
class Ok final : public bt::SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  bt::Status on_tick() override { return bt::Status::Success; }
};

class Busy final : public bt::StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

 protected:
  bt::Status on_start() override { return bt::Status::Running; }
  bt::Status on_running() override { return bt::Status::Running; }
  void on_halted() override {}
};

bt::Factory make_factory() {
  bt::Factory f;
  f.register_node<Ok>("Ok");
  f.register_node<Busy>("Busy");
  return f;
}

std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"B\">" + body + "</BehaviorTree></root>";
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// 100 nested Sequences (built in code, as in the first release of this benchmark).
bt::TreeSpec nested(int depth, const std::string& leaf) {
  bt::TreeBuilder b("B");
  for (int i = 0; i < depth; ++i) b.open("Sequence");
  b.leaf(leaf);
  for (int i = 0; i < depth; ++i) b.close();
  return b.spec();
}

void run(benchmark::State& state, bt::Tree tree, bt::Status expected) {
  const auto nodes = static_cast<double>(tree.nodes().size());
  if (tree.tick_once() != expected) state.SkipWithError("unexpected root status");
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.tick_once());
  }
  state.counters["nodes"] = nodes;
  state.counters["ns_per_node_tick"] =
      benchmark::Counter(nodes * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

bt::Tree from_xml(const std::string& xml) {
  return make_factory().create_tree_from_text(wrap(xml));
}
bt::Tree from_spec(const bt::TreeSpec& spec) {
  return make_factory().create_tree(spec);
}

void BM_Sequence1000Success(benchmark::State& state) {
  run(state, from_xml("<Sequence>" + repeat("<Ok/>", 1000) + "</Sequence>"), bt::Status::Success);
}
void BM_Nested100Success(benchmark::State& state) {
  run(state, from_spec(nested(100, "Ok")), bt::Status::Success);
}
void BM_Nested100Running(benchmark::State& state) {
  run(state, from_spec(nested(100, "Busy")), bt::Status::Running);
}
void BM_ReactiveSequence999PlusRunning(benchmark::State& state) {
  run(state, from_xml("<ReactiveSequence>" + repeat("<Ok/>", 999) + "<Busy/></ReactiveSequence>"),
      bt::Status::Running);
}
void BM_Parallel1000Success(benchmark::State& state) {
  run(state, from_xml("<Parallel>" + repeat("<Ok/>", 1000) + "</Parallel>"), bt::Status::Success);
}

// The cost of scripts: every action carries a pre-condition that is false (so it is ticked);
// compare with BM_Sequence1000Success (no script) and BM_Sequence1000ScriptCondition (one
// script evaluation per node, no pre-condition).
bt::Tree with_x(bt::Tree tree) {
  tree.root_blackboard()->set("x", 1);
  return tree;
}
void BM_Sequence1000SkipIfFalse(benchmark::State& state) {
  run(state,
      with_x(from_xml("<Sequence>" + repeat(R"(<Ok _skipIf="x &gt; 3"/>)", 1000) + "</Sequence>")),
      bt::Status::Success);
}
void BM_Sequence1000ScriptCondition(benchmark::State& state) {
  run(state,
      with_x(from_xml("<Sequence>" + repeat(R"(<ScriptCondition code="x &lt;= 3"/>)", 1000) +
                      "</Sequence>")),
      bt::Status::Success);
}
}  // namespace

BENCHMARK(BM_Sequence1000Success);
BENCHMARK(BM_Nested100Success);
BENCHMARK(BM_Nested100Running);
BENCHMARK(BM_ReactiveSequence999PlusRunning);
BENCHMARK(BM_Parallel1000Success);
BENCHMARK(BM_Sequence1000SkipIfFalse);
BENCHMARK(BM_Sequence1000ScriptCondition);
BENCHMARK_MAIN();
