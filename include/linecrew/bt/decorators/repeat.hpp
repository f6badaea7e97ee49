#pragma once
/// \file Repeat decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Repeats a succeeding child num_cycles times (-1: forever); child FAILURE fails.
class Repeat final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: num_cycles (int, required).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  int count_ = 0;
};

}  // namespace linecrew::bt
