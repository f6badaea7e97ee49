#pragma once
/// \file Precondition decorator: ticks its child only when a script is true.

#include "linecrew/bt/decorators/decorator_node.hpp"
#include "linecrew/bt/script.hpp"

namespace linecrew::bt {

/// `<Precondition if="script" else="FAILURE">`: when the child is not RUNNING the `if` script
/// is evaluated; false returns `else` (SUCCESS, FAILURE, SKIPPED or RUNNING) without ticking
/// the child; true ticks it. A RUNNING child is ticked without re-evaluating (BT.CPP 4.x).
class Precondition final : public DecoratorNode {
 public:
  explicit Precondition(NodeConfig config);
  /// Ports: if (string, required), else (status, default FAILURE).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  Script script_;
  bool child_running_ = false;
};

}  // namespace linecrew::bt
