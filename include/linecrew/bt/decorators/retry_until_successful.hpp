#pragma once
/// \file RetryUntilSuccessful decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Re-ticks a failing child up to num_attempts times (-1: forever); child SUCCESS succeeds.
class RetryUntilSuccessful final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: num_attempts (int, required).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  int tries_ = 0;
};

}  // namespace linecrew::bt
