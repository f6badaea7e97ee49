#pragma once
/// \file RunOnce decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Ticks the child until it finishes once; afterwards SKIPPED (then_skip) or the cached status.
class RunOnce final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: then_skip (bool, default true).
  static PortsList provided_ports();

 protected:
  Status tick() override;

 private:
  bool done_ = false;
  Status result_ = Status::Idle;
};

}  // namespace linecrew::bt
