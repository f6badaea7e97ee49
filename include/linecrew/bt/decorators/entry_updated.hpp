#pragma once
/// \file SkipUnlessUpdated / WaitValueUpdate decorators and the WasEntryUpdated action.

#include <cstdint>
#include <memory>

#include "linecrew/bt/actions/action_node.hpp"
#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// The entry named by an `entry` port ({key} or a plain key name) and the write count seen.
class EntryWatch {
 public:
  explicit EntryWatch(const TreeNode& node);
  /// True when the entry was written since the last call that returned true (or since load).
  bool consume_update() noexcept;

 private:
  std::shared_ptr<Blackboard::Entry> entry_;
  std::uint64_t seen_ = 0;
};

/// Ticks the child only when `entry` was written since it last did; otherwise returns
/// SKIPPED (SkipUnlessUpdated) or RUNNING (WaitValueUpdate). A RUNNING child is ticked
/// without looking at the entry.
class EntryUpdated final : public DecoratorNode {
 public:
  EntryUpdated(NodeConfig config, Status if_not_updated);
  /// Ports: entry (string, required).
  static PortsList provided_ports();

 protected:
  Status tick() override;
  void halt() override;

 private:
  EntryWatch watch_;
  Status if_not_updated_;
  bool child_running_ = false;
};

/// SUCCESS when `entry` was written since the previous tick of this node, else FAILURE.
class WasEntryUpdated final : public SyncActionNode {
 public:
  explicit WasEntryUpdated(NodeConfig config);
  /// Ports: entry (string, required).
  static PortsList provided_ports();

 protected:
  Status on_tick() override;

 private:
  EntryWatch watch_;
};

}  // namespace linecrew::bt
