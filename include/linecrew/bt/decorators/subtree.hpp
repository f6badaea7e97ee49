#pragma once
/// \file SubTree node: the root of another BehaviorTree with its own blackboard scope.

#include <string>

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// Ticks the subtree's root and returns its status; a finished subtree is reset.
/// Its blackboard() is the subtree's scope (remapped / auto-remapped to the parent's).
class SubTreeNode final : public DecoratorNode {
 public:
  SubTreeNode(NodeConfig config, std::string tree_id)
      : DecoratorNode(std::move(config)), tree_id_(std::move(tree_id)) {}
  NodeKind kind() const override { return NodeKind::SubTree; }
  /// The ID of the BehaviorTree it instantiates.
  const std::string& tree_id() const noexcept { return tree_id_; }

 protected:
  Status tick() override;

 private:
  std::string tree_id_;
};

}  // namespace linecrew::bt
