#pragma once
/// \file UnsetBlackboard leaf.

#include <memory>
#include <string>

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Clears the entry named by `key` (a plain name, or {k}: the entry named by k's value), so it
/// holds no value; SUCCESS. Nodes bound to the entry keep it (they read "not set").
class UnsetBlackboard final : public SyncActionNode {
 public:
  explicit UnsetBlackboard(NodeConfig config);
  /// Ports: key (string, required).
  static PortsList provided_ports();

 protected:
  Status on_tick() override;

 private:
  std::shared_ptr<Blackboard::Entry> target_;
};

}  // namespace linecrew::bt
