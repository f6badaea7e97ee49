#pragma once
/// \file ForceRunning decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Always RUNNING (the paper's decorator); a finished child is reset and re-ticked next tick.
class ForceRunning final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
