#pragma once
/// \file TryCatch control node.

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Children 1..N-1 are the "try" block, run as a Sequence; when one fails, the last child (the
/// "catch") runs to completion and the node returns FAILURE whatever it returned. With
/// `catch_on_halt`, halting the node during the try block runs the catch child once
/// (synchronously: halted if it returns RUNNING). At least 2 children (BT.CPP 4.x).
class TryCatch final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// Ports: catch_on_halt (bool, default false).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  Status run_catch();
  std::size_t index_ = 0;
  bool all_skipped_ = true;
  bool in_catch_ = false;
};

}  // namespace linecrew::bt
