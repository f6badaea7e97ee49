#pragma once
/// \file StatefulActionNode: an asynchronous action with on_start / on_running / on_halted.

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Ticked while not RUNNING it calls on_start(), while RUNNING on_running(); halted while
/// RUNNING it calls on_halted(). None of them may return IDLE.
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  /// First tick (from IDLE or a finished state).
  virtual Status on_start() = 0;
  /// Following ticks while RUNNING.
  virtual Status on_running() = 0;
  /// Interrupted while RUNNING (the status then becomes IDLE).
  virtual void on_halted() = 0;

  Status tick() final { return status() == Status::Running ? on_running() : on_start(); }
  void halt() final { on_halted(); }
};

}  // namespace linecrew::bt
