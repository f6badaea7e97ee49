// String names of the model's enumerations (used by JSON, the CLI and messages).
#include "linecrew/model/action.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/task.hpp"

namespace linecrew::model {

std::string_view to_string(ActionKind kind) {
  switch (kind) {
    case ActionKind::inspect:
      return "inspect";
    case ActionKind::monitor:
      return "monitor";
    case ActionKind::deliver:
      return "deliver";
  }
  return "?";
}

std::string_view to_string(TaskKind kind) {
  switch (kind) {
    case TaskKind::inspect:
      return "inspect";
    case TaskKind::monitor:
      return "monitor";
    case TaskKind::deliver:
      return "deliver";
  }
  return "?";
}

std::string_view to_string(SplitPolicy policy) {
  switch (policy) {
    case SplitPolicy::none:
      return "none";
    case SplitPolicy::relay:
      return "relay";
    case SplitPolicy::fragment:
      return "fragment";
  }
  return "?";
}

std::string_view to_string(StepKind kind) {
  switch (kind) {
    case StepKind::execute:
      return "execute";
    case StepKind::recharge:
      return "recharge";
    case StepKind::pick_tool:
      return "pick_tool";
    case StepKind::drop_tool:
      return "drop_tool";
    case StepKind::wait:
      return "wait";
  }
  return "?";
}

std::string_view to_string(UnassignableReason reason) {
  switch (reason) {
    case UnassignableReason::no_capable_uav:
      return "no_capable_uav";
    case UnassignableReason::out_of_range:
      return "out_of_range";
    case UnassignableReason::tool_missing:
      return "tool_missing";
    case UnassignableReason::crew_unavailable:
      return "crew_unavailable";
    case UnassignableReason::cancelled:
      return "cancelled";
    case UnassignableReason::time_limit:
      return "time_limit";
    case UnassignableReason::other:
      return "other";
  }
  return "?";
}

}  // namespace linecrew::model
