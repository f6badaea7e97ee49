// Mission control: messages in (beacons, outcomes, crew requests), time passing (watchdog,
// held work, replans), records out.
#include "linecrew/mission/mission_control.hpp"
#include "linecrew/check/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "linecrew/io/json.hpp"
#include "mission_state.hpp"

namespace linecrew::mission {

MissionControl::Impl::Impl(model::Scenario scenario_in, MissionConfig config_in,
                           std::unique_ptr<planner::Planner> planner_in)
    : scenario(std::move(scenario_in)),
      config(std::move(config_in)),
      planner(std::move(planner_in)) {
  if (!planner) planner = planner::make_planner(config.planner);
  if (!planner) throw std::invalid_argument("mission: unknown planner " + config.planner);
  battery = &config.planner_options.battery_model();
  actions = scenario.actions;
  for (const auto& worker : scenario.world.workers)
    workers.emplace_back(worker.id, worker.position);
  for (auto& task : model::lower_tasks(scenario)) add_task(std::move(task));
  const model::FleetState initial = model::initial_state(scenario);
  uavs.resize(scenario.uavs.size());
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    const model::Uav& uav = scenario.uavs[i];
    uav_ids.emplace(uav.id, i);
    agent::Beacon& b = uavs[i].last;
    b.uav = uav.id;
    b.time = scenario.start_time;
    b.current_kind = "idle";
    b.position = uav.start_position;
    b.charge = uav.start_charge();
    if (uav.tool) b.tool = *uav.tool;
    if (const model::UavState* s = initial.find(uav.id)) b.landed = s->landed;
    uavs[i].min_charge = b.charge;
    uavs[i].issued.push_back(agent::TaskQueue{uav.id, 0, scenario.start_time, {}});
  }
}

std::optional<std::size_t> MissionControl::Impl::find(std::string_view id) const {
  const auto it = task_index.find(std::string(id));
  if (it == task_index.end()) return std::nullopt;
  return it->second;
}

bool MissionControl::Impl::counts(std::size_t task, std::size_t slot) const {
  const TaskStatus& t = tasks[task];
  if (t.task.hard_crew) return true;
  const auto& planned = extra[task].planned_slots;
  return t.slot_done[slot] > kTol || (slot < planned.size() && planned[slot]);
}

void MissionControl::Impl::credit_work(std::size_t task, std::size_t slot, double from, double to) {
  TaskStatus& t = tasks[task];
  t.slot_work[slot].add(from, to);
  t.slot_done[slot] = t.slot_work[slot].covered_prefix();
}

std::optional<UavTrack::Continuation> MissionControl::Impl::live_work(std::size_t uav) const {
  const UavTrack& track = uavs[uav];
  const agent::Beacon& b = track.last;
  if (b.current_kind != "execute" || b.progress <= 0.0 || b.current_step < 0) return std::nullopt;
  const agent::TaskQueue* q = queue_of_report(uav);
  if (!q || static_cast<std::size_t>(b.current_step) >= q->steps.size()) return std::nullopt;
  const model::Step& step = q->steps[static_cast<std::size_t>(b.current_step)].step;
  UavTrack::Continuation live{b.current_task, step.slot, step.offset, step.offset + b.progress};
  const auto& before = track.continuing;
  if (before && before->task == live.task && before->slot == live.slot &&
      live.from >= before->from - kTol && live.from <= before->to + kTol)
    live.from = before->from;
  return live;
}

double MissionControl::Impl::task_done(std::size_t task) const {
  const TaskStatus& t = tasks[task];
  double done = std::numeric_limits<double>::infinity();
  for (std::size_t slot = 0; slot < t.slot_done.size(); ++slot)
    if (counts(task, slot)) done = std::min(done, t.slot_done[slot]);
  return std::isfinite(done) ? std::min(done, t.task.duration) : 0.0;
}

void MissionControl::Impl::start(double now) {
  if (started) return;
  started = true;
  started_at = now;
  next_watchdog_check = now;
  watchdog.emplace(uavs.size(), config.watchdog_timeout, now);
}

// --- beacons ----------------------------------------------------------------------------------
const agent::TaskQueue* MissionControl::Impl::queue_of_report(std::size_t uav) const {
  const UavTrack& track = uavs[uav];
  for (const auto& q : track.issued)
    if (q.plan_version == track.last.plan_version) return &q;
  return nullptr;
}

