#pragma once
/// \file Sequence and AsyncSequence control nodes.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; FAILURE halts all and fails, RUNNING resumes at that child next tick,
/// all SUCCESS succeeds (docs/bt.md).
class Sequence : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  /// The rule; `Yield` (the Async variant) returns RUNNING after a child that finished in the
  /// tick it started in, when more children follow.
  template <bool Yield>
  Status run();
  Status tick() override;
  void halt() override;

 private:
  std::size_t index_ = 0;
  bool all_skipped_ = true;
};

/// A Sequence that gives control back (RUNNING) after every child that succeeded
/// synchronously, so that a reactive parent can interrupt it between children (BT.CPP 4.x).
class AsyncSequence final : public Sequence {
 public:
  using Sequence::Sequence;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
