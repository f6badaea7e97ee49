#pragma once
/// \file Inverter decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// SUCCESS <-> FAILURE; RUNNING and SKIPPED pass through.
class Inverter final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
