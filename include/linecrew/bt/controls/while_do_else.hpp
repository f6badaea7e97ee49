#pragma once
/// \file WhileDoElse control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// 2 or 3 children: the condition is re-ticked every tick; a change halts the branch that was
/// running.
class WhileDoElse final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override;
  void halt() override;
};

}  // namespace linecrew::bt
