#pragma once
/// \file Sequence control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks children in order; FAILURE halts all and fails, RUNNING resumes at that child next tick,
/// all SUCCESS succeeds (docs/bt.md).
class Sequence final : public ControlNode {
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
