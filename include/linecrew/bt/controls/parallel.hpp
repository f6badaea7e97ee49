#pragma once
/// \file Parallel control node.

#include <cstdint>
#include <vector>

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks all unfinished children each tick; SUCCESS at success_count successes, FAILURE at
/// failure_count failures or when success became impossible (negative t means N+t+1).
class Parallel final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// Ports: success_count (int, default -1), failure_count (int, default 1).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  std::vector<std::uint8_t> done_;
  int successes_ = 0;
  int failures_ = 0;
};

}  // namespace linecrew::bt
