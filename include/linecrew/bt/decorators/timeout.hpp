#pragma once
/// \file Timeout decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// FAILURE (child halted) when the child is still RUNNING msec after it started, on injected time.
class Timeout final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: msec (double, required, >= 0).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  bool started_ = false;
  double deadline_ = 0.0;
};

}  // namespace linecrew::bt