void MissionControl::Impl::heard_back(std::size_t uav, double now) {
  say(UavWatch{now, scenario.uavs[uav].id, UavChange::back});
  release_held(static_cast<int>(uav));
  trigger(Trigger::uav_back);
  uavs[uav].resync_requested = true;  // whatever its queue was, it gets the next plan
}

void MissionControl::Impl::on_beacon(const agent::Beacon& beacon, double now) {
  start(now);
  const auto it = uav_ids.find(beacon.uav);
  if (it == uav_ids.end()) {
    say(RequestRefused{now, "beacon", beacon.uav, "unknown UAV"});
    return;
  }
  const std::size_t i = it->second;
  UavTrack& track = uavs[i];
  if (track.heard && beacon.time < track.last.time) {
    say(RequestRefused{now, "beacon", beacon.uav, "older than a beacon already heard"});
    return;
  }
  if (track.heard) {
    track.energy_used += std::max(0.0, track.last.charge - beacon.charge);
    track.distance += (beacon.position - track.last.position).norm();
  }
  track.last = beacon;
  track.heard = true;
  if (!beacon.awaiting_plan) track.answered_while_awaiting = false;
  track.min_charge = std::min(track.min_charge, beacon.charge);
  // Queues older than the one it reports are never looked up again (the latest stays).
  std::size_t first = 0;
  while (first + 1 < track.issued.size() && track.issued[first].plan_version < beacon.plan_version)
    ++first;
  track.issued.erase(track.issued.begin(), track.issued.begin() + static_cast<long>(first));
  if (beacon_records) say(BeaconHeard{now, beacon});
  if (watchdog->heard(i, now) == WatchdogChange::back) {
    heard_back(i, now);
  } else if (beacon.awaiting_plan && !track.resync_requested && !track.answered_while_awaiting &&
             beacon.plan_version >= track.answered_version) {
    // Back from its own emergency without having been declared lost: it needs a plan.
    say(UavWatch{now, beacon.uav, UavChange::reconnected});
    trigger(Trigger::uav_back);
    track.resync_requested = true;
  } else if (have_plan && beacon.plan_version < track.issued.back().plan_version &&
             (!beacon.awaiting_plan || beacon.plan_version < track.answered_version)) {
    // Its queue was lost in a drop-out (or is still on its way): send it again.
    agent::TaskQueue again = track.issued.back();
    say(QueueIssued{now, std::move(again)});
  }
  check_battery(i, beacon, now);
}

// --- outcomes ---------------------------------------------------------------------------------
void MissionControl::Impl::on_outcome(const agent::TaskOutcome& outcome, double now) {
  start(now);
  const auto it = uav_ids.find(outcome.uav);
  OutcomeUse use = OutcomeUse::counted;
  if (it != uav_ids.end()) {
    UavTrack& track = uavs[it->second];
    const auto key = std::make_tuple(outcome.plan_version, outcome.step_index,
                                     static_cast<int>(outcome.outcome), outcome.time);
    if (!track.seen.insert(key).second) {
      use = OutcomeUse::duplicate;
    } else if (outcome.plan_version < track.counted_version) {
      use = OutcomeUse::stale;
    } else {
      track.counted_version = outcome.plan_version;
    }
  }
  // The record of hearing it comes before what it causes (a task closed, a trigger).
  say(OutcomeHeard{now, outcome, use});
  const std::size_t heard = records.size() - 1;
  if (use != OutcomeUse::counted) return;
  // An outcome naming an unknown UAV is still work done: it is credited.
  use = credit(outcome, now);
  std::get<OutcomeHeard>(records[heard]).use = use;
  if (use == OutcomeUse::unknown_task) orphans.push_back(outcome);
}

