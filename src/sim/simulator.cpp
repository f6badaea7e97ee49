// The deterministic fleet simulator: the world stepped at a fixed dt, messages carried between
// mission control and the agents over links that drop out, events and faults, traces. Every
// planning decision is mission control's (src/mission).
#include "linecrew/sim/simulator.hpp"
#include "linecrew/check/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/sim/behavior_tree_agent.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/trace_records.hpp"
#include "linecrew/sim/world_event.hpp"
#include "sim_metrics.hpp"

namespace linecrew::sim {
namespace {
constexpr double kTol = check::kTolerance;
constexpr double kNever = -std::numeric_limits<double>::infinity();

std::uint64_t steps_of(double period, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(period / dt)));
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
  std::string out;
  TraceLine::append_number(out, v);
  return out;
}

/// The clock start + k × dt must move at every step up to the horizon.
void check_clock(double start, double dt, double max_time) {
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument("sim: dt " + number(dt) + " " + why);
  };
  if (!std::isfinite(dt) || !(dt > 0.0)) fail("must be a finite number > 0");
  if (!std::isfinite(start)) fail("cannot advance a clock starting at a non-finite start_time");
  if (!std::isfinite(max_time) || !(max_time > 0.0))
    throw std::invalid_argument("sim: max_time must be a finite number > 0, got " +
                                number(max_time));
  const double steps = std::ceil(max_time / dt);
  if (!(steps < 9e15)) fail("needs more than 9e15 steps to reach max_time");
  // Each step time start + k × dt must resolve dt to better than a thousandth, up to the
  // horizon; otherwise the clock stands still or jumps (and the mission never ends).
  const double scale = std::max(std::abs(start), std::abs(start + steps * dt));
  if (!(scale * std::numeric_limits<double>::epsilon() <= dt * 1e-3))
    fail("cannot advance a clock at start_time " + number(start) + " with max_time " +
         number(max_time) + ": the step is lost in rounding");
}

mission::MissionConfig mission_config(const SimConfig& config) {
  mission::MissionConfig m = config.mission;
  // The watchdog looks at every beacon round; an agent may finish work unheard within
  // pause_after + one beacon period + one step.
  m.watchdog_period = static_cast<double>(steps_of(config.beacon_period, config.dt)) * config.dt;
  m.unconfirmed_window = config.pause_after + config.beacon_period + config.dt;
  // Plans keep the allowance for the agents' control tick above every reserve, unless the
  // caller set a period of their own (a negative one: no allowance).
  if (m.planner_options.control_period == 0.0)
    m.planner_options.control_period =
        static_cast<double>(steps_of(config.control_period, config.dt)) * config.dt;
  return m;
}

}  // namespace

class Simulator::Impl {
 public:
  /// One UAV's agent, controller and radio link.
  struct UavLink {
    std::unique_ptr<SimulatedController> controller;
    std::unique_ptr<AgentPort> agent;
    double down_until = kNever;
    bool failed = false;                     // permanent failure injected (or depleted)
    bool faulted = false;                    // got an injected battery fault
    std::vector<agent::TaskOutcome> outbox;  // outcomes waiting for the link
  };

