#pragma once
/// \file SequenceWithMemory control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Like Sequence, but after a FAILURE (or a halt) the next tick resumes at the failed/interrupted
/// child.
class SequenceWithMemory final : public ControlNode {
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
