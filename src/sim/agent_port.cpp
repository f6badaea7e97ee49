// The plan follower: a minimal agent that runs its queue exactly as plans are meant to run.
#include "linecrew/sim/agent_port.hpp"

#include <algorithm>
#include <limits>

#include "linecrew/check/timeline.hpp"

namespace linecrew::sim {
namespace {
using agent::CommandKind;
using agent::CommandStatus;
using model::StepKind;
constexpr double kEps = 1e-6;
}  // namespace

PlanFollower::PlanFollower(FollowerConfig config, agent::Controller& controller, double speed)
    : config_(std::move(config)), controller_(&controller), speed_(speed) {
  outcomes_.reserve(4);
}

bool PlanFollower::discrete(const agent::QueuedStep& q) const {
  return q.step.kind == StepKind::execute && (!q.task || q.task->kind != model::TaskKind::monitor);
}

bool PlanFollower::same_work(const agent::QueuedStep& a, const agent::QueuedStep& b) const {
  if (a.step.kind != b.step.kind) return false;
  switch (a.step.kind) {
    case StepKind::execute:
      return a.step.task == b.step.task && a.step.slot == b.step.slot;
    case StepKind::recharge:
      return a.step.station == b.step.station;
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      return a.step.tool == b.step.tool;
    case StepKind::wait:
      return false;
  }
  return false;
}

model::Vec3 home_position(const model::Uav& uav, const model::Scenario& scenario) {
  const model::Station* home = scenario.world.find_station(uav.home_station);
  return home ? home->position : uav.start_position;
}

std::vector<std::pair<std::string, model::Vec3>> station_places(const model::World& world) {
  std::vector<std::pair<std::string, model::Vec3>> places;
  places.reserve(world.stations.size());
  for (const auto& station : world.stations) places.emplace_back(station.id, station.position);
  return places;
}

FollowerConfig follower_config(const model::Uav& uav, const model::Scenario& scenario,
                               const SimConfig& config) {
  FollowerConfig fc;
  fc.uav = uav.id;
  fc.home_station = uav.home_station;
  fc.home = home_position(uav, scenario);
  fc.stations = station_places(scenario.world);
  fc.planner_timeout = config.agent_timeout;
  fc.pause_after = config.pause_after;
  fc.tool_handling_time = scenario.tool_handling_time;
  return fc;
}

void PlanFollower::receive(const agent::TaskQueue& queue) {
  if (queue.uav != config_.uav) return;
  if (has_queue_ && queue.plan_version < queue_.plan_version) return;  // stale
  const bool performing = has_queue_ && index_ < queue_.steps.size() && phase_ == Phase::perform;
  if (performing && !queue.steps.empty() && same_work(queue_.steps[index_], queue.steps.front())) {
    // Work in progress continues: keep the running command, re-base the work counter.
    const auto& old_step = queue_.steps[index_].step;
    const double reached = old_step.offset + work_base_ + (now_ - perform_start_);
    work_base_ = reached - queue.steps.front().step.offset - (now_ - perform_start_);
    // A new offset that also counts other UAVs' work (a relay member's late report) asks for
    // `length` more seconds from now: progress restarts at zero rather than going negative.
    work_base_ = std::max(work_base_, -(now_ - perform_start_));
    queue_ = queue;
    index_ = 0;
  } else {
    if (performing || (has_queue_ && index_ < queue_.steps.size() && phase_ != Phase::begin)) {
      halt_current(now_, "replaced by a new plan");
    }
    queue_ = queue;
    index_ = 0;
    phase_ = Phase::begin;
    holding_ = false;
  }
  last_planner_beacon_ =
      std::max(last_planner_beacon_, queue.sent_at);  // a queue is a sign of life
  has_queue_ = true;
  landing_ = false;
  emergency_ = false;
  awaiting_plan_ = false;
}

void PlanFollower::issue(const agent::Command& command) {
  issued_ = command.kind;
  controller_->start(command);
}

void PlanFollower::receive(const agent::PlannerBeacon& beacon) {
  last_planner_beacon_ = std::max(last_planner_beacon_, beacon.time);
}

void PlanFollower::halt_current(double now, const char* reason) {
  if (!has_queue_ || index_ >= queue_.steps.size()) return;
  if (phase_ == Phase::perform) {
    controller_->cancel();
    end_step(now, agent::OutcomeKind::halted, reason);
    --index_;  // end_step advanced; the caller replaces the queue anyway
  } else {
    controller_->cancel();
  }
}

agent::Command PlanFollower::perform_command(const agent::QueuedStep& queued) const {
  agent::Command command;
  const model::Step& step = queued.step;
  command.target = queued.place;
  switch (step.kind) {
    case StepKind::execute: {
      const model::TaskKind kind = queued.task ? queued.task->kind : model::TaskKind::inspect;
      if (kind == model::TaskKind::monitor) {
        command.kind = CommandKind::monitor;
        command.worker = queued.task ? queued.task->worker : std::string();
      } else if (kind == model::TaskKind::deliver) {
        command.kind = CommandKind::hand_over_tool;
        command.worker = queued.task->worker;
        command.tool = queued.task->tool.value_or(std::string());
        command.duration = step.length;
      } else {
        command.kind = CommandKind::take_image;
        command.duration = step.length;
      }
      break;
    }
    case StepKind::recharge:
      command.kind = CommandKind::land_and_charge;
      command.station = step.station;
      break;
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      command.kind =
          step.kind == StepKind::pick_tool ? CommandKind::pick_tool : CommandKind::drop_tool;
      command.tool = step.tool;
      command.duration = std::max(step.end - step.start, config_.tool_handling_time);
      break;
    case StepKind::wait:
      command.kind = CommandKind::hold;
      command.station = step.station;
      break;
  }
  return command;
}

void PlanFollower::end_step(double now, agent::OutcomeKind kind, std::string reason) {
  const agent::QueuedStep& queued = queue_.steps[index_];
  double work_done = 0.0;
  if (queued.step.kind == StepKind::execute) {
    const double done = work_base_ + (now - perform_start_);
    work_done = kind == agent::OutcomeKind::success ? queued.step.length
                                                    : std::clamp(done, 0.0, queued.step.length);
  }
  outcomes_.push_back(
      agent::outcome_of(queue_, index_, config_.uav, now, kind, work_done, std::move(reason)));
  ++index_;
  phase_ = Phase::begin;
  holding_ = false;
}

void PlanFollower::begin_step(double now) {
  const agent::QueuedStep& queued = queue_.steps[index_];
  const agent::Sensors sensors = controller_->sensors();
  const double travel = model::distance(sensors.position, queued.place) / speed_;
  if (sensors.landed && now + travel < queued.step.start - kEps) {
    // Landed UAVs leave just in time (charging or waiting costs nothing on the ground).
    phase_ = Phase::depart_wait;
    hold_once();
    return;
  }
  holding_ = false;
  if (travel > 0.0) {
    agent::Command go;
    go.kind = CommandKind::go_to;
    go.target = queued.place;
    issue(go);
    phase_ = Phase::travel;
  } else {
    phase_ = Phase::pre_wait;
  }
}

void PlanFollower::start_perform(double now) {
  const agent::QueuedStep& queued = queue_.steps[index_];
  issue(perform_command(queued));
  perform_start_ = now;
  work_base_ = 0.0;
  phase_ = Phase::perform;
  holding_ = false;
}

void PlanFollower::tick(double now) {
  now_ = now;
  if (!emergency_ && now - last_planner_beacon_ > config_.planner_timeout) {
    // Emergency protocol: stop the mission, go home, land and wait for a new plan.
    halt_current(now, "planner link lost");
    emergency_ = true;
    awaiting_plan_ = true;
    has_queue_ = false;
    go_land();
    return;
  }
  if (landing_) {
    if (controller_->poll().status != CommandStatus::running && issued_ == CommandKind::go_to) {
      agent::Command hold;
      hold.kind = CommandKind::hold;
      hold.station = landing_station_;
      issue(hold);
      landing_ = false;
    }
    return;
  }
  if (emergency_ || !has_queue_) return;
  const bool silent = now - last_planner_beacon_ > config_.pause_after;
  if (silent && phase_ == Phase::perform && index_ < queue_.steps.size() &&
      discrete(queue_.steps[index_]) && controller_->poll().status == CommandStatus::running) {
    // Pause: drop the unfinished image / hand-over; it restarts when the planner is heard again.
    controller_->cancel();
    phase_ = Phase::pre_wait;
    holding_ = false;
  }
  // A few transitions may happen in one tick (arrive, start at once); bounded to stay O(1).
  for (int guard = 0; guard < 4 && index_ < queue_.steps.size(); ++guard) {
    const agent::QueuedStep& queued = queue_.steps[index_];
    switch (phase_) {
      case Phase::begin:
        begin_step(now);
        break;
      case Phase::depart_wait: {
        const double travel =
            model::distance(controller_->sensors().position, queued.place) / speed_;
        if (now + travel < queued.step.start - kEps) return;
        agent::Command go;
        go.kind = CommandKind::go_to;
        go.target = queued.place;
        issue(go);
        phase_ = Phase::travel;
        holding_ = false;
        break;
      }
      case Phase::travel: {
        const auto state = controller_->poll();
        if (state.status == CommandStatus::running) return;
        if (state.status == CommandStatus::failed) {
          end_step(now, agent::OutcomeKind::failure, state.failure_reason);
          break;
        }
        phase_ = Phase::pre_wait;
        break;
      }
      case Phase::pre_wait: {
        const bool timed = queued.step.kind != StepKind::wait;
        if ((timed && now < queued.step.start - kEps) || (silent && discrete(queued))) {
          hold_once();
          return;
        }
        start_perform(now);
        return;  // the command runs during this step
      }
      case Phase::perform: {
        const model::Step& step = queued.step;
        const auto state = controller_->poll();
        if (state.status == CommandStatus::failed) {
          end_step(now, agent::OutcomeKind::failure, state.failure_reason);
          break;
        }
        bool done = state.status == CommandStatus::succeeded;
        if (step.kind == StepKind::execute && issued_ == CommandKind::monitor) {
          done = work_base_ + (now - perform_start_) >= step.length - kEps;
        } else if (step.kind == StepKind::wait) {
          done = now >= step.end - kEps;
        }
        if (!done) return;
        if (state.status == CommandStatus::running) controller_->cancel();
        end_step(now, agent::OutcomeKind::success, {});
        break;
      }
    }
  }
  if (index_ >= queue_.steps.size() && !holding_) {
    // Queue done: land at the nearest station rather than hover (landed stays landed).
    holding_ = true;
    if (controller_->sensors().landed) {
      agent::Command hold;
      hold.kind = CommandKind::hold;
      issue(hold);
    } else {
      go_land();
    }
  }
}

void PlanFollower::hold_once() {
  if (holding_) return;
  agent::Command hold;
  hold.kind = CommandKind::hold;
  issue(hold);
  holding_ = true;
}

void PlanFollower::go_land() {
  const model::Vec3 at = controller_->sensors().position;
  model::Vec3 target = config_.home;
  landing_station_ = config_.home_station;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [id, position] : config_.stations) {
    const double d = model::distance(at, position);
    if (d < best) {
      best = d;
      target = position;
      landing_station_ = id;
    }
  }
  agent::Command go;
  go.kind = CommandKind::go_to;
  go.target = target;
  issue(go);
  landing_ = true;
}

