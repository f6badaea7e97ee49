#pragma once
/// \file ReactiveFallback control node.

#include <cstdint>

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Re-ticks from the first child every tick; a RUNNING child halts the others (V4) or only the
/// later ones (V3).
class ReactiveFallback final : public ControlNode {
 public:
  /// Takes the reactive rule from config.reactive_rule.
  explicit ReactiveFallback(NodeConfig config);
  ReactiveRule rule() const noexcept { return rule_; }

 protected:
  Status tick() override;
  void halt() override;

 private:
  ReactiveRule rule_;
  /// Children after this one have not been ticked since they were last halted (IDLE).
  std::uint32_t touched_ = 0;
};

}  // namespace linecrew::bt
