#pragma once
/// \file Switch2 ... Switch6: select a child by comparing `variable` with case_1..case_N.

#include <string>

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// N cases + a default child. Re-evaluated every tick; selecting another child halts the one
/// that was running. Equal means equal strings, or both numbers with equal value.
class SwitchNode : public ControlNode {
 public:
  SwitchNode(NodeConfig config, int cases);
  int cases() const noexcept { return cases_; }
  /// Ports: variable, case_1 .. case_N (strings, required).
  static PortsList ports_for(int cases);

 protected:
  Status tick() override;
  void halt() override;

 private:
  int cases_;
  int running_ = -1;
};

/// SwitchN as registered under "Switch2" ... "Switch6".
template <int N>
class Switch final : public SwitchNode {
 public:
  explicit Switch(NodeConfig config) : SwitchNode(std::move(config), N) {}
  static PortsList provided_ports() { return SwitchNode::ports_for(N); }
};

}  // namespace linecrew::bt
