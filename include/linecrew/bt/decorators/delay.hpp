#pragma once
/// \file Delay decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// RUNNING for delay_msec of injected time, then ticks the child and returns its status.
class Delay final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: delay_msec (double, required, >= 0).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  bool started_ = false;
  double due_ = 0.0;
};

}  // namespace linecrew::bt