OutcomeUse MissionControl::Impl::credit(const agent::TaskOutcome& outcome, double now) {
  if (outcome.step_kind != model::StepKind::execute) return OutcomeUse::not_execute;
  const auto index = find(outcome.task);
  if (!index) return OutcomeUse::unknown_task;
  TaskStatus& t = tasks[*index];
  if (t.state != TaskState::open) return OutcomeUse::closed_task;
  const auto slot = static_cast<std::size_t>(std::max(0, outcome.slot));
  if (slot >= t.slot_done.size()) return OutcomeUse::bad_slot;
  if (outcome.outcome == agent::OutcomeKind::failure) {
    ++t.failures;
    if (t.failures > config.retry_limit)
      close_task(*index, TaskState::failed,
                 outcome.reason.empty() ? "failed at the controller" : outcome.reason, now, 0.0);
    trigger(Trigger::task_failed);
    return OutcomeUse::counted;
  }
  // The interval this outcome completed: from where the agent's uninterrupted run began (a
  // step a plan re-based continues work done under an earlier queue; a restarted planner
  // never saw that queue). The run this mission control remembers from beacons is the same
  // run as it saw it; the outcome is credited from the earlier of the two.
  double from = outcome.offset;
  if (outcome.run_from && *outcome.run_from < from) from = std::max(0.0, *outcome.run_from);
  if (const auto u = uav_ids.find(outcome.uav); u != uav_ids.end()) {
    auto& continuing = uavs[u->second].continuing;
    if (continuing && continuing->task == outcome.task && continuing->slot == outcome.slot &&
        outcome.offset >= continuing->from - kTol && outcome.offset <= continuing->to + kTol) {
      from = std::min(from, continuing->from);
      continuing.reset();
    }
  }
  credit_work(*index, slot, from, outcome.offset + outcome.work_done);
  if (outcome.outcome == agent::OutcomeKind::success &&
      check::work_finished(task_done(*index), t.task.duration)) {
    close_task(*index, TaskState::done, {}, now, outcome.time);
    if (config.replan_on_task_finished) trigger(Trigger::task_finished);
  }
  return OutcomeUse::counted;
}

// --- time -------------------------------------------------------------------------------------
void MissionControl::Impl::tick(double now) {
  start(now);
  if (now >= next_watchdog_check - kTol) {
    check_watchdog(now);
    ++watchdog_checks;
    if (config.watchdog_period > 0.0) {
      const double periods = std::floor((now - started_at) / config.watchdog_period + kTol);
      next_watchdog_check = started_at + (periods + 1.0) * config.watchdog_period;
    }
  }
  release_expired_holds(now);
  if (!have_plan) {
    bool all_heard = true;
    for (const auto& u : uavs) all_heard = all_heard && u.heard;
    if (!all_heard && now < started_at + config.startup_wait - kTol) return;
    pending.insert(pending.begin(), Trigger::initial);
  }
  if (!pending.empty()) replan(now);
}

void MissionControl::Impl::check_watchdog(double now) {
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (watchdog->check(i, now) != WatchdogChange::lost) continue;
    say(UavWatch{now, scenario.uavs[i].id, UavChange::lost});
    lost_since_plan.push_back(scenario.uavs[i].id);
    hold_unconfirmed(i, now);
    trigger(Trigger::uav_lost);
  }
}

void MissionControl::Impl::release_expired_holds(double now) {
  if (!any_held) return;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    TaskExtra& x = extra[k];
    if (x.held_by < 0 || now < x.held_until) continue;
    x.held_by = -1;
    x.held_until = kNever;
    tasks[k].held = false;
    if (tasks[k].state == TaskState::open) trigger(Trigger::work_released);
  }
}

void MissionControl::Impl::release_held(int uav) {
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (extra[k].held_by != uav) continue;
    extra[k].held_by = -1;
    extra[k].held_until = kNever;
    tasks[k].held = false;
  }
}

/// The lost UAV may have finished its discrete task unheard (it was close to the end when last
/// heard): hold the task back instead of giving it to another UAV at once.
void MissionControl::Impl::hold_unconfirmed(std::size_t i, double now) {
  const agent::Beacon& b = uavs[i].last;
  const agent::TaskQueue* q = queue_of_report(i);
  if (!q || b.current_kind != "execute" || b.progress <= 0.0) return;
  if (b.current_step < 0 || static_cast<std::size_t>(b.current_step) >= q->steps.size()) return;
  const auto task = find(b.current_task);
  if (!task || tasks[*task].state != TaskState::open ||
      tasks[*task].task.kind == model::TaskKind::monitor)
    return;
  const double length = q->steps[static_cast<std::size_t>(b.current_step)].step.length;
  if (length - b.progress > config.unconfirmed_window) return;
  extra[*task].held_until = now + config.unconfirmed_hold;
  extra[*task].held_by = static_cast<int>(i);
  tasks[*task].held = true;
  any_held = true;
}

