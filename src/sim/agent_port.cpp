// The plan follower: a minimal agent that runs its queue exactly as plans are meant to run.
#include "linecrew/sim/agent_port.hpp"
#include "linecrew/check/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "linecrew/agent/timed_work.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::sim {
namespace {
using agent::CommandKind;
using agent::CommandStatus;
using model::StepKind;
constexpr double kEps = check::kTolerance;
}  // namespace

PlanFollower::PlanFollower(FollowerConfig config, agent::Controller& controller, double speed)
    : config_(std::move(config)), controller_(&controller), speed_(speed) {
  outcomes_.reserve(4);
  if (config_.battery && speed_ > 0.0) {
    model::Uav uav;
    uav.id = config_.uav;
    uav.speed = speed_;
    uav.battery = *config_.battery;
    std::vector<agent::StationPlace> stations = config_.stations;
    if (stations.empty()) stations.emplace_back(config_.home_station, config_.home);
    margin_.emplace(std::move(uav), std::move(stations), config_.tool_handling_time,
                    config_.battery_model);
  }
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
  fc.arrival_tolerance = std::max(2.0 * config.arrival_tolerance, 1e-3);
  fc.battery = uav.battery;
  fc.battery_model = &config.mission.planner_options.battery_model();
  return fc;
}

void PlanFollower::receive(const agent::TaskQueue& queue) {
  if (queue.uav != config_.uav) return;
  if (has_queue_ && queue.plan_version < queue_.plan_version) return;  // stale
  const bool performing = has_queue_ && index_ < queue_.steps.size() && phase_ == Phase::perform;
  // Work the new plan starts only later is not continued: until then the plan gives the UAV a
  // hover, not work, and the energy for nothing more.
  const bool now_in_plan = !queue.steps.empty() && queue.steps.front().step.start <= now_ + kEps;
  if (performing && now_in_plan && same_work(queue_.steps[index_], queue.steps.front())) {
    // Work in progress continues: keep the running command, re-base the work counter.
    const auto& old_step = queue_.steps[index_].step;
    const double reached = old_step.offset + work_base_ + (now_ - perform_start_);
    const double new_offset = queue.steps.front().step.offset;
    work_base_ = reached - new_offset - (now_ - perform_start_);
    // A new offset that also counts other UAVs' work (a relay member's late report) asks for
    // `length` more seconds from now: progress restarts at zero rather than going negative.
    work_base_ = std::max(work_base_, -(now_ - perform_start_));
    run_from_ = agent::continued_run(run_from_, reached, new_offset).value_or(new_offset);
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
        command.duration = step.length;  // ends at its exact time within the step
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
  const bool performed = phase_ == Phase::perform;
  outcomes_.push_back(agent::outcome_of(queue_, index_, config_.uav, now, kind, work_done,
                                        std::move(reason),
                                        performed ? std::optional(run_from_) : std::nullopt));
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
  agent::Command command = perform_command(queued);
  // An airborne wait ends at its planned end within its step, as a hold before a start does.
  if (queued.step.kind == StepKind::wait && queued.step.station.empty())
    command.duration = std::max(0.0, queued.step.end - now);
  commanded_ = command.duration;
  timed_end_ = now + command.duration;
  issue(command);
  perform_start_ = now;
  work_base_ = 0.0;
  run_from_ = queued.step.offset;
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
  if (margin_ && !(margin_reported_any_ && margin_reported_ == queue_.plan_version) &&
      margin_short(now, silent)) {
    battery_emergency(now);
    return;
  }
  if (silent && phase_ == Phase::perform && index_ < queue_.steps.size() &&
      discrete(queue_.steps[index_]) && controller_->poll().status == CommandStatus::running) {
    // Pause: drop the unfinished image / hand-over; it restarts when the planner is heard again.
    controller_->cancel();
    phase_ = Phase::pre_wait;
    holding_ = false;
  }
  run_steps(now, silent);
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

void PlanFollower::run_steps(double now, bool silent) {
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
          // Until the start (the controller ends a timed hold on time within its step).
          hold_once(silent && discrete(queued) ? 0.0 : queued.step.start - now);
          return;
        }
        start_perform(now);
        return;  // the command runs during this step
      }
      case Phase::perform:
        if (!perform(now)) return;
        break;
    }
  }
}

