#pragma once
/// \file Fallback and AsyncFallback control nodes.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; SUCCESS halts all and succeeds, RUNNING resumes at that child next
/// tick, all FAILURE fails.
class Fallback : public ControlNode {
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

/// A Fallback that gives control back (RUNNING) after every child that failed synchronously
/// (BT.CPP 4.x).
class AsyncFallback final : public Fallback {
 public:
  using Fallback::Fallback;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
