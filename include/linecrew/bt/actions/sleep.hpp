#pragma once
/// \file Sleep leaf (injected time).

#include "linecrew/bt/actions/stateful_action_node.hpp"

namespace linecrew::bt {

/// RUNNING until msec of injected time have passed since it started, then SUCCESS.
class Sleep final : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  /// Ports: msec (double, required).
  static PortsList provided_ports();

 protected:
  Status on_start() override;
  Status on_running() override;
  void on_halted() override {}

 private:
  double due_ = 0.0;
};

}  // namespace linecrew::bt
