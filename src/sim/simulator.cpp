// The deterministic fleet simulator: world stepping, message passing with drop-outs, the
// planner ↔ agent loop with the paper's replan triggers, metrics and traces.
#include "linecrew/sim/simulator.hpp"

#include "linecrew/sim/behavior_tree_agent.hpp"
#include "linecrew/sim/events_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/model/lowering.hpp"

namespace linecrew::sim {
namespace {
constexpr double kTol = 1e-6;
constexpr double kNever = -std::numeric_limits<double>::infinity();

// Local names: agent's to_string lives in the agent library part, which the simulator does not
// need.
std::string_view command_name(agent::CommandKind kind) {
  static constexpr std::string_view names[] = {"go_to",           "take_image", "monitor",
                                               "pick_tool",       "drop_tool",  "hand_over_tool",
                                               "land_and_charge", "hold"};
  return names[static_cast<int>(kind)];
}
std::string_view outcome_name(agent::OutcomeKind kind) {
  static constexpr std::string_view names[] = {"success", "failure", "halted"};
  return names[static_cast<int>(kind)];
}

double round6(double v) {
  return std::round(v * 1e6) / 1e6;
}
double round3(double v) {
  return std::round(v * 1e3) / 1e3;
}

/// Battery rates scaled by a drain factor: what the planner knows of a faulty UAV.
model::Uav scaled(model::Uav uav, double factor) {
  uav.battery.travel_rate *= factor;
  uav.battery.hover_rate *= factor;
  uav.battery.work_rate *= factor;
  return uav;
}
}  // namespace

std::string_view to_string(Trigger trigger) {
  switch (trigger) {
    case Trigger::initial:
      return "initial";
    case Trigger::task_finished:
      return "task_finished";
    case Trigger::task_failed:
      return "task_failed";
    case Trigger::new_action:
      return "new_action";
    case Trigger::action_updated:
      return "action_updated";
    case Trigger::action_cancelled:
      return "action_cancelled";
    case Trigger::uav_lost:
      return "uav_lost";
    case Trigger::uav_back:
      return "uav_back";
    case Trigger::battery_fault:
      return "battery_fault";
    case Trigger::work_released:
      return "work_released";
  }
  return "unknown";
}

class Simulator::Impl {
 public:
  enum class State { open, done, failed, cancelled };

  /// The simulator's (planner side) record of one requested task.
  struct TaskRecord {
    model::Task task;
    State state = State::open;
    std::string reason;
    bool unassignable = false;  // listed unassignable by the plan in force
    std::string unassignable_reason;
    double finished_at = 0.0;
    int images = 0;
    int failures = 0;
    std::vector<double> slot_done;  // credited work offset reached per crew slot
    bool started = false;
    double monitor_gap = 0.0;
    model::Vec3 worker_at_lowering = model::Vec3::Zero();
    double held_until = kNever;  // unconfirmed work of a lost UAV: not planned before this
    int held_by = -1;
  };

  /// One UAV's agent, controller, link and what the planner knows of it.
  struct UavLink {
    std::unique_ptr<SimulatedController> controller;
    std::unique_ptr<AgentPort> agent;
    double down_until = kNever;
    bool failed = false;         // permanent failure injected (or depleted)
    agent::Beacon last;          // last beacon the planner received
    agent::TaskQueue queue;      // last queue the planner built for it
    agent::TaskQueue delivered;  // last queue that reached it (what its beacons refer to)
    bool queue_delivered = false;
    bool resync_requested = false;
    double known_factor = 1.0;  // drain factor the planner plans with
    bool faulted = false;       // got an injected battery fault
    std::uint64_t battery_checked_version = 0;
    std::vector<std::pair<double, double>> profile;  // planned (time, charge)
    std::vector<double> recharge_ends;               // planned recharge end times
    std::vector<agent::TaskOutcome> outbox;          // outcomes waiting for the link
  };

