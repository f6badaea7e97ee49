#pragma once
/// \file Action leaf bases: ActionNode and the synchronous SyncActionNode.

#include "linecrew/bt/node.hpp"

namespace linecrew::bt {

/// Base of action leaves (override tick(); may return RUNNING).
class ActionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeKind kind() const override { return NodeKind::Action; }
};

/// A synchronous action: on_tick() returns SUCCESS or FAILURE (RUNNING is a logic error).
class SyncActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  /// The action's work.
  virtual Status on_tick() = 0;
  Status tick() final {
    const Status result = on_tick();
    if (result == Status::Running) throw_running_returned();
    return result;
  }

 private:
  [[noreturn]] void throw_running_returned() const;
};

}  // namespace linecrew::bt