bool PlanFollower::perform(double now) {
  const agent::QueuedStep& queued = queue_.steps[index_];
  const model::Step& step = queued.step;
  if (issued_ == CommandKind::hand_over_tool) {
    // The controller follows a worker who walks away; the plan gave neither the time nor the
    // energy for that: bounded in distance and time.
    const double away = model::distance(controller_->sensors().position, queued.place);
    const double lasted = now - perform_start_;
    if (away > config_.max_chase_distance || lasted > commanded_ + config_.max_chase_time) {
      controller_->cancel();
      end_step(now, agent::OutcomeKind::failure,
               "hand-over: worker out of reach (" + std::to_string(away) +
                   " m from the planned place after " + std::to_string(lasted) + " s)");
      return true;
    }
  }
  const auto state = controller_->poll();
  if (state.status == CommandStatus::failed) {
    end_step(now, agent::OutcomeKind::failure, state.failure_reason);
    return true;
  }
  bool done = state.status == CommandStatus::succeeded;
  if (step.kind == StepKind::execute &&
      (issued_ == CommandKind::monitor || issued_ == CommandKind::take_image)) {
    // Timed work (a monitor, an image) ends itself at its exact time; a new queue that asks
    // for another amount of work re-times it (an image with none left is taken at once).
    const agent::TimedWork work =
        agent::timed_work(now, step.length, work_base_ + (now - perform_start_));
    done = done || (issued_ == CommandKind::monitor && work.left <= kEps);
    if (!done && state.status == CommandStatus::running && work.moved_from(timed_end_)) {
      agent::Command command = perform_command(queued);
      command.duration = std::max(0.0, work.left);
      timed_end_ = work.end;
      issue(command);
    }
  } else if (step.kind == StepKind::wait) {
    done = done || now >= step.end - kEps;
  }
  if (!done) return false;
  if (state.status == CommandStatus::running) controller_->cancel();
  end_step(now, agent::OutcomeKind::success, {});
  return true;
}

double PlanFollower::queue_slack(double now) const {
  const agent::Sensors s = controller_->sensors();
  agent::MarginState state;
  state.position = s.position;
  state.charge = s.charge;
  state.landed = s.landed;
  state.time = now;
  if (phase_ == Phase::perform)
    state.work_done = std::max(0.0, work_base_ + (now - perform_start_));
  const auto steps = std::span<const agent::QueuedStep>(queue_.steps).subspan(index_);
  return margin_->walk(state, steps).slack;
}

bool PlanFollower::margin_short(double now, bool silent) const {
  const agent::Sensors s = controller_->sensors();
  if (s.landed || index_ >= queue_.steps.size()) return false;
  const agent::QueuedStep& queued = queue_.steps[index_];
  const double noise = config_.margin_noise * config_.battery->capacity;
  const bool away = model::distance(s.position, queued.place) > config_.arrival_tolerance;
  if (queued.step.kind == StepKind::recharge) {
    // On the way to a planned recharge the UAV does the right thing, unless that station is
    // out of reach and the nearest one is not.
    const agent::StationPlace* nearest = margin_->nearest_station(s.position);
    return nearest && away && margin_->out_of_reach(s.position, s.charge, queued.place) &&
           !margin_->out_of_reach(s.position, s.charge, nearest->second);
  }
  // The safety net: reserve + the flight to the nearest station no longer covered.
  if (margin_->margin(s.position, s.charge) < -noise) return true;
  // Energy the plan did not give: a monitor past its fragment's end or following its worker, a
  // hand-over chasing its worker, a hover while the planner is silent.
  bool unplanned = false;
  if (phase_ == Phase::perform && queued.step.kind == StepKind::execute) {
    if (issued_ == CommandKind::monitor) unplanned = away || now > queued.step.end + kEps;
    if (issued_ == CommandKind::hand_over_tool) unplanned = away;
  } else if (phase_ == Phase::pre_wait && silent && discrete(queued)) {
    unplanned = true;
  }
  return unplanned && queue_slack(now) < -noise;
}

void PlanFollower::battery_emergency(double now) {
  margin_reported_ = queue_.plan_version;
  margin_reported_any_ = true;
  const bool performing = phase_ == Phase::perform;
  halt_current(now, "battery critical");
  // The rest of the queue's work is taken away too: the planner hears of it at once.
  for (std::size_t k = index_ + (performing ? 1 : 0); k < queue_.steps.size(); ++k) {
    if (queue_.steps[k].step.kind != StepKind::execute) continue;
    outcomes_.push_back(agent::outcome_of(queue_, k, config_.uav, now, agent::OutcomeKind::halted,
                                          0.0, "battery critical"));
  }
  emergency_ = true;
  awaiting_plan_ = true;
  has_queue_ = false;
  go_land();
}

void PlanFollower::hold_once(double duration) {
  if (holding_) return;
  agent::Command hold;
  hold.kind = CommandKind::hold;
  hold.duration = duration;
  issue(hold);
  holding_ = true;
}

void PlanFollower::go_land() {
  const agent::Sensors sensors = controller_->sensors();
  const model::Vec3 at = sensors.position;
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
  if (margin_ && !sensors.landed && model::distance(at, target) > config_.arrival_tolerance &&
      margin_->out_of_reach(at, sensors.charge, target)) {
    // It would fall out of the sky on the way: land where it is (nothing to charge from).
    agent::Command land;
    land.kind = CommandKind::land;
    land.target = at;
    issue(land);
    landing_ = false;
    return;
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
