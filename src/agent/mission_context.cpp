// Mission bookkeeping shared by the agent and its leaves.
#include "mission_context.hpp"

#include <algorithm>
#include <limits>

#include "linecrew/check/tolerance.hpp"

namespace linecrew::agent::detail {

namespace {
std::optional<LandingMargin> landing_margin_of(const AgentConfig& config) {
  if (!config.battery || !(config.speed > 0.0)) return std::nullopt;
  model::Uav uav;
  uav.id = config.uav_id;
  uav.speed = config.speed;
  uav.battery = *config.battery;
  std::vector<StationPlace> stations = config.stations;
  if (stations.empty()) stations.emplace_back(config.home_station, config.home_position);
  return LandingMargin(std::move(uav), std::move(stations), config.tool_handling_time,
                       config.battery_model);
}
}  // namespace

MissionContext::MissionContext(const AgentConfig& cfg, Controller& ctrl)
    : config(cfg), controller(ctrl), landing(landing_margin_of(cfg)) {}

MarginState MissionContext::margin_state() const {
  const Sensors& s = sensors();
  MarginState state;
  state.position = s.position;
  state.charge = s.charge;
  state.landed = s.landed;
  state.time = now;
  state.work_done = progress();
  return state;
}

std::span<const QueuedStep> MissionContext::remaining() const {
  if (idle()) return {};
  return std::span<const QueuedStep>(queue.steps).subspan(index);
}

bool MissionContext::detour_fits(const model::Vec3& target, double hover_seconds, bool on_time,
                                 std::string& why) const {
  if (!landing) return true;
  const MarginState state = margin_state();
  const MarginWalk after = landing->walk_after_detour(state, target, hover_seconds, remaining());
  if (after.slack < 0.0) {
    why = "the detour would leave the queue " + std::to_string(-after.slack) +
          " short of the reserve and the landing margin";
    return false;
  }
  if (on_time && !idle()) {
    const MarginWalk now_walk = landing->walk(state, remaining());
    if (after.lateness > now_walk.lateness + check::kTolerance) {
      why = "the detour would start the next step " +
            std::to_string(after.lateness - now_walk.lateness) + " s late";
      return false;
    }
  }
  return true;
}

double MissionContext::queue_slack() const {
  if (!landing) return std::numeric_limits<double>::infinity();
  return landing->walk(margin_state(), remaining()).slack;
}

bool MissionContext::short_of_landing_margin() const {
  if (!landing) return false;
  const Sensors& s = sensors();
  return !s.landed && landing->margin(s.position, s.charge) < -margin_noise();
}

bool MissionContext::out_of_reach(const model::Vec3& target) const {
  if (!landing) return false;
  const Sensors& s = sensors();
  return !near(target) && landing->out_of_reach(s.position, s.charge, target);
}

bool MissionContext::is_current(model::StepKind kind) const {
  const QueuedStep* step = current();
  return step != nullptr && step->step.kind == kind;
}

bool MissionContext::is_current_task(model::TaskKind kind) const {
  const QueuedStep* step = current();
  return step != nullptr && step->step.kind == model::StepKind::execute && step->task &&
         step->task->kind == kind;
}

bool MissionContext::near(const model::Vec3& target) const {
  return model::distance(sensors().position, target) <= config.arrival_tolerance;
}

bool MissionContext::battery_full() const {
  // A relative tolerance: simulated charging may stop a rounding error short of capacity.
  return sensors().charge >= config.capacity * (1.0 - 1e-9) - 1e-9;
}

double MissionContext::progress() const {
  const double running = work_started_ ? std::max(0.0, now - *work_started_) : 0.0;
  return std::max(0.0, work_base_ + running);
}

namespace {
const std::string kNoString;
}  // namespace

const std::string& MissionContext::current_tool() const {
  const QueuedStep* step = current();
  if (step == nullptr) return kNoString;
  switch (step->step.kind) {
    case model::StepKind::execute:
      return step->task && step->task->tool ? *step->task->tool : kNoString;
    case model::StepKind::pick_tool:
    case model::StepKind::drop_tool:
      return step->step.tool;
    default:
      return kNoString;
  }
}

std::optional<model::Vec3> MissionContext::depot_of(const std::string& tool) const {
  if (tool.empty()) return std::nullopt;
  for (std::size_t i = index; i < queue.steps.size(); ++i) {
    const auto& s = queue.steps[i];
    if ((s.step.kind == model::StepKind::pick_tool || s.step.kind == model::StepKind::drop_tool) &&
        s.step.tool == tool) {
      return s.place;
    }
  }
  if (auto it = config.tool_depots.find(tool); it != config.tool_depots.end()) return it->second;
  return std::nullopt;
}

std::optional<std::string> MissionContext::tool_to_drop() const {
  if (emergency) return std::nullopt;  // the protocol goes straight home
  if (own_drop_failures >= config.max_own_drop_attempts) return std::nullopt;  // gave up
  const Sensors& s = sensors();
  if (!s.has_tool || s.tool.empty()) return std::nullopt;
  for (std::size_t i = index; i < queue.steps.size(); ++i) {
    const auto& q = queue.steps[i];
    switch (q.step.kind) {
      case model::StepKind::drop_tool:
        if (q.step.tool == s.tool) return std::nullopt;  // the plan drops it itself
        break;
      case model::StepKind::pick_tool:
        return q.step.tool == s.tool ? std::nullopt : std::optional<std::string>(s.tool);
      case model::StepKind::execute:
        if (q.task && q.task->tool) {
          return *q.task->tool == s.tool ? std::nullopt : std::optional<std::string>(s.tool);
        }
        break;
      default:
        break;
    }
  }
  return s.tool;  // no queued step needs it
}

double MissionContext::tool_handling_duration() const {
  double d = config.tool_handling_time;
  if (is_current(model::StepKind::pick_tool) || is_current(model::StepKind::drop_tool)) {
    d = std::max(d, current()->step.end - current()->step.start);
  }
  return std::max(0.0, d);
}

void MissionContext::choose_refuge() {
  if (refuge || config.stations.empty()) return;
  const model::Vec3 at = sensors().position;
  const auto* best = &config.stations.front();
  for (const auto& station : config.stations) {
    if (model::distance(at, station.second) < model::distance(at, best->second)) best = &station;
  }
  refuge = best;
}

void MissionContext::begin_work() {
  work_started_ = now;
}

void MissionContext::reset_work() {
  work_started_.reset();
  work_base_ = 0.0;
  run_from_.reset();
  last_failure.clear();
}

void MissionContext::rebase_work(double old_offset, double new_offset) {
  const double began = run_from_.value_or(old_offset);
  const double reached = old_offset + progress();
  // Progress is reported relative to the step's offset; keep the absolute point of the work.
  if (work_started_ || work_base_ != 0.0) work_base_ += old_offset - new_offset;
  // The new offset may also count work other UAVs did (a relay member's late report): the plan
  // then asks for `length` more seconds from now, so progress restarts at zero, never below.
  const double running = work_started_ ? std::max(0.0, now - *work_started_) : 0.0;
  work_base_ = std::max(work_base_, -running);
  // The run goes on when the new offset lies within the work it did; else it begins anew there.
  run_from_ = continued_run(began, reached, new_offset);
}

double MissionContext::run_from() const {
  const QueuedStep* step = current();
  const double offset = step ? step->step.offset : 0.0;
  return run_from_.value_or(offset);  // outcome_of keeps it only when below the offset
}

TaskOutcome MissionContext::outcome_for(std::size_t i, OutcomeKind kind, double work_done,
                                        const std::string& reason) const {
  const std::optional<double> from = i == index ? std::optional<double>(run_from()) : std::nullopt;
  return outcome_of(queue, i, config.uav_id, now, kind, work_done, reason, from);
}

void MissionContext::complete_step() {
  if (idle()) return;
  // An image or hand-over the controller reports done is the step's whole work, whatever the
  // tick grid measured (a remainder shorter than one tick would otherwise count as nothing).
  const bool discrete =
      is_current(model::StepKind::execute) && !is_current_task(model::TaskKind::monitor);
  const double work = discrete ? std::max(progress(), current()->step.length) : progress();
  outcomes.push_back(outcome_for(index, OutcomeKind::success, work, {}));
  ++index;
  own_drop_failures = 0;
  reset_work();
  publish();
}

void MissionContext::fail_step(const std::string& reason) {
  if (idle()) return;
  outcomes.push_back(outcome_for(index, OutcomeKind::failure, progress(), reason));
  ++index;
  own_drop_failures = 0;
  reset_work();
  publish();
}

void MissionContext::update_battery() {
  const double charge = sensors().charge;
  if (charge < config.enough_charge) low_battery = true;
  if (battery_full()) low_battery = false;
}

void MissionContext::publish() {
  // Every key is written every time so that no leaf ever reads a previous step's value (an
  // unchanged key keeps its stored value, see put(); its sequence still counts the write).
  const Sensors& s = sensors();
  const QueuedStep* step = current();
  // Most ticks have the basis of the last publish: then the keys it determines are not
  // computed and compared again.
  const PublishBasis basis{step, queue.plan_version, queue.steps.size(), refuge};
  if (basis_ == basis) {
    publish_same(step, s.position);
  } else {
    basis_ = basis;
    basis_depot_ = depot_of(current_tool());
    publish_changed(step, s.position);
  }
  put_once(slots_.drop_tool, keys::drop_tool, std::string());
  put_once(slots_.drop_depot, keys::drop_depot, s.position);
}

void MissionContext::publish_changed(const QueuedStep* step, const model::Vec3& position) {
  const model::Vec3& home = refuge ? refuge->second : config.home_position;
  const std::string& home_station = refuge ? refuge->first : config.home_station;
  const bool recharge = step && step->step.kind == model::StepKind::recharge;
  PublishedSlots& k = slots_;
  PublishedValues& v = last_;
  put(k.home, v.home, keys::home, home);
  put(k.home_station, v.home_station, keys::home_station, home_station);
  put(k.place, v.place, keys::place, step ? step->place : position);
  put(k.step_start, keys::step_start, step ? step->step.start : now);
  put(k.step_end, keys::step_end, step ? step->step.end : now);
  put(k.step_length, keys::step_length, step ? step->step.length : 0.0);
  put(k.task_tool, v.task_tool, keys::task_tool, current_tool());
  put(k.worker, v.worker, keys::worker, step && step->task ? step->task->worker : kNoString);
  put(k.station, v.station, keys::station, step ? step->step.station : kNoString);
  // Unknown depot: act where the UAV is (the controller reports a failure if it cannot).
  put(k.tool_depot, v.tool_depot, keys::tool_depot, basis_depot_.value_or(position));
  put(k.charging_spot, v.charging_spot, keys::charging_spot, recharge ? step->place : home);
  put(k.charging_station, v.charging_station, keys::charging_station,
      recharge ? step->step.station : home_station);
}

void MissionContext::publish_same(const QueuedStep* step, const model::Vec3& position) {
  // The same values as publish_changed() writes: home, the strings, charging_spot and (with a
  // step, or a known depot) place and tool_depot follow from the basis alone.
  PublishedSlots& k = slots_;
  PublishedValues& v = last_;
  put_again(k.home, v.home, keys::home);
  put_again(k.home_station, v.home_station, keys::home_station);
  if (step) {
    put_again(k.place, v.place, keys::place);
  } else {
    put(k.place, v.place, keys::place, position);
  }
  put(k.step_start, keys::step_start, step ? step->step.start : now);
  put(k.step_end, keys::step_end, step ? step->step.end : now);
  put(k.step_length, keys::step_length, step ? step->step.length : 0.0);
  put_again(k.task_tool, v.task_tool, keys::task_tool);
  put_again(k.worker, v.worker, keys::worker);
  put_again(k.station, v.station, keys::station);
  if (basis_depot_) {
    put_again(k.tool_depot, v.tool_depot, keys::tool_depot);
  } else {
    put(k.tool_depot, v.tool_depot, keys::tool_depot, position);
  }
  put_again(k.charging_spot, v.charging_spot, keys::charging_spot);
  put_again(k.charging_station, v.charging_station, keys::charging_station);
}

void MissionContext::start(const bt::TreeNode* owner, const Command& command) {
  owner_ = owner;
  controller.start(command);
  forget_sensors();
}

void MissionContext::cancel(const bt::TreeNode* owner) {
  if (owner_ != nullptr && owner_ == owner) cancel_any();
}

void MissionContext::cancel_any() {
  if (owner_ != nullptr) {
    controller.cancel();
    forget_sensors();
  }
  owner_ = nullptr;
}

bool same_work(const QueuedStep& a, const QueuedStep& b, double tolerance) {
  if (a.step.kind != b.step.kind || a.step.task != b.step.task || a.step.slot != b.step.slot ||
      a.step.tool != b.step.tool || a.step.station != b.step.station) {
    return false;
  }
  if (model::distance(a.place, b.place) > tolerance) return false;
  if (a.task.has_value() != b.task.has_value()) return false;
  if (a.task) {
    const model::Task& x = *a.task;
    const model::Task& y = *b.task;
    if (x.kind != y.kind || x.worker != y.worker || x.tool != y.tool ||
        model::distance(x.position, y.position) > tolerance ||
        x.viewpoints.size() != y.viewpoints.size()) {
      return false;
    }
    for (std::size_t i = 0; i < x.viewpoints.size(); ++i) {
      if (model::distance(x.viewpoints[i], y.viewpoints[i]) > tolerance) return false;
    }
  }
  return true;
}

}  // namespace linecrew::agent::detail
