// Trace lines of mission-control records: one TraceLine per record.
#include "linecrew/sim/trace_records.hpp"

#include <variant>

#include "linecrew/sim/trace.hpp"

namespace linecrew::sim {
namespace {

using namespace mission;

std::string_view outcome_name(agent::OutcomeKind kind) {
  static constexpr std::string_view names[] = {"success", "failure", "halted"};
  return names[static_cast<int>(kind)];
}

std::string line_of(const QueueIssued& r, bool delivered) {
  return std::move(TraceLine(r.time, "queue")
                       .field("uav", r.queue.uav)
                       .field("version", r.queue.plan_version)
                       .field("steps", static_cast<std::uint64_t>(r.queue.steps.size()))
                       .field("delivered", delivered))
      .finish();
}

std::string line_of(const BeaconHeard& r) {
  const agent::Beacon& b = r.beacon;
  TraceLine line(r.time, "beacon");
  line.field("uav", b.uav).field("version", b.plan_version).field("step", b.current_step);
  line.field("kind", b.current_kind).field("task", b.current_task);
  line.field("charge", round3(b.charge)).field("bt", b.bt_status);
  if (b.emergency) line.field("emergency", true);
  return std::move(line).finish();
}

std::string line_of(const OutcomeHeard& r) {
  const agent::TaskOutcome& o = r.outcome;
  TraceLine line(r.time, "outcome");
  line.field("uav", o.uav).field("version", o.plan_version).field("step", o.step_index);
  line.field("kind", model::to_string(o.step_kind));
  if (!o.task.empty()) line.field("task", o.task).field("slot", o.slot);
  line.field("work", round6(o.work_done)).field("outcome", outcome_name(o.outcome));
  if (!o.reason.empty()) line.field("reason", o.reason);
  line.field("sent", round6(o.time));
  if (r.use != OutcomeUse::counted && r.use != OutcomeUse::not_execute)
    line.field("ignored", to_string(r.use));
  return std::move(line).finish();
}

std::string line_of(const TaskClosed& r) {
  TraceLine line(r.time, "task");
  line.field("task", r.task).field("fate", to_string(r.fate));
  if (!r.reason.empty()) line.field("reason", r.reason);
  if (r.fate == TaskFate::done) line.field("finished_at", round6(r.finished_at));
  return std::move(line).finish();
}

std::string line_of(const UavWatch& r) {
  return std::move(TraceLine(r.time, to_string(r.change)).field("uav", r.uav)).finish();
}

std::string line_of(const BatteryFault& r) {
  return std::move(TraceLine(r.time, "battery_fault")
                       .field("uav", r.uav)
                       .field("charge", round3(r.charge))
                       .field("planned", round3(r.planned)))
      .finish();
}

std::string line_of(const PlanMade& r) {
  std::string triggers = "[";
  for (std::size_t k = 0; k < r.replan.triggers.size(); ++k) {
    if (k) triggers += ',';
    TraceLine::append_string(triggers, to_string(r.replan.triggers[k]));
  }
  triggers += ']';
  TraceLine line(r.replan.time, "replan");
  line.field("version", r.replan.version)
      .raw("triggers", triggers)
      .field("steps", static_cast<std::uint64_t>(r.steps))
      .field("unassignable", static_cast<std::uint64_t>(r.replan.unassignable))
      .field("objective", round6(r.objective));
  // (Only when true: full replans, the default, keep the lines they always had.)
  if (r.replan.repaired) line.field("repaired", true);
  return std::move(line).finish();
}

std::string line_of(const PlanViolation& r) {
  return std::move(TraceLine(r.time, "violation").field("message", r.message)).finish();
}

std::string line_of(const RequestRefused& r) {
  return std::move(TraceLine(r.time, "refused")
                       .field("what", r.what)
                       .field("target", r.target)
                       .field("reason", r.reason))
      .finish();
}

}  // namespace

std::string trace_line(const MissionRecord& record, bool delivered) {
  return std::visit(
      [&](const auto& r) {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, QueueIssued>) {
          return line_of(r, delivered);
        } else {
          return line_of(r);
        }
      },
      record);
}

}  // namespace linecrew::sim
