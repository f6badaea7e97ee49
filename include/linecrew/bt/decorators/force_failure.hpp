#pragma once
/// \file ForceFailure decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// A finished child gives FAILURE; RUNNING and SKIPPED pass through.
class ForceFailure final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
