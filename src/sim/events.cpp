// Event kinds and timeline ordering.
#include "linecrew/sim/events.hpp"

#include <algorithm>

namespace linecrew::sim {

std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::new_action:
      return "new_action";
    case EventKind::update_action:
      return "update_action";
    case EventKind::cancel_action:
      return "cancel_action";
    case EventKind::battery_drop:
      return "battery_drop";
    case EventKind::drain_factor:
      return "drain_factor";
    case EventKind::comm_dropout:
      return "comm_dropout";
    case EventKind::uav_failure:
      return "uav_failure";
    case EventKind::task_failure:
      return "task_failure";
    case EventKind::worker_move:
      return "worker_move";
  }
  return "unknown";
}

void EventTimeline::sort() {
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
}

}  // namespace linecrew::sim
