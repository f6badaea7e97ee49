#pragma once
/// \file Base class of decorators (exactly one child).

#include <span>

#include "linecrew/bt/node.hpp"

namespace linecrew::bt {

/// A node with exactly one child (owned by the Tree).
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeKind kind() const override { return NodeKind::Decorator; }
  std::span<TreeNode* const> children() const override {
    return child_ != nullptr ? std::span<TreeNode* const>(&child_, 1)
                             : std::span<TreeNode* const>();
  }
  /// Sets the child (done by the factory; the Tree owns it).
  void set_child(TreeNode* child) noexcept { child_ = child; }
  TreeNode* child() const noexcept { return child_; }

 protected:
  /// Halts (RUNNING) or resets (finished) the child.
  void halt() override { reset_child(); }
  /// halt_node() on the child.
  void reset_child() { child_->halt_node(); }  // may run `_onHalted` scripts: not noexcept

  TreeNode* child_ = nullptr;
};

}  // namespace linecrew::bt
