#pragma once
/// \file KeepRunningUntilFailure decorator.

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Child SUCCESS gives RUNNING (child reset), FAILURE gives FAILURE.
class KeepRunningUntilFailure final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override;
};

}  // namespace linecrew::bt
