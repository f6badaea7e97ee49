// Value ⇄ generated C type conversions (see wire.hpp).
#include "linecrew/dds/wire.hpp"

#include <cstdint>

#include "linecrew/io/input_error.hpp"
#include "linecrew/io/json.hpp"

namespace linecrew::dds {
namespace {

// The wire constants are the enumerations' values; keep them in step.
static_assert(linecrew_msgs_msg_dds__Step_Constants_KIND_WAIT ==
              static_cast<int>(model::StepKind::wait));
static_assert(linecrew_msgs_msg_dds__Task_Constants_KIND_DELIVER ==
              static_cast<int>(model::TaskKind::deliver));
static_assert(linecrew_msgs_msg_dds__Task_Constants_SPLIT_FRAGMENT ==
              static_cast<int>(model::SplitPolicy::fragment));
static_assert(linecrew_msgs_msg_dds__TaskOutcome_Constants_OUTCOME_HALTED ==
              static_cast<int>(agent::OutcomeKind::halted));
static_assert(linecrew_msgs_msg_dds__CrewRequest_Constants_KIND_CANCEL ==
              static_cast<int>(CrewRequestKind::cancel_action));
static_assert(linecrew_msgs_msg_dds__UavStatus_Constants_STATE_UNKNOWN ==
              static_cast<int>(UavState::unknown));
static_assert(linecrew_msgs_msg_dds__TaskStatus_Constants_FATE_CANCELLED ==
              static_cast<int>(TaskFate::cancelled));

char* dup(const std::string& s) {
  return dds_string_dup(s.c_str());
}
std::string text(const char* s) {
  return s ? std::string(s) : std::string();
}

// A sequence of `n` zeroed elements owned by the sample.
template <typename Seq, typename Elem>
void allocate(Seq& seq, std::size_t n) {
  seq._length = seq._maximum = static_cast<std::uint32_t>(n);
  seq._buffer = n == 0 ? nullptr : static_cast<Elem*>(dds_alloc(n * sizeof(Elem)));
  seq._release = true;
}

template <typename Enum>
Enum checked(std::uint8_t value, Enum last, const char* field, const char* what) {
  if (value > static_cast<std::uint8_t>(last))
    throw WireError(std::string(field) + ": " + std::to_string(value) + " is not " + what);
  return static_cast<Enum>(value);
}

template <typename Seq>
void at_most_one(const Seq& seq, const char* field) {
  if (seq._length > 1)
    throw WireError(std::string(field) + ": an optional value with " + std::to_string(seq._length) +
                    " elements");
}

void vec_to(const model::Vec3& in, wire::Vec3& out) {
  out.x = in.x();
  out.y = in.y();
  out.z = in.z();
}
model::Vec3 vec_from(const wire::Vec3& in) {
  return {in.x, in.y, in.z};
}

void task_to(const model::Task& in, wire::Task& out) {
  out.id = dup(in.id);
  out.action_id = dup(in.action_id);
  out.kind = static_cast<std::uint8_t>(in.kind);
  out.capability = dup(in.capability);
  vec_to(in.position, out.position);
  allocate<decltype(out.viewpoints), wire::Vec3>(out.viewpoints, in.viewpoints.size());
  for (std::size_t i = 0; i < in.viewpoints.size(); ++i)
    vec_to(in.viewpoints[i], out.viewpoints._buffer[i]);
  out.duration = in.duration;
  out.crew_size = in.crew_size;
  out.hard_crew = in.hard_crew;
  out.split = static_cast<std::uint8_t>(in.split);
  out.fragment_overhead = in.fragment_overhead;
  out.min_fragment = in.min_fragment;
  out.priority = in.priority;
  out.arrival_time = in.arrival_time;
  allocate<decltype(out.deadline), double>(out.deadline, in.deadline ? 1 : 0);
  if (in.deadline) out.deadline._buffer[0] = *in.deadline;
  allocate<decltype(out.tool), char*>(out.tool, in.tool ? 1 : 0);
  if (in.tool) out.tool._buffer[0] = dup(*in.tool);
  out.worker = dup(in.worker);
  out.waypoint_index = in.waypoint_index;
}

model::Task task_from(const wire::Task& in) {
  model::Task t;
  t.id = text(in.id);
  t.action_id = text(in.action_id);
  t.kind = checked(in.kind, model::TaskKind::deliver, "Task.kind", "a task kind");
  t.capability = text(in.capability);
  t.position = vec_from(in.position);
  for (std::uint32_t i = 0; i < in.viewpoints._length; ++i)
    t.viewpoints.push_back(vec_from(in.viewpoints._buffer[i]));
  t.duration = in.duration;
  t.crew_size = in.crew_size;
  t.hard_crew = in.hard_crew;
  t.split = checked(in.split, model::SplitPolicy::fragment, "Task.split", "a split policy");
  t.fragment_overhead = in.fragment_overhead;
  t.min_fragment = in.min_fragment;
  t.priority = in.priority;
  t.arrival_time = in.arrival_time;
  at_most_one(in.deadline, "Task.deadline");
  if (in.deadline._length == 1) t.deadline = in.deadline._buffer[0];
  at_most_one(in.tool, "Task.tool");
  if (in.tool._length == 1) t.tool = text(in.tool._buffer[0]);
  t.worker = text(in.worker);
  t.waypoint_index = in.waypoint_index;
  return t;
}

void step_to(const model::Step& in, wire::Step& out) {
  out.kind = static_cast<std::uint8_t>(in.kind);
  out.task = dup(in.task);
  out.slot = in.slot;
  out.offset = in.offset;
  out.length = in.length;
  out.station = dup(in.station);
  out.tool = dup(in.tool);
  out.start = in.start;
  out.end = in.end;
}

model::Step step_from(const wire::Step& in, const char* field) {
  model::Step s;
  s.kind = checked(in.kind, model::StepKind::wait, field, "a step kind");
  s.task = text(in.task);
  s.slot = in.slot;
  s.offset = in.offset;
  s.length = in.length;
  s.station = text(in.station);
  s.tool = text(in.tool);
  s.start = in.start;
  s.end = in.end;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
void to_wire(const agent::TaskQueue& in, wire::TaskQueue& out) {
  out.uav = dup(in.uav);
  out.plan_version = in.plan_version;
  out.sent_at = in.sent_at;
  allocate<decltype(out.steps), wire::QueuedStep>(out.steps, in.steps.size());
  for (std::size_t i = 0; i < in.steps.size(); ++i) {
    const agent::QueuedStep& q = in.steps[i];
    wire::QueuedStep& w = out.steps._buffer[i];
    step_to(q.step, w.step);
    vec_to(q.place, w.place);
    allocate<decltype(w.task), wire::Task>(w.task, q.task ? 1 : 0);
    if (q.task) task_to(*q.task, w.task._buffer[0]);
  }
}

agent::TaskQueue from_wire(const wire::TaskQueue& in) {
  agent::TaskQueue q;
  q.uav = text(in.uav);
  q.plan_version = in.plan_version;
  q.sent_at = in.sent_at;
  q.steps.reserve(in.steps._length);
  for (std::uint32_t i = 0; i < in.steps._length; ++i) {
    const wire::QueuedStep& w = in.steps._buffer[i];
    agent::QueuedStep step;
    step.step = step_from(w.step, "TaskQueue.steps.step.kind");
    step.place = vec_from(w.place);
    at_most_one(w.task, "TaskQueue.steps.task");
    if (w.task._length == 1) step.task = task_from(w.task._buffer[0]);
    q.steps.push_back(std::move(step));
  }
  return q;
}

void to_wire(const agent::PlannerBeacon& in, wire::PlannerBeacon& out) {
  out.time = in.time;
  out.plan_version = in.plan_version;
}

agent::PlannerBeacon from_wire(const wire::PlannerBeacon& in) {
  return {in.time, in.plan_version};
}

void to_wire(const agent::Beacon& in, wire::Beacon& out) {
  out.uav = dup(in.uav);
  out.time = in.time;
  out.plan_version = in.plan_version;
  out.current_step = in.current_step;
  out.current_task = dup(in.current_task);
  out.current_kind = dup(in.current_kind);
  out.progress = in.progress;
  out.bt_status = dup(in.bt_status);
  out.charge = in.charge;
  vec_to(in.position, out.position);
  out.tool = dup(in.tool);
  out.landed = in.landed;
  out.emergency = in.emergency;
  out.awaiting_plan = in.awaiting_plan;
  out.drain_factor = in.drain_factor;
}

agent::Beacon from_wire(const wire::Beacon& in) {
  agent::Beacon b;
  b.uav = text(in.uav);
  b.time = in.time;
  b.plan_version = in.plan_version;
  b.current_step = in.current_step;
  b.current_task = text(in.current_task);
  b.current_kind = text(in.current_kind);
  b.progress = in.progress;
  b.bt_status = text(in.bt_status);
  b.charge = in.charge;
  b.position = vec_from(in.position);
  b.tool = text(in.tool);
  b.landed = in.landed;
  b.emergency = in.emergency;
  b.awaiting_plan = in.awaiting_plan;
  b.drain_factor = in.drain_factor;
  return b;
}

void to_wire(const agent::TaskOutcome& in, wire::TaskOutcome& out) {
  out.uav = dup(in.uav);
  out.time = in.time;
  out.plan_version = in.plan_version;
  out.step_index = in.step_index;
  out.step_kind = static_cast<std::uint8_t>(in.step_kind);
  out.task = dup(in.task);
  out.slot = in.slot;
  out.offset = in.offset;
  out.work_done = in.work_done;
  out.run_from = in.run_from.value_or(in.offset);
  out.outcome = static_cast<std::uint8_t>(in.outcome);
  out.reason = dup(in.reason);
}

agent::TaskOutcome from_wire(const wire::TaskOutcome& in) {
  agent::TaskOutcome o;
  o.uav = text(in.uav);
  o.time = in.time;
  o.plan_version = in.plan_version;
  o.step_index = in.step_index;
  o.step_kind =
      checked(in.step_kind, model::StepKind::wait, "TaskOutcome.step_kind", "a step kind");
  o.task = text(in.task);
  o.slot = in.slot;
  o.offset = in.offset;
  o.work_done = in.work_done;
  // Not below the offset (or not a number): the run began at the offset.
  if (in.run_from < in.offset) o.run_from = in.run_from;
  o.outcome =
      checked(in.outcome, agent::OutcomeKind::halted, "TaskOutcome.outcome", "an outcome kind");
  o.reason = text(in.reason);
  return o;
}

void to_wire(const CrewRequest& in, wire::CrewRequest& out) {
  out.origin = dup(in.origin);
  out.request_id = in.request_id;
  out.kind = static_cast<std::uint8_t>(in.kind);
  out.action_id = dup(in.action.id);
  out.action_json = dup(in.kind == CrewRequestKind::cancel_action ? std::string()
                                                                  : io::to_json(in.action).dump());
}

CrewRequest from_wire(const wire::CrewRequest& in) {
  CrewRequest r;
  r.origin = text(in.origin);
  r.request_id = in.request_id;
  r.kind =
      checked(in.kind, CrewRequestKind::cancel_action, "CrewRequest.kind", "a crew request kind");
  const std::string id = text(in.action_id);
  if (r.kind == CrewRequestKind::cancel_action) {
    if (id.empty()) throw WireError("CrewRequest.action_id: empty (which action to cancel?)");
    r.action.id = id;
    return r;
  }
  try {
    r.action = io::action_from_json(io::parse_json_text(text(in.action_json)));
  } catch (const io::InputError& e) {
    throw WireError("CrewRequest.action_json: " + std::string(e.what()));
  }
  if (r.action.id != id)
    throw WireError("CrewRequest.action_id: \"" + id + "\" but the action's id is \"" +
                    r.action.id + "\"");
  return r;
}

void to_wire(const CrewReply& in, wire::CrewReply& out) {
  out.origin = dup(in.origin);
  out.request_id = in.request_id;
  out.accepted = in.accepted;
  out.detail = dup(in.detail);
}

CrewReply from_wire(const wire::CrewReply& in) {
  return {text(in.origin), in.request_id, in.accepted, text(in.detail)};
}

void to_wire(const MissionStatus& in, wire::MissionStatus& out) {
  out.time = in.time;
  out.plan_version = in.plan_version;
  out.replans = in.replans;
  out.resolved = in.resolved;
  using WireUav = linecrew_msgs_msg_dds__UavStatus_;
  using WireTask = linecrew_msgs_msg_dds__TaskStatus_;
  allocate<decltype(out.uavs), WireUav>(out.uavs, in.uavs.size());
  for (std::size_t i = 0; i < in.uavs.size(); ++i) {
    const UavStatus& u = in.uavs[i];
    WireUav& w = out.uavs._buffer[i];
    w.uav = dup(u.uav);
    w.state = static_cast<std::uint8_t>(u.state);
    w.charge = u.charge;
    w.current_task = dup(u.current_task);
    w.current_kind = dup(u.current_kind);
    w.plan_version = u.plan_version;
    w.last_heard = u.last_heard;
  }
  allocate<decltype(out.tasks), WireTask>(out.tasks, in.tasks.size());
  for (std::size_t i = 0; i < in.tasks.size(); ++i) {
    const TaskStatus& t = in.tasks[i];
    WireTask& w = out.tasks._buffer[i];
    w.task = dup(t.task);
    w.action = dup(t.action);
    w.fate = static_cast<std::uint8_t>(t.fate);
    w.reason = dup(t.reason);
    w.finished_at = t.finished_at;
  }
}

MissionStatus from_wire(const wire::MissionStatus& in) {
  MissionStatus s;
  s.time = in.time;
  s.plan_version = in.plan_version;
  s.replans = in.replans;
  s.resolved = in.resolved;
  for (std::uint32_t i = 0; i < in.uavs._length; ++i) {
    const auto& w = in.uavs._buffer[i];
    s.uavs.push_back(
        {text(w.uav),
         checked(w.state, UavState::unknown, "MissionStatus.uavs.state", "a UAV state"), w.charge,
         text(w.current_task), text(w.current_kind), w.plan_version, w.last_heard});
  }
  for (std::uint32_t i = 0; i < in.tasks._length; ++i) {
    const auto& w = in.tasks._buffer[i];
    s.tasks.push_back(
        {text(w.task), text(w.action),
         checked(w.fate, TaskFate::cancelled, "MissionStatus.tasks.fate", "a task fate"),
         text(w.reason), w.finished_at});
  }
  return s;
}

}  // namespace linecrew::dds
