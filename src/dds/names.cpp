// Names of the dds layer's enumerations.
#include "linecrew/dds/crew_request.hpp"
#include "linecrew/dds/mission_status.hpp"

namespace linecrew::dds {

std::string_view to_string(CrewRequestKind kind) {
  switch (kind) {
    case CrewRequestKind::new_action:
      return "new";
    case CrewRequestKind::update_action:
      return "update";
    case CrewRequestKind::cancel_action:
      return "cancel";
  }
  return "unknown";
}

std::string_view to_string(UavState state) {
  switch (state) {
    case UavState::active:
      return "active";
    case UavState::lost:
      return "lost";
    case UavState::emergency:
      return "emergency";
    case UavState::awaiting_plan:
      return "awaiting_plan";
    case UavState::unknown:
      return "unknown";
  }
  return "unknown";
}

std::string_view to_string(TaskFate fate) {
  switch (fate) {
    case TaskFate::open:
      return "open";
    case TaskFate::done:
      return "done";
    case TaskFate::failed:
      return "failed";
    case TaskFate::unassignable:
      return "unassignable";
    case TaskFate::cancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace linecrew::dds