// --- the public face --------------------------------------------------------------------------
namespace {
/// A scenario built in code is held to the loader's rules where it enters mission control
/// (bounds, references, finite numbers: io::check_scenario), once; a loaded one already was.
model::Scenario checked(model::Scenario scenario, const MissionConfig& config) {
  if (!config.scenario_checked) io::check_scenario(scenario);
  return scenario;
}
}  // namespace

MissionControl::MissionControl(model::Scenario scenario, MissionConfig config,
                               std::unique_ptr<planner::Planner> planner)
    : impl_(std::make_unique<Impl>(checked(std::move(scenario), config), std::move(config),
                                   std::move(planner))) {}
MissionControl::~MissionControl() = default;
MissionControl::MissionControl(MissionControl&&) noexcept = default;
MissionControl& MissionControl::operator=(MissionControl&&) noexcept = default;

void MissionControl::receive(const agent::Beacon& beacon, double now) {
  impl_->on_beacon(beacon, now);
}
void MissionControl::receive(const agent::TaskOutcome& outcome, double now) {
  impl_->on_outcome(outcome, now);
}
void MissionControl::receive(const CrewRequest& request, double now) {
  impl_->start(now);
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, CancelAction>) {
          impl_->cancel_action(r.action, now);
        } else {
          impl_->apply_action(r.action, std::is_same_v<T, UpdateAction>, now);
        }
      },
      request);
}
void MissionControl::receive(const WorkerReport& report, double now) {
  impl_->start(now);
  for (auto& [id, position] : impl_->workers)
    if (id == report.worker) {
      position = report.position;
      return;
    }
  impl_->say(RequestRefused{now, "worker_report", report.worker, "unknown worker"});
}
void MissionControl::set_state_query(StateQuery query) {
  impl_->query = std::move(query);
}
void MissionControl::set_validate_plans(bool on) {
  impl_->config.validate_plans = on;
}
void MissionControl::set_beacon_records(bool on) {
  impl_->beacon_records = on;
}
void MissionControl::tick(double now) {
  impl_->tick(now);
}

std::vector<MissionRecord> MissionControl::take_records() {
  std::vector<MissionRecord> out;
  out.swap(impl_->records);
  return out;
}
agent::PlannerBeacon MissionControl::planner_beacon(double now) const {
  return {now, impl_->plan.version};
}

const model::Scenario& MissionControl::scenario() const {
  return impl_->scenario;
}
const MissionConfig& MissionControl::config() const {
  return impl_->config;
}
const model::Plan& MissionControl::plan() const {
  return impl_->plan;
}
bool MissionControl::has_plan() const {
  return impl_->have_plan;
}
const std::vector<ReplanRecord>& MissionControl::replans() const {
  return impl_->replans;
}
const std::vector<TaskStatus>& MissionControl::tasks() const {
  return impl_->tasks;
}
const TaskStatus* MissionControl::find_task(std::string_view id) const {
  const auto k = impl_->find(id);
  return k ? &impl_->tasks[*k] : nullptr;
}
bool MissionControl::work_left() const {
  if (!impl_->pending.empty() || !impl_->have_plan) return true;
  for (const auto& t : impl_->tasks)
    if (t.state == TaskState::open && !t.unassignable) return true;
  return false;
}
std::optional<std::size_t> MissionControl::uav_index(std::string_view id) const {
  const auto it = impl_->uav_ids.find(std::string(id));
  if (it == impl_->uav_ids.end()) return std::nullopt;
  return it->second;
}
const agent::Beacon& MissionControl::last_report(std::size_t uav) const {
  return impl_->uavs.at(uav).last;
}
bool MissionControl::lost(std::size_t uav) const {
  return impl_->watchdog && impl_->watchdog->lost(uav);
}
const agent::TaskQueue& MissionControl::latest_queue(std::size_t uav) const {
  return impl_->uavs.at(uav).issued.back();
}
model::Problem MissionControl::problem(double now) const {
  return impl_->build_problem(now);
}

}  // namespace linecrew::mission