  Impl(model::Scenario scenario, EventTimeline events, SimConfig config,
       std::unique_ptr<planner::Planner> planner, TraceSink* trace, AgentFactory factory)
      : scenario_(std::move(scenario)),
        events_(std::move(events)),
        config_(std::move(config)),
        // Mission control holds a scenario built in code to the loader's rules before anything
        // reads it (after the clock, whose own message is the clearer one for a start_time it
        // rejects); one the caller loaded from a file is not checked twice
        // (MissionConfig::scenario_checked).
        control_((check_clock(scenario_.start_time, config_.dt, config_.max_time), scenario_),
                 mission_config(config_), std::move(planner)),
        trace_(trace) {
    events_.sort();
    // An event naming something the scenario lacks would otherwise be skipped in silence.
    check_event_references(scenario_, events_);
    world_ =
        WorldState::from_scenario(scenario_, control_.config().planner_options.battery_model());
    control_every_ = steps_of(config_.control_period, config_.dt);
    beacon_every_ = steps_of(config_.beacon_period, config_.dt);
    state_every_ =
        config_.trace_state_period <= 0.0 ? 1 : steps_of(config_.trace_state_period, config_.dt);
    links_.resize(scenario_.uavs.size());
    queue_arrived_.assign(scenario_.uavs.size(), false);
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
    }
    agent::PlannerBeacon hello{scenario_.start_time, 0};
    for (auto& link : links_) link.agent->receive(hello);
    // Before each plan, mission control asks every UAV it can reach for its state right now.
    control_.set_state_query([this](std::size_t i, double now) -> std::optional<agent::Beacon> {
      if (!link_up(i, now)) return std::nullopt;
      return beacon_of(i, now);
    });
    // Only a full trace writes what mission control records of each beacon heard.
    control_.set_beacon_records(tracing() && config_.trace_level == TraceLevel::full);
    last_state_.resize(links_.size());
    worker_reported_.resize(world_.workers.size());
    for (std::size_t w = 0; w < world_.workers.size(); ++w)
      worker_reported_[w] = world_.workers[w].position;
  }

  double now() const { return scenario_.start_time + static_cast<double>(step_) * config_.dt; }
  bool link_up(std::size_t i, double now) const {
    return !links_[i].failed && now >= links_[i].down_until - kTol;
  }
  bool tracing() const { return trace_ != nullptr; }
  void write(std::string line) { trace_->write_line(line); }

  /// An agent's beacon as the link carries it: the simulated battery management system adds
  /// the drain it measures.
  agent::Beacon beacon_of(std::size_t i, double t) {
    agent::Beacon b = links_[i].agent->beacon(t);
    b.drain_factor = world_.uavs[i].drain_factor;
    return b;
  }

  /// Carry out and trace what mission control just said: queues go over the links.
  void drain() {
    for (auto& record : control_.take_records()) {
      if (const auto* q = std::get_if<mission::QueueIssued>(&record)) {
        const auto i = *control_.uav_index(q->queue.uav);
        if (links_[i].failed) continue;  // its radio is gone
        const bool up = link_up(i, q->time);
        if (up) {
          links_[i].agent->receive(q->queue);
          queue_arrived_[i] = true;
          ++messages_;
        } else {
          ++dropped_;
        }
        if (tracing()) write(trace_line(record, up));
        continue;
      }
      // Compact traces: the state lines say where and how charged each UAV is, so mission
      // control records no BeaconHeard for them (set_beacon_records).
      if (tracing()) write(trace_line(record));
    }
  }

  /// The UAV is gone for good: it never talks again, and what waited in its radio for the link
  /// (outcomes held during a drop-out) is lost with it.
  static void fail_link(UavLink& link) {
    link.failed = true;
    link.outbox.clear();
  }

  // --- events --------------------------------------------------------------------------------
  void apply_event(const Event& event, double t);
  void apply_fault(std::size_t uav, const Event& event);

  // --- the loop ---------------------------------------------------------------------------------
  bool step();
  void send_planner_beacons(double t);
  void apply_fresh_queues(double t);
  void deliver_outboxes(double t);
  void hear_beacons(double t);
  void advance_world();
  void trace_states(double t);
  /// A `worker` line per walking worker (and one when they stop), every state period.
  void trace_workers(double t);
  bool state_due(std::size_t i, double t, const std::string& bt, const std::string& kind,
                 const std::string& task, std::uint64_t version);
  /// What a compact trace compares to decide that a UAV's state changed.
  struct StateKey {
    std::string bt, kind, task, tool;
    agent::CommandKind command = agent::CommandKind::hold;
    bool landed = false, alive = true;
    std::uint64_t version = 0;  // plan version of the queue it holds
    bool operator==(const StateKey&) const = default;
  };
  struct LastState {
    bool written = false;
    double time = 0.0;
    StateKey key;
  };
  std::vector<LastState> last_state_;
  bool over(double t);
  bool ended(double t) const;
  void finish(double t);
  Summary build_summary(double t) const;

  model::Scenario scenario_;
  EventTimeline events_;
  SimConfig config_;
  mission::MissionControl control_;
  TraceSink* trace_;
  WorldState world_;
  std::vector<UavLink> links_;
  std::vector<bool> queue_arrived_;  // a queue reached the UAV's agent in this step
  std::vector<model::Vec3> worker_reported_;
  std::vector<bool> worker_traced_walking_;  // walking at the last worker line
  MissionMetrics metrics_;
  std::size_t next_event_ = 0;
  std::uint64_t step_ = 0;
  std::uint64_t control_every_ = 1, beacon_every_ = 10, state_every_ = 10;
  std::uint64_t messages_ = 0, dropped_ = 0;
  bool finished_ = false;
  bool timed_out_ = false;
  Summary summary_;
  std::function<void(double, double)> progress_;
  std::uint64_t progress_every_ = 3000;
};

