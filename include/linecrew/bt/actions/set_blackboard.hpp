#pragma once
/// \file SetBlackboard leaf.

#include <memory>
#include <string>

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Writes `value` to the entry named by `output_key`, as BT.CPP 4.x: a plain `output_key="k"`
/// names entry k; `output_key="{k}"` names the entry whose name is the *value* of k. A literal
/// `value` is written as a string; `value="{src}"` copies src's value (its type is kept), and
/// an unset src makes the node fail. SUCCESS otherwise.
class SetBlackboard final : public SyncActionNode {
 public:
  explicit SetBlackboard(NodeConfig config);
  /// Ports: value (string, required), output_key (inout, required).
  static PortsList provided_ports();

 protected:
  Status on_tick() override;

 private:
  /// The destination entry for the key `target_key_` (fixed for a literal output_key).
  std::shared_ptr<Blackboard::Entry> target_;
  std::string target_key_;
};

}  // namespace linecrew::bt
