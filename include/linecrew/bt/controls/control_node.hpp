#pragma once
/// \file Base class of control nodes (one or more children).

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "linecrew/bt/node.hpp"

namespace linecrew::bt {

/// A node with an ordered list of children (owned by the Tree).
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeKind kind() const override { return NodeKind::Control; }
  std::span<TreeNode* const> children() const override { return children_; }
  /// Appends a child (done by the factory; the Tree owns it).
  void add_child(TreeNode* child) { children_.push_back(child); }
  /// Room for n children, so adding them does not reallocate (done by the factory).
  void reserve_children(std::size_t n) { children_.reserve(n); }
  std::size_t children_count() const noexcept { return children_.size(); }

  /// halt_node() on children[first..last] (last clamped to the last child), skipping child
  /// `except`: the one loop behind every partial halt (public for the
  /// reactive controls' shared tick, which works on a span).
  static void halt_range(std::span<TreeNode* const> children, std::size_t first, std::size_t last,
                         std::size_t except = kNoChild) {
    if (children.empty()) return;
    const std::size_t end = std::min(last, children.size() - 1) + 1;
    for (std::size_t i = first; i < end; ++i) {
      if (i != except) children[i]->halt_node();
    }
  }
  /// No child: the default `except` of halt_range.
  static constexpr std::size_t kNoChild = static_cast<std::size_t>(-1);

 protected:
  /// Halts (RUNNING) or resets (finished) every child, first to last.
  void halt() override { reset_children(); }
  /// halt_node() on every child, first to last.
  /// (Not noexcept: a halt may run scripts, e.g. `_onHalted` or a TryCatch catch child.)
  void reset_children() {
    for (TreeNode* child : children_) child->halt_node();
  }
  /// halt_node() on children 0..last (clamped to the last child): for a control that knows
  /// the later ones have not been ticked since they were last halted (they are IDLE, and
  /// halting them again would change nothing, but would read every one of them).
  void reset_children_to(std::size_t last) { halt_range(children_, 0, last); }
  /// halt_node() on child i.
  void halt_child(std::size_t i) { children_[i]->halt_node(); }
  /// halt_node() on children first..end.
  void halt_children_from(std::size_t first) { halt_range(children_, first, kNoChild); }

  /// In the tree's node memory, next to this node when the Factory builds it.
  std::vector<TreeNode*, detail::NodeAllocator<TreeNode*>> children_;
};

}  // namespace linecrew::bt