void Simulator::Impl::apply_event(const Event& event, double t) {
  std::visit(
      [&](const auto& body) {
        using T = std::decay_t<decltype(body)>;
        if (tracing()) {
          // The event's own line first, then whatever it causes.
          TraceLine line(t, "event");
          line.field("kind", to_string(event.kind()));
          if constexpr (std::is_same_v<T, NewAction> || std::is_same_v<T, UpdateAction>) {
            line.field("action", body.action.id);
          } else if constexpr (std::is_same_v<T, CancelAction>) {
            line.field("action", body.action);
          } else if constexpr (std::is_same_v<T, WorkerMove>) {
            line.field("worker", body.worker);
          } else {
            line.field("uav", body.uav);
          }
          write(std::move(line).finish());
        }
        if constexpr (std::is_same_v<T, NewAction> || std::is_same_v<T, UpdateAction> ||
                      std::is_same_v<T, CancelAction>) {
          control_.receive(mission::CrewRequest(body), t);
          drain();
        } else if constexpr (std::is_same_v<T, WorkerMove>) {
          apply_world_event(world_, nullptr, event);
        } else {
          const int ui = world_.uav_index(body.uav);
          if (ui >= 0) apply_fault(static_cast<std::size_t>(ui), event);
        }
      },
      event.body);
}

void Simulator::Impl::apply_fault(std::size_t u, const Event& event) {
  UavLink& link = links_[u];
  if (const auto* dropout = std::get_if<CommDropout>(&event.body)) {
    link.down_until = std::max(link.down_until, dropout->until);  // the link's, not the world's
    return;
  }
  const auto* failure = std::get_if<TaskFailure>(&event.body);
  const std::vector<model::Vec3> places = failure && !failure->task.empty()
                                              ? task_places(control_, failure->task)
                                              : std::vector<model::Vec3>{};
  const WorldEventEffect effect = apply_world_event(world_, link.controller.get(), event, places);
  if (effect.battery_fault) link.faulted = true;
  if (effect.uav_down) fail_link(link);
}

bool Simulator::Impl::step() {
  if (finished_) return false;
  const double t = now();
  if (!control_.has_plan()) {
    control_.tick(t);  // the initial plan
    drain();
  }
  while (next_event_ < events_.events.size() && events_.events[next_event_].time <= t + kTol) {
    apply_event(events_.events[next_event_], t);
    ++next_event_;
  }
  const bool beacon_tick = step_ % beacon_every_ == 0;
  if (beacon_tick) send_planner_beacons(t);
  const bool control_tick = step_ % control_every_ == 0;
  if (control_tick) {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (!world_.uavs[i].alive) continue;
      links_[i].agent->tick(t);
      links_[i].agent->take_outcomes(links_[i].outbox);
    }
  }
  std::fill(queue_arrived_.begin(), queue_arrived_.end(), false);
  deliver_outboxes(t);
  if (beacon_tick) hear_beacons(t);
  control_.tick(t);  // watchdog, held work, replans
  drain();
  if (control_tick) apply_fresh_queues(t);
  if (tracing() && step_ % state_every_ == 0) {
    trace_states(t);
    trace_workers(t);
  }
  advance_world();
  ++step_;
  if (over(now())) finish(now());
  return !finished_;
}

