#pragma once
/// \file The crew's gestures as messages: a new, updated or cancelled action, and the planner's
/// reply. Plain values; the wire form carries the action as in the scenario JSON format.

#include <cstdint>
#include <string>
#include <string_view>

#include "linecrew/model/action.hpp"

namespace linecrew::dds {

/// What the crew asks for.
enum class CrewRequestKind { new_action, update_action, cancel_action };

/// "new" / "update" / "cancel".
std::string_view to_string(CrewRequestKind kind);

/// One crew request. (`origin`, `request_id`) identifies it: a request seen twice is applied
/// once.
struct CrewRequest {
  std::string origin;            ///< who asks: a crew tablet, `linecrew crew`, the launcher
  std::uint64_t request_id = 0;  ///< distinct per origin
  CrewRequestKind kind = CrewRequestKind::new_action;
  /// new / update: the whole action; cancel: only `action.id` is used.
  model::Action action;
  bool operator==(const CrewRequest&) const = default;
};

/// The planner's answer to one request: accepted, or refused with the reason (for a malformed
/// action the JSON pointer of the offending field, e.g. "/waypoints/0: expected 3 numbers").
struct CrewReply {
  std::string origin;
  std::uint64_t request_id = 0;
  bool accepted = false;
  std::string detail;
  bool operator==(const CrewReply&) const = default;
};

}  // namespace linecrew::dds
