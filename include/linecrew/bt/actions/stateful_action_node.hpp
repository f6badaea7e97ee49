#pragma once
/// \file StatefulActionNode: an asynchronous action with on_start / on_running / on_halted.

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Ticked while IDLE it calls on_start(), while RUNNING on_running(); halted while RUNNING it
/// calls on_halted(). None of them may return IDLE. Ticked while it holds a finished status
/// (SUCCESS/FAILURE, which only happens when its parent has not reset it yet) it returns that
/// status again without calling user code: the result is latched until the node is reset, as in
/// BT.CPP (docs/bt.md).
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  /// First tick (from IDLE).
  virtual Status on_start() = 0;
  /// Following ticks while RUNNING.
  virtual Status on_running() = 0;
  /// Interrupted while RUNNING (the status then becomes IDLE).
  virtual void on_halted() = 0;

  Status tick() final {
    const Status s = status();
    if (s == Status::Running) return on_running();
    if (s == Status::Idle) return on_start();
    return s;  // latched SUCCESS / FAILURE
  }
  void halt() final { on_halted(); }
};

}  // namespace linecrew::bt
