#pragma once
/// \file ForceSuccess decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// A finished child gives SUCCESS; RUNNING and SKIPPED pass through.
class ForceSuccess final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
