// Names of the agent's enumerations (for beacons, logs and traces), and outcome_of.
#include "linecrew/agent/controller.hpp"
#include "linecrew/agent/messages.hpp"
#include "linecrew/check/tolerance.hpp"

#include <utility>

namespace linecrew::agent {

std::string_view to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::go_to:
      return "go_to";
    case CommandKind::take_image:
      return "take_image";
    case CommandKind::monitor:
      return "monitor";
    case CommandKind::pick_tool:
      return "pick_tool";
    case CommandKind::drop_tool:
      return "drop_tool";
    case CommandKind::hand_over_tool:
      return "hand_over_tool";
    case CommandKind::land_and_charge:
      return "land_and_charge";
    case CommandKind::hold:
      return "hold";
    case CommandKind::land:
      return "land";
  }
  return "unknown";
}

std::string_view to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::idle:
      return "idle";
    case CommandStatus::running:
      return "running";
    case CommandStatus::succeeded:
      return "succeeded";
    case CommandStatus::failed:
      return "failed";
  }
  return "unknown";
}

std::string_view to_string(OutcomeKind kind) {
  switch (kind) {
    case OutcomeKind::success:
      return "success";
    case OutcomeKind::failure:
      return "failure";
    case OutcomeKind::halted:
      return "halted";
  }
  return "unknown";
}

TaskOutcome outcome_of(const TaskQueue& queue, std::size_t index, std::string uav, double now,
                       OutcomeKind kind, double work_done, std::string reason,
                       std::optional<double> run_from) {
  const QueuedStep& q = queue.steps[index];
  TaskOutcome out;
  out.uav = std::move(uav);
  out.time = now;
  out.plan_version = queue.plan_version;
  out.step_index = static_cast<int>(index);
  out.step_kind = q.step.kind;
  out.task = q.step.task;
  out.slot = q.step.slot;
  out.offset = q.step.offset;
  out.work_done = work_done;
  if (run_from && *run_from < q.step.offset) out.run_from = run_from;
  out.outcome = kind;
  out.reason = std::move(reason);
  return out;
}

std::optional<double> continued_run(double began, double reached, double new_offset) {
  // The window of mission control's own memory of a continuing run: one tolerance.
  if (new_offset < began - check::kTolerance || new_offset > reached + check::kTolerance) {
    return std::nullopt;
  }
  return began;
}

}  // namespace linecrew::agent
