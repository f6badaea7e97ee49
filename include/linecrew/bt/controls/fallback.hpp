#pragma once
/// \file Fallback control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; SUCCESS halts all and succeeds, RUNNING resumes at that child next
/// tick, all FAILURE fails.
class Fallback final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override;
  void halt() override;

 private:
  std::size_t index_ = 0;
  bool all_skipped_ = true;
};

}  // namespace linecrew::bt