void Simulator::Impl::apply_fresh_queues(double t) {
  // A plan is made from every UAV's state at t: an agent ticks again at t on a queue that
  // reached it since its tick, so the world does not move a step under the old queue first
  // (energy and time the new plan, made from the state at t, did not give).
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (!queue_arrived_[i] || !world_.uavs[i].alive) continue;
    links_[i].agent->tick(t);
    links_[i].agent->take_outcomes(links_[i].outbox);
  }
}

void Simulator::Impl::send_planner_beacons(double t) {
  std::uint64_t reached = 0;
  const agent::PlannerBeacon pb = control_.planner_beacon(t);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (!link_up(i, t)) {
      ++dropped_;
      continue;
    }
    links_[i].agent->receive(pb);
    ++reached;
    ++messages_;
  }
  if (tracing() && config_.trace_level == TraceLevel::full)
    write(std::move(TraceLine(t, "planner_beacon")
                        .field("version", pb.plan_version)
                        .field("reached", reached))
              .finish());
}

void Simulator::Impl::deliver_outboxes(double t) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    UavLink& link = links_[i];
    if (link.outbox.empty() || !link_up(i, t)) continue;
    // Outcomes are reliable messages: held during a drop-out, delivered after it, with a
    // fresh beacon so mission control replans from the state right after the step.
    std::vector<agent::TaskOutcome> outcomes;
    outcomes.swap(link.outbox);
    for (const auto& o : outcomes) {
      ++messages_;
      control_.receive(o, t);
      drain();
    }
    ++messages_;
    control_.receive(beacon_of(i, t), t);
    drain();
  }
}

void Simulator::Impl::hear_beacons(double t) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (!world_.uavs[i].alive) continue;
    const agent::Beacon b = beacon_of(i, t);
    metrics_.saw(control_, b);
    if (link_up(i, t)) {
      ++messages_;
      control_.receive(b, t);
      drain();
    } else {
      ++dropped_;
    }
  }
  metrics_.sampled(control_, config_.beacon_period);
}

void Simulator::Impl::advance_world() {
  // The world moves for one dt under the commands just given.
  for (auto& link : links_) link.controller->advance(config_.dt);
  world_.advance_workers(config_.dt);
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (world_.uavs[i].depleted && !links_[i].failed) fail_link(links_[i]);
  const double t = now() + config_.dt;
  // The crew reports where its walking workers are.
  for (std::size_t w = 0; w < world_.workers.size(); ++w) {
    if (world_.workers[w].position == worker_reported_[w]) continue;
    worker_reported_[w] = world_.workers[w].position;
    control_.receive(mission::WorkerReport{world_.workers[w].id, worker_reported_[w]}, t);
  }
  if (world_.images.empty()) return;
  for (const auto& image : world_.images) {
    const agent::Beacon b = links_[image.uav].agent->beacon(t);
    const std::string task = metrics_.image_taken(control_, b.current_task, image.target);
    if (tracing())
      write(
          std::move(
              TraceLine(t, "image").field("uav", scenario_.uavs[image.uav].id).field("task", task))
              .finish());
  }
  world_.images.clear();
}

/// Compact traces write a UAV's state when its discrete state changed, or after a gap.
bool Simulator::Impl::state_due(std::size_t i, double t, const std::string& bt,
                                const std::string& kind, const std::string& task,
                                std::uint64_t version) {
  if (config_.trace_level == TraceLevel::full) return true;
  const UavBody& b = world_.uavs[i];
  StateKey key{bt,       kind,    task,   b.tool, links_[i].controller->command().kind,
               b.landed, b.alive, version};
  LastState& last = last_state_[i];
  if (last.written && key == last.key && t - last.time < config_.compact_state_period - kTol)
    return false;
  last = {true, t, std::move(key)};
  return true;
}

