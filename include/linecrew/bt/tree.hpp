#pragma once
/// \file Tree: an instantiated behavior tree (owns nodes, blackboards, clock, observer hook).

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/clock.hpp"
#include "linecrew/bt/node.hpp"
#include "linecrew/bt/status.hpp"

namespace linecrew::bt {

class Observer;
namespace detail {
class NodeArena;
}

/// A ready-to-tick tree. Movable, not copyable. Single-threaded; deterministic.
class Tree {
 public:
  Tree();
  /// Assembles a tree (used by Factory): nodes in pre-order, nodes[0] is the root.
  Tree(std::string id, std::vector<std::unique_ptr<TreeNode>> nodes,
       std::vector<Blackboard::Ptr> blackboards);
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  /// One root tick (increments tick_count() first). Returns the root's status. A root that
  /// finished (SUCCESS/FAILURE) is then reset to IDLE, as BT.CPP's tickRoot does, so the next
  /// tick starts it afresh (observers see the root's X->IDLE change).
  Status tick_once();
  /// Ticks until the root is not RUNNING or max_ticks were done.
  Status tick_while_running(std::uint64_t max_ticks = 1000);
  /// Halts the whole tree (top-down) and resets it to IDLE.
  void halt();

  /// What the last tick_once() returned (IDLE before the first tick and after halt()). The
  /// root node itself is IDLE again once it finished.
  Status root_status() const noexcept;
  TreeNode* root() const noexcept { return nodes_.empty() ? nullptr : nodes_.front().get(); }
  /// ID of the main BehaviorTree.
  const std::string& id() const noexcept { return id_; }
  /// Blackboard of the main tree (set inputs here before ticking).
  Blackboard::Ptr root_blackboard() const noexcept;
  /// All nodes in pre-order (subtree nodes included).
  std::span<const std::unique_ptr<TreeNode>> nodes() const noexcept { return nodes_; }
  /// The node with this path, or null.
  TreeNode* find(std::string_view path) const noexcept;

  /// Attaches an observer (not owned; null detaches).
  void set_observer(Observer* observer) noexcept;
  /// The injected time source of this tree.
  Clock& clock() noexcept;
  /// Number of tick_once() calls so far.
  std::uint64_t tick_count() const noexcept;

 private:
  static void assign_paths(TreeNode& node);
  friend class Factory;
  // Declared first, so destroyed last: it holds the memory of the nodes a Factory built.
  std::shared_ptr<detail::NodeArena> arena_;
  std::string id_;
  std::unique_ptr<TreeContext> ctx_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  std::vector<Blackboard::Ptr> blackboards_;
};

}  // namespace linecrew::bt
