// The ground side: mission control on a transport (see planner_node.hpp).
#include "linecrew/dds/planner_node.hpp"

#include <variant>

namespace linecrew::dds {
namespace {

mission::CrewRequest to_mission(const CrewRequest& r) {
  switch (r.kind) {
    case CrewRequestKind::new_action:
      return mission::NewAction{r.action};
    case CrewRequestKind::update_action:
      return mission::UpdateAction{r.action};
    case CrewRequestKind::cancel_action:
      break;
  }
  return mission::CancelAction{r.action.id};
}

TaskFate fate_of(const mission::TaskStatus& t) {
  switch (t.state) {
    case mission::TaskState::done:
      return TaskFate::done;
    case mission::TaskState::failed:
      return TaskFate::failed;
    case mission::TaskState::cancelled:
      return TaskFate::cancelled;
    case mission::TaskState::open:
      break;
  }
  return t.unassignable ? TaskFate::unassignable : TaskFate::open;
}

UavState state_of(const agent::Beacon& b, bool lost, bool heard) {
  if (lost) return UavState::lost;
  if (!heard) return UavState::unknown;
  if (b.awaiting_plan) return UavState::awaiting_plan;
  if (b.emergency) return UavState::emergency;
  return UavState::active;
}

}  // namespace

PlannerNode::PlannerNode(model::Scenario scenario, PlannerNodeConfig config, Transport& transport,
                         std::unique_ptr<planner::Planner> planner)
    : control_(std::move(scenario), config.mission, std::move(planner)),
      config_(std::move(config)),
      transport_(&transport) {}

void PlannerNode::receive(const Inbox& inbox, double now) {
  for (const auto& beacon : inbox.beacons) {
    heard_.insert(beacon.uav);
    control_.receive(beacon, now);
    ++messages_;
  }
  for (const auto& outcome : inbox.outcomes) {
    ++messages_;
    // A network may deliver an outcome twice (a reconnecting writer replays its history):
    // one step of one plan version ends once.
    if (!outcomes_seen_.emplace(outcome.uav, outcome.plan_version, outcome.step_index).second) {
      ++duplicate_outcomes_;
      continue;
    }
    control_.receive(outcome, now);
  }
  for (const auto& request : inbox.crew_requests) {
    ++messages_;
    apply(request, now);
  }
  for (const auto& text : inbox.rejected)
    records_.push_back(mission::RequestRefused{now, "message", "", text});
  drain(now);
}

void PlannerNode::apply(const CrewRequest& request, double now) {
  const auto key = std::make_pair(request.origin, request.request_id);
  if (const auto seen = replies_.find(key); seen != replies_.end()) {
    ++duplicate_requests_;
    transport_->send(seen->second);  // the asker may have missed the first answer
    ++messages_;
    return;
  }
  drain(now);  // records before this request are not its answer
  control_.receive(to_mission(request), now);
  CrewReply reply{request.origin, request.request_id, true, ""};
  for (auto& record : control_.take_records()) {
    if (const auto* refused = std::get_if<mission::RequestRefused>(&record);
        refused && refused->target == request.action.id) {
      reply.accepted = false;
      reply.detail = refused->reason;
    }
    records_.push_back(std::move(record));
  }
  replies_.emplace(key, reply);
  transport_->send(reply);
  ++messages_;
  status_due_ = true;
}

void PlannerNode::drain(double now) {
  for (auto& record : control_.take_records()) {
    if (const auto* issued = std::get_if<mission::QueueIssued>(&record)) {
      transport_->send(issued->queue);
      ++messages_;
    }
    if (std::holds_alternative<mission::PlanMade>(record) ||
        std::holds_alternative<mission::TaskClosed>(record) ||
        std::holds_alternative<mission::UavWatch>(record))
      status_due_ = true;
    records_.push_back(std::move(record));
  }
  (void)now;
}

void PlannerNode::step(double now) {
  control_.tick(now);
  drain(now);
  if (now >= next_beacon_ - 1e-9) {
    transport_->send(control_.planner_beacon(now));
    ++messages_;
    next_beacon_ = now + config_.heartbeat_period;
  }
  if (now >= next_status_ - 1e-9) {
    status_due_ = true;
    next_status_ = now + config_.status_period;
  }
  if (status_due_) publish_status(now);
}

void PlannerNode::publish_status(double now) {
  transport_->send(status(now));
  ++messages_;
  status_due_ = false;
}

MissionStatus PlannerNode::status(double now) const {
  MissionStatus s;
  s.time = now;
  s.plan_version = control_.plan().version;
  s.replans = static_cast<int>(control_.replans().size()) - (control_.has_plan() ? 1 : 0);
  s.resolved = control_.has_plan() && !control_.work_left();
  const auto& uavs = control_.scenario().uavs;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const agent::Beacon& b = control_.last_report(i);
    const bool heard = heard_.contains(uavs[i].id);
    s.uavs.push_back({uavs[i].id, state_of(b, control_.lost(i), heard), b.charge, b.current_task,
                      b.current_kind, b.plan_version, b.time});
  }
  for (const auto& t : control_.tasks())
    s.tasks.push_back({t.task.id, t.task.action_id, fate_of(t),
                       t.state == mission::TaskState::open ? t.unassignable_reason : t.reason,
                       t.finished_at});
  return s;
}

std::vector<mission::MissionRecord> PlannerNode::take_records() {
  return std::exchange(records_, {});
}

}  // namespace linecrew::dds