void Simulator::Impl::trace_states(double t) {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const UavBody& b = world_.uavs[i];
    agent::Beacon beacon;
    if (b.alive) beacon = links_[i].agent->beacon(t);
    if (!state_due(i, t, b.alive ? beacon.bt_status : "failed", beacon.current_kind,
                   beacon.current_task, beacon.plan_version))
      continue;
    TraceLine line(t, "state");
    line.field("uav", scenario_.uavs[i].id);
    line.vec3("pos", round3(b.position.x()), round3(b.position.y()), round3(b.position.z()));
    line.field("charge", round3(b.charge)).field("landed", b.landed);
    if (b.has_tool) line.field("tool", b.tool);
    if (!b.alive) {
      line.field("bt", "failed");
    } else {
      line.field("bt", beacon.bt_status).field("kind", beacon.current_kind);
      if (!beacon.current_task.empty()) line.field("task", beacon.current_task);
    }
    line.field("command", agent::to_string(links_[i].controller->command().kind));
    if (b.alive) line.field("version", beacon.plan_version);  // the queue it holds
    write(std::move(line).finish());
  }
}

void Simulator::Impl::trace_workers(double t) {
  worker_traced_walking_.resize(world_.workers.size(), false);
  for (std::size_t w = 0; w < world_.workers.size(); ++w) {
    const WorkerBody& worker = world_.workers[w];
    const bool walking = worker.next < worker.path.size();
    if (!walking && !worker_traced_walking_[w]) continue;
    worker_traced_walking_[w] = walking;
    TraceLine line(t, "worker");
    line.field("worker", worker.id);
    line.vec3("pos", round3(worker.position.x()), round3(worker.position.y()),
              round3(worker.position.z()));
    write(std::move(line).finish());
  }
}

bool Simulator::Impl::over(double t) {
  if (!ended(t)) {
    // The time limit stops a mission that has not ended: that is a time-out, whatever is left.
    timed_out_ = t - scenario_.start_time >= config_.max_time - kTol;
    return timed_out_;
  }
  return true;
}

/// Nothing can happen any more: no events left, no open work, no link that may come back, no
/// outcome waiting for its link.
bool Simulator::Impl::ended(double t) const {
  if (next_event_ < events_.events.size() || control_.work_left()) return false;
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (!links_[i].failed && t < links_[i].down_until) return false;  // it may come back
  for (const auto& link : links_)
    if (!link.outbox.empty()) return false;
  return true;
}

void Simulator::Impl::finish(double t) {
  finished_ = true;
  summary_ = build_summary(t);
  if (tracing())
    write(std::move(TraceLine(t, "end").raw("summary", to_json(summary_).dump())).finish());
}

Summary Simulator::Impl::build_summary(double t) const {
  Summary s = control_.summary(t, "not completed when the simulation stopped");
  s.steps = step_;
  s.messages = messages_;
  s.messages_dropped = dropped_;
  s.timed_out = timed_out_;
  for (std::size_t k = 0; k < s.tasks.size(); ++k) metrics_.fill(k, s.tasks[k]);
  s.energy_used = s.distance = s.waiting = 0.0;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const UavBody& b = world_.uavs[i];
    UavReport& u = s.uavs[i];
    u.energy_used = b.energy_used;
    u.fault_energy = b.fault_energy;
    u.distance = b.distance;
    u.min_charge = b.min_charge;
    u.hover_wait = b.hover_wait;
    u.landed_wait = b.landed_wait;
    u.failed = !b.alive;
    u.depleted = b.depleted;
    u.faulted = links_[i].faulted;
    s.energy_used += b.energy_used;
    s.distance += b.distance;
    s.waiting += b.hover_wait + b.landed_wait;
  }
  return s;
}

// --- the public face
// ------------------------------------------------------------------------------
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
  if (!impl_->finished_) impl_->summary_ = impl_->build_summary(impl_->now());
  return impl_->summary_;
}
const model::Plan& Simulator::plan() const {
  return impl_->control_.plan();
}
const std::vector<ReplanRecord>& Simulator::replans() const {
  return impl_->control_.replans();
}
const WorldState& Simulator::world() const {
  return impl_->world_;
}
const model::Scenario& Simulator::scenario() const {
  return impl_->scenario_;
}
const mission::MissionControl& Simulator::mission() const {
  return impl_->control_;
}
void Simulator::set_validate_plans(bool on) {
  impl_->control_.set_validate_plans(on);
}

Summary simulate(const model::Scenario& scenario, const EventTimeline& events,
                 const SimConfig& config, TraceSink* trace) {
  Simulator simulator(scenario, events, config, nullptr, trace);
  return simulator.run();
}

}  // namespace linecrew::sim