  Impl(model::Scenario scenario, EventTimeline events, SimConfig config,
       std::unique_ptr<planner::Planner> planner, TraceSink* trace, AgentFactory factory)
      : scenario_(std::move(scenario)),
        events_(std::move(events)),
        config_(std::move(config)),
        planner_(std::move(planner)),
        trace_(trace),
        watchdog_(scenario_.uavs.size(), config_.watchdog_timeout, scenario_.start_time) {
    if (!(config_.dt > 0.0)) throw std::invalid_argument("sim: dt must be > 0");
    if (!planner_) planner_ = planner::make_planner(config_.planner);
    if (!planner_) throw std::invalid_argument("sim: unknown planner " + config_.planner);
    events_.sort();
    // An event naming something the scenario lacks would otherwise be skipped in silence.
    check_event_references(scenario_, events_);
    battery_ = &config_.planner_options.battery_model();
    world_ = WorldState::from_scenario(scenario_, *battery_);
    control_every_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(config_.control_period / config_.dt)));
    beacon_every_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(config_.beacon_period / config_.dt)));
    state_every_ = config_.trace_state_period <= 0.0
                       ? 1
                       : std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(
                                                        config_.trace_state_period / config_.dt)));
    actions_ = scenario_.actions;
    for (const auto& task : model::lower_tasks(scenario_)) add_task(task);
    links_.resize(scenario_.uavs.size());
    for (std::size_t i = 0; i < scenario_.uavs.size(); ++i) {
      const model::Uav& uav = scenario_.uavs[i];
      UavLink& link = links_[i];
      link.controller = std::make_unique<SimulatedController>(world_, i, config_.arrival_tolerance);
      if (factory) {
        link.agent = factory(uav, *link.controller, scenario_, config_);
      } else if (config_.agent == AgentKind::behavior_tree) {
        link.agent = std::make_unique<BehaviorTreeAgent>(
            behavior_tree_agent_config(uav, scenario_, config_), *link.controller);
      } else {
        link.agent = std::make_unique<PlanFollower>(follower_config(uav, scenario_, config_),
                                                    *link.controller, uav.speed);
      }
      link.last = link.agent->beacon(scenario_.start_time);
    }
    agent::PlannerBeacon hello{scenario_.start_time, 0};
    for (auto& link : links_) link.agent->receive(hello);
    outcomes_.reserve(16);
  }

  // ---------------------------------------------------------------------------------------
  double now() const { return scenario_.start_time + static_cast<double>(step_) * config_.dt; }
  bool link_up(std::size_t i, double now) const {
    return !links_[i].failed && now >= links_[i].down_until - kTol;
  }

  void add_task(model::Task task) {
    TaskRecord record;
    record.slot_done.assign(static_cast<std::size_t>(std::max(1, task.crew_size)), 0.0);
    if (!task.worker.empty()) {
      if (const model::Worker* w = scenario_.world.find_worker(task.worker))
        record.worker_at_lowering = w->position;
      const int wi = world_.worker_index(task.worker);
      if (wi >= 0)
        record.worker_at_lowering = world_.workers[static_cast<std::size_t>(wi)].position;
    }
    record.task = std::move(task);
    index_[record.task.id] = tasks_.size();
    tasks_.push_back(std::move(record));
  }

  TaskRecord* find_task(const std::string& id) {
    const auto it = index_.find(id);
    return it == index_.end() ? nullptr : &tasks_[it->second];
  }

  double task_done(const TaskRecord& r) const {
    double done = std::numeric_limits<double>::infinity();
    for (double d : r.slot_done) done = std::min(done, d);
    return std::min(done, r.task.duration);
  }

  void trigger(Trigger t) { pending_.push_back(t); }

  void close_task(TaskRecord& r, State state, std::string reason, double now) {
    r.state = state;
    r.reason = std::move(reason);
    if (state == State::done) r.finished_at = now;
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now)).field("type", "task").field("task", r.task.id);
      line_.field("fate", state == State::done     ? "done"
                          : state == State::failed ? "failed"
                                                   : "cancelled");
      if (!r.reason.empty()) line_.field("reason", r.reason);
      emit();
    }
  }

  // --- trace helpers ------------------------------------------------------------------------
  bool tracing() const { return trace_ != nullptr; }
  void emit() { trace_->write_line(line_.finish()); }

  // --- events --------------------------------------------------------------------------------
  model::World current_world() const {
    model::World world = scenario_.world;
    for (auto& worker : world.workers) {
      const int wi = world_.worker_index(worker.id);
      if (wi >= 0) worker.position = world_.workers[static_cast<std::size_t>(wi)].position;
    }
    return world;
  }

  void apply_action(model::Action action, bool update, double now) {
    auto existing = std::find_if(actions_.begin(), actions_.end(),
                                 [&](const model::Action& a) { return a.id == action.id; });
    if (existing == actions_.end()) {
      action.arrival_time = std::max(action.arrival_time, now);
      actions_.push_back(action);
    } else {
      action.arrival_time = existing->arrival_time;  // work may already have started
      *existing = action;
    }
    std::vector<model::Task> lowered = model::lower(action, current_world());
    std::vector<bool> kept(lowered.size(), false);
    for (auto& record : tasks_) {
      if (record.task.action_id != action.id || record.state != State::open) continue;
      auto it = std::find_if(lowered.begin(), lowered.end(),
                             [&](const model::Task& t) { return t.id == record.task.id; });
      if (it == lowered.end()) {
        close_task(record, State::cancelled, "removed by an update of its action", now);
        continue;
      }
      kept[static_cast<std::size_t>(it - lowered.begin())] = true;
      // The updated definition replaces the open task; finished work is kept (clipped).
      record.task = *it;
      record.slot_done.resize(static_cast<std::size_t>(std::max(1, it->crew_size)), 0.0);
      for (double& d : record.slot_done) d = std::min(d, it->duration);
    }
    for (std::size_t k = 0; k < lowered.size(); ++k) {
      if (kept[k]) continue;
      if (TaskRecord* old = find_task(lowered[k].id)) {
        (void)old;  // finished under the same id: keep it finished
        continue;
      }
      add_task(lowered[k]);
    }
    trigger(update && existing != actions_.end() ? Trigger::action_updated : Trigger::new_action);
  }

  std::vector<model::Vec3> task_places(const std::string& id) {
    std::vector<model::Vec3> places;
    if (TaskRecord* r = find_task(id)) {
      if (r->task.viewpoints.empty()) places.push_back(r->task.position);
      for (const auto& v : r->task.viewpoints) places.push_back(v);
      if (places.empty()) places.push_back(r->task.position);
    } else {
      places.push_back(
          model::Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));  // never matches
    }
    return places;
  }

  void apply_event(const Event& event, double now) {
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now)).field("type", "event").field("kind", to_string(event.kind()));
    }
    std::visit(
        [&](const auto& body) {
          using T = std::decay_t<decltype(body)>;
          if constexpr (std::is_same_v<T, NewAction>) {
            if (tracing()) line_.field("action", body.action.id);
            apply_action(body.action, false, now);
          } else if constexpr (std::is_same_v<T, UpdateAction>) {
            if (tracing()) line_.field("action", body.action.id);
            apply_action(body.action, true, now);
          } else if constexpr (std::is_same_v<T, CancelAction>) {
            if (tracing()) line_.field("action", body.action);
            for (auto& r : tasks_)
              if (r.task.action_id == body.action && r.state == State::open)
                close_task(r, State::cancelled, "action cancelled", now);
            std::erase_if(actions_, [&](const model::Action& a) { return a.id == body.action; });
            trigger(Trigger::action_cancelled);
          } else {
            const int ui = world_.uav_index(body_uav(body));
            if (tracing())
              line_.field(std::is_same_v<T, WorkerMove> ? "worker" : "uav", body_uav(body));
            if constexpr (std::is_same_v<T, WorkerMove>) {
              const int wi = world_.worker_index(body.worker);
              if (wi >= 0) {
                WorkerBody& w = world_.workers[static_cast<std::size_t>(wi)];
                w.path = body.path;
                w.next = 0;
                w.speed = body.speed;
              }
            } else if (ui >= 0) {
              const auto u = static_cast<std::size_t>(ui);
              UavBody& b = world_.uavs[u];
              UavLink& link = links_[u];
              if constexpr (std::is_same_v<T, BatteryDrop>) {
                b.charge -= body.amount;
                b.fault_energy += body.amount;
                b.min_charge = std::min(b.min_charge, b.charge);
                link.faulted = true;
                if (b.charge <= 0.0 && !b.landed && b.alive) {
                  b.depleted = true;
                  link.controller->fail_permanently();
                  link.failed = true;
                }
              } else if constexpr (std::is_same_v<T, DrainFactor>) {
                b.drain_factor *= body.factor;
                link.faulted = true;
              } else if constexpr (std::is_same_v<T, CommDropout>) {
                link.down_until = std::max(link.down_until, body.until);
              } else if constexpr (std::is_same_v<T, UavFailure>) {
                link.controller->fail_permanently();
                link.failed = true;
              } else if constexpr (std::is_same_v<T, TaskFailure>) {
                link.controller->arm_failure(
                    body.task.empty() ? std::vector<model::Vec3>{} : task_places(body.task),
                    body.reason);
              }
            }
          }
        },
        event.body);
    if (tracing()) emit();
  }

  template <typename T>
  static const std::string& body_uav(const T& body) {
    if constexpr (std::is_same_v<T, WorkerMove>) {
      return body.worker;
    } else {
      return body.uav;
    }
  }

  // --- messages: planner side ------------------------------------------------------------------
  void deliver_queue(std::size_t i, double now) {
    UavLink& link = links_[i];
    const bool up = link_up(i, now);
    if (up) {
      link.agent->receive(link.queue);
      link.delivered = link.queue;
      link.queue_delivered = true;
      link.resync_requested = false;
      ++summary_.messages;
    } else {
      ++summary_.messages_dropped;
    }
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now)).field("type", "queue").field("uav", scenario_.uavs[i].id);
      line_.field("version", link.queue.plan_version)
          .field("steps", static_cast<std::uint64_t>(link.queue.steps.size()));
      line_.field("delivered", up);
      emit();
    }
  }

  void receive_beacon(std::size_t i, const agent::Beacon& beacon, double now) {
    UavLink& link = links_[i];
    link.last = beacon;
    ++summary_.messages;
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now))
          .field("type", "beacon")
          .field("uav", beacon.uav)
          .field("version", beacon.plan_version);
      line_.field("step", beacon.current_step)
          .field("kind", beacon.current_kind)
          .field("task", beacon.current_task);
      line_.field("charge", round3(beacon.charge)).field("bt", beacon.bt_status);
      if (beacon.emergency) line_.field("emergency", true);
      emit();
    }
    if (watchdog_.heard(i, now) == WatchdogChange::back) {
      trace_watchdog("uav_back", i, now);
      release_held(static_cast<int>(i));
      trigger(Trigger::uav_back);
      link.resync_requested = true;
    } else if (beacon.awaiting_plan && !link.resync_requested) {
      // Back from its own emergency without having been declared lost: it needs a plan.
      trace_watchdog("uav_reconnected", i, now);
      trigger(Trigger::uav_back);
      link.resync_requested = true;
    } else if (!beacon.awaiting_plan && beacon.plan_version < plan_.version &&
               link.queue.plan_version == plan_.version && have_plan_) {
      deliver_queue(i, now);  // its queue was lost in a drop-out: send it again
    }
    check_battery(i, beacon, now);
  }

  void release_held(int uav) {
    for (auto& r : tasks_)
      if (r.held_by == uav) {
        r.held_by = -1;
        r.held_until = kNever;
      }
  }

  /// The lost UAV may have finished its discrete task unheard (it was close to the end when last
  /// heard): hold the task back instead of giving it to another UAV at once.
  void hold_unconfirmed(std::size_t i, double now) {
    const agent::Beacon& b = links_[i].last;
    const agent::TaskQueue& q = links_[i].delivered;
    if (b.current_kind != "execute" || b.progress <= 0.0 || b.plan_version != q.plan_version)
      return;
    if (b.current_step < 0 || static_cast<std::size_t>(b.current_step) >= q.steps.size()) return;
    TaskRecord* r = find_task(b.current_task);
    if (!r || r->state != State::open || r->task.kind == model::TaskKind::monitor) return;
    const double length = q.steps[static_cast<std::size_t>(b.current_step)].step.length;
    if (length - b.progress > config_.pause_after + config_.beacon_period + config_.dt) return;
    r->held_until = now + config_.unconfirmed_hold;
    r->held_by = static_cast<int>(i);
    any_held_ = true;
  }

  void trace_watchdog(const char* what, std::size_t i, double now) {
    if (!tracing()) return;
    line_.clear();
    line_.field("t", round6(now)).field("type", what).field("uav", scenario_.uavs[i].id);
    emit();
  }

  double planned_charge(const UavLink& link, double t) const {
    const auto& p = link.profile;
    if (p.empty()) return std::numeric_limits<double>::quiet_NaN();
    if (t <= p.front().first) return p.front().second;
    if (t >= p.back().first) return p.back().second;
    auto it = std::upper_bound(p.begin(), p.end(), t,
                               [](double v, const auto& e) { return v < e.first; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    if (b.first - a.first <= kTol) return b.second;
    return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
  }

  /// The paper's battery trigger: the charge reported is short of the plan by more than the
  /// noise margin, and what the plan still needs before its next recharge would cross the reserve.
  void check_battery(std::size_t i, const agent::Beacon& beacon, double now) {
    UavLink& link = links_[i];
    // Only airborne, within the plan's span: landed UAVs use nothing, and after its last step a
    // UAV flies to a station, which the plan does not describe.
    if (!have_plan_ || link.battery_checked_version == plan_.version || link.profile.empty() ||
        beacon.landed || now > link.profile.back().first)
      return;
    const model::Uav& uav = scenario_.uavs[i];
    const double expected = planned_charge(link, now);
    const double shortfall = expected - beacon.charge;
    if (!(shortfall > config_.battery_margin * uav.battery.capacity)) return;
    const double factor = world_.uavs[i].drain_factor / link.known_factor;
    double next_recharge = std::numeric_limits<double>::infinity();
    for (double e : link.recharge_ends)
      if (e > now) {
        next_recharge = e;
        break;
      }
    double lowest = beacon.charge;
    for (const auto& [t, c] : link.profile) {
      if (t < now || t > next_recharge) continue;
      lowest = std::min(lowest, beacon.charge - factor * (expected - c));
    }
    if (lowest >= uav.battery.reserve - kTol) return;
    link.battery_checked_version = plan_.version;
    link.known_factor = world_.uavs[i].drain_factor;  // the BMS reports its measured drain
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now)).field("type", "battery_fault").field("uav", uav.id);
      line_.field("charge", round3(beacon.charge)).field("planned", round3(expected));
      emit();
    }
    trigger(Trigger::battery_fault);
  }

  void receive_outcome(std::size_t i, const agent::TaskOutcome& outcome, double now) {
    ++summary_.messages;
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now))
          .field("type", "outcome")
          .field("uav", outcome.uav)
          .field("version", outcome.plan_version);
      line_.field("step", outcome.step_index).field("kind", model::to_string(outcome.step_kind));
      if (!outcome.task.empty()) line_.field("task", outcome.task).field("slot", outcome.slot);
      line_.field("work", round6(outcome.work_done))
          .field("outcome", outcome_name(outcome.outcome));
      if (!outcome.reason.empty()) line_.field("reason", outcome.reason);
      line_.field("sent", round6(outcome.time));
      emit();
    }
    (void)i;
    if (outcome.step_kind != model::StepKind::execute) return;
    TaskRecord* r = find_task(outcome.task);
    if (!r || r->state != State::open) return;
    const auto slot = static_cast<std::size_t>(std::max(0, outcome.slot));
    if (slot >= r->slot_done.size()) return;
    if (outcome.outcome == agent::OutcomeKind::failure) {
      ++r->failures;
      if (r->failures > config_.retry_limit) {
        close_task(*r, State::failed,
                   outcome.reason.empty() ? "failed at the controller" : outcome.reason, now);
      }
      trigger(Trigger::task_failed);
      return;
    }
    r->slot_done[slot] = std::max(r->slot_done[slot], outcome.offset + outcome.work_done);
    if (outcome.outcome == agent::OutcomeKind::success &&
        task_done(*r) >= r->task.duration - 1e-6) {
      close_task(*r, State::done, {}, outcome.time);
      if (config_.replan_on_task_finished)
        trigger(Trigger::task_finished);
      else
        trigger_silent_ = true;
    }
  }

  // --- planning ---------------------------------------------------------------------------------
  model::Problem build_problem(double now) {
    model::Problem problem;
    problem.scenario = scenario_;
    problem.scenario.world = current_world();
    problem.scenario.actions = actions_;
    problem.scenario.tasks.clear();
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (links_[i].known_factor != 1.0)
        problem.scenario.uavs[i] = scaled(scenario_.uavs[i], links_[i].known_factor);
    problem.state.time = now;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const UavLink& link = links_[i];
      const agent::Beacon& b = link.last;
      model::UavState s;
      s.uav = scenario_.uavs[i].id;
      s.position = b.position;
      s.charge = b.charge;
      if (!b.tool.empty()) s.tool = b.tool;
      s.landed = b.landed;
      s.available = !watchdog_.lost(i);
      s.ready_time = now;
      if (s.available && b.current_kind == "execute" && b.progress > 0.0 &&
          b.plan_version == link.delivered.plan_version && b.current_step >= 0 &&
          static_cast<std::size_t>(b.current_step) < link.delivered.steps.size()) {
        const TaskRecord* r = find_task(b.current_task);
        if (r && r->state == State::open) {
          s.current_task = b.current_task;
          s.current_slot = link.delivered.steps[static_cast<std::size_t>(b.current_step)].step.slot;
        }
      }
      problem.state.uavs.push_back(std::move(s));
    }
    // Work in progress reported by beacons counts as done work.
    std::unordered_map<std::string, std::vector<double>> live;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const model::UavState& s = problem.state.uavs[i];
      if (!s.current_task) continue;
      const TaskRecord* r = find_task(*s.current_task);
      const auto& step =
          links_[i].delivered.steps[static_cast<std::size_t>(links_[i].last.current_step)].step;
      auto& slots = live.try_emplace(r->task.id, r->slot_done).first->second;
      const auto slot = static_cast<std::size_t>(step.slot);
      if (slot < slots.size())
        slots[slot] = std::max(slots[slot], step.offset + links_[i].last.progress);
    }
    for (auto& r : tasks_) {
      if (r.state != State::open || r.held_by >= 0) continue;
      model::Task task = r.task;
      if (!task.worker.empty()) {
        // The planner plans with where the worker is now.
        const int wi = world_.worker_index(task.worker);
        if (wi >= 0) {
          const model::Vec3 shift =
              world_.workers[static_cast<std::size_t>(wi)].position - r.worker_at_lowering;
          task.position += shift;
          for (auto& v : task.viewpoints) v += shift;
        }
      }
      problem.tasks.push_back(std::move(task));
      double done = task_done(r);
      if (auto it = live.find(r.task.id); it != live.end()) {
        done = std::numeric_limits<double>::infinity();
        for (double d : it->second) done = std::min(done, d);
        done = std::min(done, r.task.duration);
      }
      if (done > kTol)
        problem.state.progress.push_back(
            {r.task.id, std::min(done, r.task.duration - 1e-3), false});
    }
    return problem;
  }

  void replan(double now) {
    // Before planning, every reachable agent reports (the planner asks for fresh state).
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (!link_up(i, now)) continue;
      links_[i].last = links_[i].agent->beacon(now);
      if (watchdog_.heard(i, now) == WatchdogChange::back) {
        trace_watchdog("uav_back", i, now);
        release_held(static_cast<int>(i));
        pending_.push_back(Trigger::uav_back);
      }
    }
    const model::Problem problem = build_problem(now);
    planner::PlannerOptions options = config_.planner_options;
    options.clock = {};  // no wall clock inside the simulator
    options.plan_version = ++version_;
    planner::PlanResult result = planner_->plan(problem, options);
    plan_ = std::move(result.plan);
    plan_.version = version_;
    have_plan_ = true;

    ReplanRecord record;
    record.time = now;
    record.version = version_;
    record.triggers = pending_;
    record.unassignable = plan_.unassignable.size();
    if (validate_plans_) {
      const auto violations = check::validate(problem, plan_, *battery_);
      record.violations = violations.size();
      summary_.plan_violations += static_cast<int>(violations.size());
      if (tracing())
        for (const auto& v : violations) {
          line_.clear();
          line_.field("t", round6(now))
              .field("type", "violation")
              .field("message", check::describe(v));
          emit();
        }
    }
    for (Trigger t : pending_) ++summary_.triggers[std::string(to_string(t))];
    if (version_ > 1) ++summary_.replans;
    pending_.clear();

    for (auto& r : tasks_) {
      r.unassignable = false;
      r.unassignable_reason.clear();
    }
    for (const auto& u : plan_.unassignable) {
      if (TaskRecord* r = find_task(u.task)) {
        r->unassignable = true;
        r->unassignable_reason =
            std::string(model::to_string(u.reason)) + (u.detail.empty() ? "" : ": " + u.detail);
      }
    }

    if (tracing()) {
      line_.clear();
      line_.field("t", round6(now)).field("type", "replan").field("version", version_);
      std::string triggers = "[";
      for (std::size_t k = 0; k < record.triggers.size(); ++k) {
        if (k) triggers += ',';
        TraceLine::append_string(triggers, to_string(record.triggers[k]));
      }
      triggers += ']';
      line_.raw("triggers", triggers);
      std::size_t steps = 0;
      for (const auto& u : plan_.uavs) steps += u.steps.size();
      line_.field("steps", static_cast<std::uint64_t>(steps));
      line_.field("unassignable", static_cast<std::uint64_t>(plan_.unassignable.size()));
      line_.field("objective", round6(result.stats.objective));
      emit();
    }
    replans_.push_back(std::move(record));

    // Per-UAV queues and the planned charge profile used by the battery trigger.
    const check::ProblemIndex index(problem);
    const auto timelines = check::derive_timeline(problem, plan_, *battery_);
    for (std::size_t i = 0; i < links_.size(); ++i) {
      UavLink& link = links_[i];
      link.queue = agent::TaskQueue{};
      link.queue.uav = scenario_.uavs[i].id;
      link.queue.plan_version = version_;
      link.queue.sent_at = now;
      link.profile.clear();
      link.recharge_ends.clear();
      const model::UavPlan* up = plan_.find(scenario_.uavs[i].id);
      const model::UavState& state = problem.state.uavs[i];
      if (up) {
        model::Vec3 at = state.position;
        for (const auto& step : up->steps) {
          agent::QueuedStep q;
          q.step = step;
          q.place = check::step_place(index, step, at).value_or(at);
          at = q.place;
          if (step.kind == model::StepKind::execute)
            if (const model::Task* t = index.task(step.task)) q.task = *t;
          link.queue.steps.push_back(std::move(q));
        }
        for (const auto& tl : timelines) {
          if (tl.uav != scenario_.uavs[i].id) continue;
          link.profile.emplace_back(now, state.charge);
          for (std::size_t k = 0; k < tl.steps.size(); ++k) {
            const auto& st = tl.steps[k];
            link.profile.emplace_back(st.departure, st.charge_at_departure);
            link.profile.emplace_back(st.arrival, st.charge_at_arrival);
            link.profile.emplace_back(std::max(st.arrival, st.start), st.charge_at_start);
            if (up->steps[k].kind ==
                model::StepKind::recharge)  // charging starts after the fixed part
              link.profile.emplace_back(
                  std::min(st.end, st.start + scenario_.uavs[i].battery.recharge_fixed_time),
                  st.charge_at_start);
            link.profile.emplace_back(std::max(st.start, st.end), st.charge_at_end);
            if (up->steps[k].kind == model::StepKind::recharge)
              link.recharge_ends.push_back(st.end);
          }
          // Keep times non-decreasing so lookups stay well defined.
          for (std::size_t k = 1; k < link.profile.size(); ++k)
            link.profile[k].first = std::max(link.profile[k].first, link.profile[k - 1].first);
        }
      }
      if (!link.failed) deliver_queue(i, now);
    }
  }

  // --- the loop ---------------------------------------------------------------------------------
  bool step() {
    if (finished_) return false;
    const double t = now();
    if (!have_plan_) {
      pending_.push_back(Trigger::initial);
      replan(t);
    }
    while (next_event_ < events_.events.size() && events_.events[next_event_].time <= t + kTol) {
      apply_event(events_.events[next_event_], t);
      ++next_event_;
    }

    const bool control = step_ % control_every_ == 0;
    const bool beacon_tick = step_ % beacon_every_ == 0;
    if (beacon_tick) {
      // The planner's heartbeat, then the agents' beacons.
      std::uint64_t reached = 0;
      const agent::PlannerBeacon pb{t, plan_.version};
      for (std::size_t i = 0; i < links_.size(); ++i) {
        if (!link_up(i, t)) {
          ++summary_.messages_dropped;
          continue;
        }
        links_[i].agent->receive(pb);
        ++reached;
        ++summary_.messages;
      }
      if (tracing()) {
        line_.clear();
        line_.field("t", round6(t))
            .field("type", "planner_beacon")
            .field("version", plan_.version)
            .field("reached", reached);
        emit();
      }
    }
    if (control) {
      for (std::size_t i = 0; i < links_.size(); ++i) {
        if (!world_.uavs[i].alive) continue;
        UavLink& link = links_[i];
        link.agent->tick(t);
        link.agent->take_outcomes(link.outbox);
      }
    }
    for (std::size_t i = 0; i < links_.size(); ++i) {
      UavLink& link = links_[i];
      if (!link.outbox.empty() && link_up(i, t)) {
        // Outcomes are reliable messages: held during a drop-out, delivered after it, with a
        // fresh beacon so the planner replans from the state right after the step.
        outcomes_.swap(link.outbox);
        for (const auto& o : outcomes_) receive_outcome(i, o, t);
        outcomes_.clear();
        receive_beacon(i, link.agent->beacon(t), t);
      }
    }
    if (beacon_tick) {
      for (std::size_t i = 0; i < links_.size(); ++i) {
        if (!world_.uavs[i].alive) continue;
        agent::Beacon b = links_[i].agent->beacon(t);
        measure_monitoring(b);
        if (link_up(i, t)) {
          receive_beacon(i, b, t);
        } else {
          ++summary_.messages_dropped;
        }
      }
      finish_monitor_measure();
      for (std::size_t i = 0; i < links_.size(); ++i) {
        if (watchdog_.check(i, t) == WatchdogChange::lost) {
          trace_watchdog("uav_lost", i, t);
          hold_unconfirmed(i, t);
          trigger(Trigger::uav_lost);
        }
      }
    }
    for (auto& r : tasks_) {
      if (!any_held_) break;
      if (r.held_by >= 0 && t >= r.held_until) {
        r.held_by = -1;
        r.held_until = kNever;
        if (r.state == State::open) trigger(Trigger::work_released);
      }
    }
    if (!pending_.empty()) replan(t);
    if (tracing() && step_ % state_every_ == 0) trace_states(t);

    // The world moves for one dt under the commands just given.
    for (auto& link : links_) link.controller->advance(config_.dt);
    world_.advance_workers(config_.dt);
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (world_.uavs[i].depleted && !links_[i].failed) links_[i].failed = true;
    if (!world_.images.empty()) record_images(t + config_.dt);
    ++step_;
    if (over(now())) finish(now());
    return !finished_;
  }

  void record_images(double t) {
    for (const auto& image : world_.images) {
      // The task is the one the agent is performing (several tasks may share a waypoint);
      // the position decides only when the agent names none.
      TaskRecord* best = nullptr;
      const agent::Beacon b = links_[image.uav].agent->beacon(t);
      if (TaskRecord* r = find_task(b.current_task);
          r && r->task.kind == model::TaskKind::inspect &&
          (r->task.position - image.target).norm() <= 1e-6)
        best = r;
      for (auto& r : tasks_) {
        if (best && best->task.id == b.current_task) break;
        if (r.task.kind != model::TaskKind::inspect ||
            (r.task.position - image.target).norm() > 1e-6)
          continue;
        if (!best || (best->state != State::open && r.state == State::open)) best = &r;
      }
      if (best) ++best->images;
      if (tracing()) {
        line_.clear();
        line_.field("t", round6(t))
            .field("type", "image")
            .field("uav", scenario_.uavs[image.uav].id);
        line_.field("task", best ? best->task.id : std::string());
        emit();
      }
    }
    world_.images.clear();
  }

  // Monitoring coverage, sampled at beacon ticks: slots of a started, unfinished monitor task
  // that nobody is working on count as gap.
  void measure_monitoring(const agent::Beacon& b) {
    if (b.current_kind != "execute" || b.progress <= 0.0) return;
    if (TaskRecord* r = find_task(b.current_task); r && r->task.kind == model::TaskKind::monitor) {
      r->started = true;
      monitor_seen_.push_back(r);
    }
  }
  void finish_monitor_measure() {
    for (auto& r : tasks_) {
      if (r.task.kind != model::TaskKind::monitor || !r.started || r.state != State::open) continue;
      const auto seen = std::count(monitor_seen_.begin(), monitor_seen_.end(), &r);
      const auto missing = std::max<long>(0, r.task.crew_size - static_cast<long>(seen));
      r.monitor_gap += static_cast<double>(missing) * config_.beacon_period;
    }
    monitor_seen_.clear();
  }

  void trace_states(double t) {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const UavBody& b = world_.uavs[i];
      line_.clear();
      line_.field("t", round6(t)).field("type", "state").field("uav", scenario_.uavs[i].id);
      line_.vec3("pos", round3(b.position.x()), round3(b.position.y()), round3(b.position.z()));
      line_.field("charge", round3(b.charge)).field("landed", b.landed);
      if (b.has_tool) line_.field("tool", b.tool);
      if (!b.alive) {
        line_.field("bt", "failed");
      } else {
        const agent::Beacon beacon = links_[i].agent->beacon(t);
        line_.field("bt", beacon.bt_status).field("kind", beacon.current_kind);
        if (!beacon.current_task.empty()) line_.field("task", beacon.current_task);
      }
      line_.field("command", command_name(links_[i].controller->command().kind));
      emit();
    }
  }

  bool over(double t) {
    if (t - scenario_.start_time >= config_.max_time - kTol) {
      timed_out_ = true;
      return true;
    }
    if (next_event_ < events_.events.size() || !pending_.empty()) return false;
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (!links_[i].failed && t < links_[i].down_until) return false;  // it may come back
    for (const auto& r : tasks_)
      if (r.state == State::open && !r.unassignable) return false;
    for (const auto& link : links_)
      if (!link.outbox.empty()) return false;
    return true;
  }

  void finish(double t) {
    finished_ = true;
    build_summary(t);
    if (tracing()) {
      line_.clear();
      line_.field("t", round6(t)).field("type", "end").raw("summary", to_json(summary_).dump());
      emit();
    }
  }

  void build_summary(double t) {
    Summary& s = summary_;
    s.start_time = scenario_.start_time;
    s.end_time = round6(t);
    s.steps = step_;
    s.timed_out = false;
    s.tasks.clear();
    s.tasks_done = s.tasks_failed = s.tasks_unassignable = s.tasks_cancelled = 0;
    double last = scenario_.start_time;
    bool any = false;
    for (const auto& r : tasks_) {
      TaskReport report;
      report.task = r.task.id;
      report.action = r.task.action_id;
      report.images = r.images;
      report.failures = r.failures;
      report.monitor_gap = r.monitor_gap;
      switch (r.state) {
        case State::done:
          report.fate = TaskFate::done;
          report.finished_at = round6(r.finished_at);
          last = std::max(last, r.finished_at);
          any = true;
          ++s.tasks_done;
          break;
        case State::failed:
          report.fate = TaskFate::failed;
          report.reason = r.reason;
          ++s.tasks_failed;
          break;
        case State::cancelled:
          report.fate = TaskFate::cancelled;
          report.reason = r.reason;
          ++s.tasks_cancelled;
          break;
        case State::open:
          if (r.unassignable) {
            report.fate = TaskFate::unassignable;
            report.reason = r.unassignable_reason;
            ++s.tasks_unassignable;
          } else {
            report.fate = TaskFate::failed;
            report.reason = "not completed when the simulation stopped";
            ++s.tasks_failed;
            s.timed_out = timed_out_;
          }
          break;
      }
      s.tasks.push_back(std::move(report));
    }
    s.mission_time = any ? round6(last - scenario_.start_time) : 0.0;
    s.uavs.clear();
    s.energy_used = s.distance = s.waiting = 0.0;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const UavBody& b = world_.uavs[i];
      UavReport u;
      u.uav = scenario_.uavs[i].id;
      u.energy_used = b.energy_used;
      u.fault_energy = b.fault_energy;
      u.distance = b.distance;
      u.min_charge = b.min_charge;
      u.hover_wait = b.hover_wait;
      u.landed_wait = b.landed_wait;
      u.lost = watchdog_.lost(i);
      u.failed = !b.alive;
      u.depleted = b.depleted;
      u.faulted = links_[i].faulted;
      s.energy_used += b.energy_used;
      s.distance += b.distance;
      s.waiting += b.hover_wait + b.landed_wait;
      s.uavs.push_back(std::move(u));
    }
  }

  // --- state ----------------------------------------------------------------------------------
  model::Scenario scenario_;
  EventTimeline events_;
  SimConfig config_;
  std::unique_ptr<planner::Planner> planner_;
  TraceSink* trace_;
  const battery::BatteryModel* battery_ = nullptr;
  WorldState world_;
  BeaconWatchdog watchdog_;
  std::vector<model::Action> actions_;
  std::vector<TaskRecord> tasks_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<UavLink> links_;
  std::vector<Trigger> pending_;
  std::vector<agent::TaskOutcome> outcomes_;
  std::vector<TaskRecord*> monitor_seen_;
  model::Plan plan_;
  bool have_plan_ = false;
  std::uint64_t version_ = 0;
  std::vector<ReplanRecord> replans_;
  std::size_t next_event_ = 0;
  std::uint64_t step_ = 0;
  std::uint64_t control_every_ = 1, beacon_every_ = 10, state_every_ = 10;
  bool finished_ = false;
  bool timed_out_ = false;
  bool trigger_silent_ = false;
  bool any_held_ = false;
  bool validate_plans_ = false;
  Summary summary_;
  TraceLine line_;
  std::function<void(double, double)> progress_;
  std::uint64_t progress_every_ = 3000;
};

