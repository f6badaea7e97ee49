#pragma once
/// \file Switch2 ... Switch6: select a child by comparing `variable` with case_1..case_N.

#include <memory>
#include <string>
#include <string_view>

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// True when a Switch `variable` selects a case: equal strings; or both complete integers (or
/// registered enum names) with the same value; or both complete numbers (std::from_chars, so
/// no blanks, no '+', no hex) within float epsilon, as BT.CPP 4.x.
bool switch_case_matches(std::string_view variable, std::string_view case_value,
                         const ScriptingEnums* enums);

/// N cases + a default child. Re-evaluated every tick; selecting another child halts the one
/// that was running (see switch_case_matches).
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
  std::shared_ptr<const ScriptingEnums> enums_;
};

/// SwitchN as registered under "Switch2" ... "Switch6".
template <int N>
class Switch final : public SwitchNode {
 public:
  explicit Switch(NodeConfig config) : SwitchNode(std::move(config), N) {}
  static PortsList provided_ports() { return SwitchNode::ports_for(N); }
};

}  // namespace linecrew::bt
