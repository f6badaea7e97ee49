#pragma once
/// \file Sequence and AsyncSequence control nodes.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; FAILURE halts all and fails, RUNNING resumes at that child next tick,
/// all SUCCESS succeeds (docs/bt.md).
class Sequence : public ControlNode {
 public:
  explicit Sequence(NodeConfig config) : Sequence(std::move(config), false) {}

 protected:
  /// `yield_between_children`: return RUNNING after a child that succeeded in the tick it
  /// started in, when more children follow (AsyncSequence).
  Sequence(NodeConfig config, bool yield_between_children)
      : ControlNode(std::move(config)), yield_(yield_between_children) {}
  Status tick() override;
  void halt() override;

 private:
  std::size_t index_ = 0;
  bool all_skipped_ = true;
  bool yield_ = false;
};

/// A Sequence that gives control back (RUNNING) after every child that succeeded
/// synchronously, so that a reactive parent can interrupt it between children (BT.CPP 4.x).
class AsyncSequence final : public Sequence {
 public:
  explicit AsyncSequence(NodeConfig config) : Sequence(std::move(config), true) {}
};

}  // namespace linecrew::bt
