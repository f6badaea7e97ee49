// libFuzzer target: the behavior-tree XML loader, then a few ticks of whatever loaded.
// Any input must neither crash nor hang: load errors and runtime logic errors are fine.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <string_view>

#include "linecrew/bt/actions/stateful_action_node.hpp"
#include "linecrew/bt/factory.hpp"

namespace {
// Unregistered leaves: an action cycling RUNNING, SUCCESS, FAILURE by its uid.
class FuzzLeaf final : public linecrew::bt::StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

 protected:
  linecrew::bt::Status on_start() override { return next(); }
  linecrew::bt::Status on_running() override { return next(); }
  void on_halted() override {}

 private:
  linecrew::bt::Status next() {
    static constexpr linecrew::bt::Status kCycle[] = {linecrew::bt::Status::Running,
                                                      linecrew::bt::Status::Success,
                                                      linecrew::bt::Status::Failure};
    return kCycle[(uid() + n_++) % 3];
  }
  std::uint32_t n_ = 0;
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  linecrew::bt::Factory factory;
  factory.set_unregistered_leaf_builder(
      [](const linecrew::bt::NodeConfig& config) { return std::make_unique<FuzzLeaf>(config); });
  try {
    linecrew::bt::Tree tree = factory.create_tree_from_text(text, nullptr, "fuzz.xml");
    for (int i = 0; i < 8; ++i) {
      tree.clock().advance(0.25);
      tree.tick_once();
    }
    tree.halt();
  } catch (const std::exception&) {
    // load errors and logic errors (e.g. Parallel thresholds) are expected outcomes
  }
  return 0;
}
