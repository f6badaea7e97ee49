#pragma once
/// \file IfThenElse control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// 2 or 3 children: the condition child, then the THEN (SUCCESS) or ELSE (FAILURE) branch; not
/// reactive.
class IfThenElse final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override;
  void halt() override;

 private:
  std::size_t branch_ = 0;
};

}  // namespace linecrew::bt
