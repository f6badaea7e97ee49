#pragma once
/// \file Leaves wrapping a callable (Factory::register_condition / register_sync_action).

#include <functional>
#include <utility>

#include "linecrew/bt/actions/action_node.hpp"
#include "linecrew/bt/actions/condition_node.hpp"

namespace linecrew::bt {

/// Signature of a simple leaf: receives the node (for ports, blackboard, time).
using TickFunction = std::function<Status(TreeNode&)>;

/// A condition calling a function.
class SimpleConditionNode final : public ConditionNode {
 public:
  SimpleConditionNode(NodeConfig config, TickFunction fn)
      : ConditionNode(std::move(config)), fn_(std::move(fn)) {}

 protected:
  Status tick() override { return fn_(*this); }

 private:
  TickFunction fn_;
};

/// A synchronous action calling a function (SUCCESS / FAILURE).
class SimpleActionNode final : public SyncActionNode {
 public:
  SimpleActionNode(NodeConfig config, TickFunction fn)
      : SyncActionNode(std::move(config)), fn_(std::move(fn)) {}

 protected:
  Status on_tick() override { return fn_(*this); }

 private:
  TickFunction fn_;
};

}  // namespace linecrew::bt
