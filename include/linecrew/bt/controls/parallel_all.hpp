#pragma once
/// \file ParallelAll control node.

#include <cstdint>
#include <vector>

#include "linecrew/bt/controls/control_node.hpp"

namespace linecrew::bt {

/// Ticks all unfinished children until all finished; FAILURE when failures >= max_failures.
class ParallelAll final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// Ports: max_failures (int, default 1; negative t means N+t+1).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  std::vector<std::uint8_t> done_;
  int failures_ = 0;
};

}  // namespace linecrew::bt