agent::Beacon PlanFollower::beacon(double now) {
  agent::Beacon beacon;
  const agent::Sensors sensors = controller_->sensors();
  beacon.uav = config_.uav;
  beacon.time = now;
  beacon.plan_version = has_queue_ || queue_.plan_version ? queue_.plan_version : 0;
  beacon.charge = sensors.charge;
  beacon.position = sensors.position;
  beacon.tool = sensors.has_tool ? sensors.tool : std::string();
  beacon.landed = sensors.landed;
  beacon.emergency = emergency_;
  beacon.awaiting_plan = awaiting_plan_;
  beacon.bt_status = std::string(status());
  if (has_queue_ && index_ < queue_.steps.size()) {
    const auto& step = queue_.steps[index_].step;
    beacon.current_step = static_cast<int>(index_);
    beacon.current_kind = std::string(model::to_string(step.kind));
    beacon.current_task = step.task;
    if (phase_ == Phase::perform && step.kind == StepKind::execute) {
      beacon.progress = std::clamp(work_base_ + (now - perform_start_), 0.0, step.length);
    }
  } else {
    beacon.current_kind = "idle";
  }
  return beacon;
}

void PlanFollower::take_outcomes(std::vector<agent::TaskOutcome>& out) {
  for (auto& outcome : outcomes_) out.push_back(std::move(outcome));
  outcomes_.clear();
}

std::string_view PlanFollower::status() const {
  if (emergency_) return "emergency";
  if (!has_queue_ || index_ >= queue_.steps.size()) return "idle";
  return "running";
}

}  // namespace linecrew::sim
