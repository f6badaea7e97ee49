#pragma once
/// \file AlwaysSuccess and AlwaysFailure leaves.

#include "linecrew/bt/actions/action_node.hpp"

namespace linecrew::bt {

/// Returns SUCCESS.
class AlwaysSuccess final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  Status on_tick() override { return Status::Success; }
};

/// Returns FAILURE.
class AlwaysFailure final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  Status on_tick() override { return Status::Failure; }
};

}  // namespace linecrew::bt
