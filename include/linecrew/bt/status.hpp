#pragma once
/// \file Node statuses (BehaviorTree.CPP 4.x NodeStatus).

#include <cstdint>
#include <optional>
#include <string_view>

namespace linecrew::bt {

/// The result of ticking a node. SKIPPED is only produced by RunOnce (then_skip) and by
/// controls whose children were all skipped.
enum class Status : std::uint8_t { Idle, Running, Success, Failure, Skipped };
// TreeNode::execute_tick() relies on these values (IDLE and SKIPPED are the ones with bits
// 0 and 1 clear).
static_assert(static_cast<int>(Status::Idle) == 0 && static_cast<int>(Status::Running) == 1 &&
              static_cast<int>(Status::Success) == 2 && static_cast<int>(Status::Failure) == 3 &&
              static_cast<int>(Status::Skipped) == 4);

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE" or "SKIPPED".
std::string_view to_string(Status status) noexcept;

/// Parses the upper-case names produced by to_string(); nullopt for anything else.
std::optional<Status> status_from_string(std::string_view text) noexcept;

/// SUCCESS or FAILURE (BT.CPP's isStatusCompleted).
constexpr bool is_completed(Status status) noexcept {
  return status == Status::Success || status == Status::Failure;
}

}  // namespace linecrew::bt
