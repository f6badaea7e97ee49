#pragma once
/// \file Fallback and AsyncFallback control nodes.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; SUCCESS halts all and succeeds, RUNNING resumes at that child next
/// tick, all FAILURE fails.
class Fallback : public ControlNode {
 public:
  explicit Fallback(NodeConfig config) : Fallback(std::move(config), false) {}

 protected:
  /// `yield_between_children`: return RUNNING after a child that failed in the tick it started
  /// in, when more children follow (AsyncFallback).
  Fallback(NodeConfig config, bool yield_between_children)
      : ControlNode(std::move(config)), yield_(yield_between_children) {}
  Status tick() override;
  void halt() override;

 private:
  std::size_t index_ = 0;
  bool all_skipped_ = true;
  bool yield_ = false;
};

/// A Fallback that gives control back (RUNNING) after every child that failed synchronously
/// (BT.CPP 4.x).
class AsyncFallback final : public Fallback {
 public:
  explicit AsyncFallback(NodeConfig config) : Fallback(std::move(config), true) {}
};

}  // namespace linecrew::bt
