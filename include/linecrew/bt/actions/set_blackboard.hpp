#pragma once
/// \file SetBlackboard leaf.

#include <memory>

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Writes the string `value` to `output_key` ("{key}" or a plain key name); SUCCESS.
class SetBlackboard final : public SyncActionNode {
 public:
  explicit SetBlackboard(NodeConfig config);
  /// Ports: value (string, required), output_key (inout, required).
  static PortsList provided_ports();

 protected:
  Status on_tick() override;

 private:
  std::shared_ptr<Blackboard::Entry> target_;
};

}  // namespace linecrew::bt