Simulator::Simulator(model::Scenario scenario, EventTimeline events, SimConfig config,
                     std::unique_ptr<planner::Planner> planner, TraceSink* trace,
                     AgentFactory agents)
    : impl_(std::make_unique<Impl>(std::move(scenario), std::move(events), std::move(config),
                                   std::move(planner), trace, std::move(agents))) {}
Simulator::~Simulator() = default;

bool Simulator::step() {
  return impl_->step();
}

const Summary& Simulator::run() {
  while (impl_->step()) {
    if (impl_->progress_ && impl_->step_ % impl_->progress_every_ == 0)
      impl_->progress_(impl_->now() - impl_->scenario_.start_time, impl_->config_.max_time);
  }
  return impl_->summary_;
}

void Simulator::on_progress(std::function<void(double, double)> callback, std::uint64_t every) {
  impl_->progress_ = std::move(callback);
  impl_->progress_every_ = std::max<std::uint64_t>(1, every);
}

double Simulator::now() const {
  return impl_->now();
}
std::uint64_t Simulator::steps() const {
  return impl_->step_;
}
bool Simulator::finished() const {
  return impl_->finished_;
}
const Summary& Simulator::summary() {
  if (!impl_->finished_) impl_->build_summary(impl_->now());
  return impl_->summary_;
}
const model::Plan& Simulator::plan() const {
  return impl_->plan_;
}
const std::vector<ReplanRecord>& Simulator::replans() const {
  return impl_->replans_;
}
const WorldState& Simulator::world() const {
  return impl_->world_;
}
const model::Scenario& Simulator::scenario() const {
  return impl_->scenario_;
}
void Simulator::set_validate_plans(bool on) {
  impl_->validate_plans_ = on;
}

Summary simulate(const model::Scenario& scenario, const EventTimeline& events,
                 const SimConfig& config, TraceSink* trace) {
  Simulator simulator(scenario, events, config, nullptr, trace);
  return simulator.run();
}

}  // namespace linecrew::sim
