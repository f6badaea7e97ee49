#pragma once
/// \file Condition leaf base.

#include "linecrew/bt/node.hpp"

namespace linecrew::bt {

/// A condition: tick() returns SUCCESS or FAILURE; never RUNNING, never halted.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeKind kind() const override { return NodeKind::Condition; }
};

}  // namespace linecrew::bt
