// The Agent Behavior Manager: message handling, emergency protocol and feedback around the
// mission tree. Everything happens inside tick(); receive() only stores messages.
#include "linecrew/agent/agent.hpp"

#include <utility>

#include "linecrew/agent/mission_tree.hpp"
#include "linecrew/bt/factory.hpp"
#include "linecrew/bt/tree.hpp"
#include "linecrew/check/tolerance.hpp"
#include "mission_context.hpp"

namespace linecrew::agent {

namespace detail {
extern const std::string_view kDefaultMissionTreeXml;
}  // namespace detail

std::string_view default_mission_tree_xml() {
  return detail::kDefaultMissionTreeXml;
}

struct AgentBehaviorManager::Impl {
  Impl(AgentConfig cfg, Controller& controller) : config(std::move(cfg)), ctx(config, controller) {
    detail::register_mission_leaves(factory, ctx);
    // Every key exists in the root scope before loading, so auto-remapped subtrees share it.
    ctx.publish();
    const std::string_view xml =
        config.tree_xml.empty() ? default_mission_tree_xml() : std::string_view(config.tree_xml);
    tree = factory.create_tree_from_text(xml, ctx.blackboard,
                                         config.tree_xml.empty() ? "mission.xml" : "<custom tree>");
  }

  void apply(const TaskQueue& next);
  void trigger_emergency(const std::string& reason);
  /// The checks of every tick before the tree runs: battery critical, landing margin (and, for
  /// a queue just applied, whether it keeps the margin from where the UAV really is), link.
  void check_emergencies(bool fresh_queue);
  /// Chooses or forgets the refuge station and writes the blackboard.
  void prepare();
  /// Ticks the tree; when a step ended during the tick, ticks again (bounded) so the next step's
  /// command starts on this tick rather than leaving the UAV a tick without one.
  bt::Status run_tree();

  AgentConfig config;
  detail::MissionContext ctx;
  bt::Factory factory;
  bt::Tree tree;
  std::optional<TaskQueue> pending;
  bool heard = false;  ///< planner contact since the last tick
  std::optional<double> last_heard;
  std::optional<double> last_beacon;
  bool force_beacon = false;
  bool was_awaiting = false;
};

void AgentBehaviorManager::Impl::apply(const TaskQueue& next) {
  if (next.plan_version <= ctx.queue.plan_version) return;
  const QueuedStep* cur = ctx.current();
  // The same work under a new plan continues untouched; anything else (another kind, but also
  // another worker, waypoint or viewpoint of the same kind) halts the running action.
  // Work the new plan starts only later is not continued either: until then the plan gives the
  // UAV a hover, not work, and the energy for nothing more.
  const bool later = cur != nullptr && cur->step.kind == model::StepKind::execute &&
                     !next.steps.empty() &&
                     next.steps.front().step.start > ctx.now + check::kTolerance;
  const bool keep = cur != nullptr && !ctx.emergency && !next.steps.empty() && !later &&
                    detail::same_work(*cur, next.steps.front(), config.arrival_tolerance);
  if (keep) {
    ctx.rebase_work(cur->step.offset, next.steps.front().step.offset);
  } else {
    if (cur != nullptr) {
      ctx.outcomes.push_back(
          ctx.outcome_for(ctx.index, OutcomeKind::halted, ctx.progress(),
                          "replaced by plan version " + std::to_string(next.plan_version)));
    }
    tree.halt();
    ctx.cancel_any();
    ctx.reset_work();
  }
  ctx.queue = next;
  ctx.index = 0;
  ctx.own_drop_failures = 0;
  ctx.refuge = nullptr;
  ctx.emergency = false;
  ctx.emergency_reason.clear();
  ctx.publish();
}

void AgentBehaviorManager::Impl::trigger_emergency(const std::string& reason) {
  tree.halt();  // the running action cancels its command
  ctx.cancel_any();
  if (!ctx.idle()) {
    ctx.outcomes.push_back(
        ctx.outcome_for(ctx.index, OutcomeKind::failure, ctx.progress(), reason));
    for (std::size_t i = ctx.index + 1; i < ctx.queue.steps.size(); ++i) {
      if (ctx.queue.steps[i].step.kind == model::StepKind::execute) {
        ctx.outcomes.push_back(ctx.outcome_for(i, OutcomeKind::failure, 0.0, reason));
      }
    }
  }
  ctx.queue.steps.clear();  // the version stays: only a newer plan is accepted
  ctx.index = 0;
  ctx.reset_work();
  ctx.emergency = true;
  ctx.emergency_reason = reason;
  force_beacon = true;
  ctx.publish();
}

AgentBehaviorManager::AgentBehaviorManager(AgentConfig config, Controller& controller)
    : impl_(std::make_unique<Impl>(std::move(config), controller)) {}
AgentBehaviorManager::~AgentBehaviorManager() = default;
AgentBehaviorManager::AgentBehaviorManager(AgentBehaviorManager&&) noexcept = default;
AgentBehaviorManager& AgentBehaviorManager::operator=(AgentBehaviorManager&&) noexcept = default;

void AgentBehaviorManager::receive(const TaskQueue& queue) {
  Impl& m = *impl_;
  if (!queue.uav.empty() && queue.uav != m.config.uav_id) return;
  m.heard = true;
  const std::uint64_t held = m.pending ? m.pending->plan_version : m.ctx.queue.plan_version;
  if (queue.plan_version <= held) return;  // stale or duplicate
  m.pending = queue;
}

void AgentBehaviorManager::receive(const PlannerBeacon& /*beacon*/) {
  impl_->heard = true;
}

void AgentBehaviorManager::Impl::check_emergencies(bool fresh_queue) {
  if (ctx.emergency) return;
  // A reference: nothing below refreshes the snapshot before its last use of `s`.
  const Sensors& s = ctx.sensors();
  const QueuedStep* cur = ctx.current();
  const bool recharging = ctx.is_current(model::StepKind::recharge);
  // Landed, or already on the way to a planned recharge, the UAV is doing the right thing.
  if (s.charge < config.critical_charge && !s.landed && !recharging) {
    trigger_emergency("battery critical");
    return;
  }
  // The landing margin: reserve + the flight to the nearest station no longer covered (or the
  // planned recharge's station out of reach): straight to the nearest station, once per plan.
  bool short_of_margin = false;
  if (ctx.landing && !s.landed) {
    if (recharging) {
      const StationPlace* nearest = ctx.landing->nearest_station(s.position);
      short_of_margin =
          nearest && ctx.out_of_reach(cur->place) && !ctx.out_of_reach(nearest->second);
    } else {
      short_of_margin = ctx.short_of_landing_margin();
    }
  }
  // A plan made from an old state (a beacon from before a drop-out) may ask for more than the
  // battery holds: followed, it would cross the reserve. A plan sending the UAV to a recharge
  // first is the planner's answer to a short battery already.
  if (ctx.landing && fresh_queue && !ctx.idle() && !recharging) {
    short_of_margin = short_of_margin || ctx.queue_slack() < -ctx.margin_noise();
  }
  if (short_of_margin && ctx.margin_reported != ctx.queue.plan_version) {
    ctx.margin_reported = ctx.queue.plan_version;
    trigger_emergency("battery critical");
    return;
  }
  if (!ctx.link_ok) trigger_emergency("planner link lost");
}

void AgentBehaviorManager::Impl::prepare() {
  // Nothing planned (queue done, before the first one, emergency) or recharging on its own:
  // the nearest station, chosen once, is where the agent lands.
  if (ctx.emergency || ctx.idle() || ctx.low_battery) {
    ctx.choose_refuge();
  } else {
    ctx.refuge = nullptr;
  }
  ctx.publish();
}

bt::Status AgentBehaviorManager::Impl::run_tree() {
  constexpr int kMaxPasses = 4;  // a step may end, the next start, within one tick; bounded
  bt::Status status = bt::Status::Idle;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    const std::uint64_t version = ctx.queue.plan_version;
    const std::size_t index = ctx.index;
    const bool was_emergency = ctx.emergency;
    status = tree.tick_once();
    if (!ctx.margin_short.empty()) {
      // A leaf's unplanned activity would cross the landing margin: go and land now.
      ctx.margin_short.clear();
      if (!ctx.emergency) trigger_emergency("battery critical");
    }
    const bool changed =
        ctx.queue.plan_version != version || ctx.index != index || ctx.emergency != was_emergency;
    if (!changed || (status == bt::Status::Running && ctx.emergency == was_emergency)) break;
    prepare();
  }
  return status;
}

bt::Status AgentBehaviorManager::tick(double now) {
  Impl& m = *impl_;
  auto& ctx = m.ctx;
  ctx.now = now;
  ctx.forget_sensors();  // the world moved since the last tick
  m.tree.clock().set_time(now);

  // Watchdog: contact is stamped with the tick that sees it; the first tick starts the clock.
  if (m.heard || !m.last_heard) m.last_heard = now;
  m.heard = false;
  ctx.link_ok =
      m.config.watchdog_timeout <= 0.0 || now - *m.last_heard <= m.config.watchdog_timeout;
  ctx.paused = m.config.pause_after > 0.0 && now - *m.last_heard > m.config.pause_after;

  const bool fresh_queue = m.pending && m.pending->plan_version > ctx.queue.plan_version;
  if (m.pending) {
    const TaskQueue next = std::move(*m.pending);
    m.pending.reset();
    m.apply(next);
  }

  ctx.update_battery();
  m.check_emergencies(fresh_queue);
  m.prepare();
  const bool awaiting = ctx.emergency && ctx.link_ok;
  if (awaiting && !m.was_awaiting) m.force_beacon = true;  // report state when the link is back
  m.was_awaiting = awaiting;
  const bt::Status status = m.run_tree();
  if (ctx.emergency && !m.was_awaiting && ctx.link_ok) {
    m.force_beacon = true;  // started during the tree's tick (landing margin): report at once
    m.was_awaiting = true;
  }
  return status;
}

Beacon AgentBehaviorManager::beacon(double now) const {
  const Impl& m = *impl_;
  const auto& ctx = m.ctx;
  const Sensors s = ctx.controller.sensors();  // between ticks: the controller, not the tick's copy
  Beacon b;
  b.uav = m.config.uav_id;
  b.time = now;
  b.plan_version = ctx.queue.plan_version;
  if (const QueuedStep* cur = ctx.current()) {
    b.current_step = static_cast<int>(ctx.index);
    b.current_task = cur->step.task;
    b.current_kind = std::string(model::to_string(cur->step.kind));
    b.progress = ctx.progress();
  } else {
    b.current_kind = "idle";
  }
  b.bt_status = std::string(bt::to_string(m.tree.root_status()));
  b.charge = s.charge;
  b.position = s.position;
  b.tool = s.has_tool ? s.tool : std::string();
  b.landed = s.landed;
  b.emergency = ctx.emergency;
  b.awaiting_plan = awaiting_plan();
  return b;
}

std::optional<Beacon> AgentBehaviorManager::poll_beacon(double now) {
  Impl& m = *impl_;
  if (m.last_beacon && !m.force_beacon && now - *m.last_beacon < m.config.beacon_period - 1e-9) {
    return std::nullopt;
  }
  m.last_beacon = now;
  m.force_beacon = false;
  return beacon(now);
}

std::vector<TaskOutcome> AgentBehaviorManager::take_outcomes() {
  return std::exchange(impl_->ctx.outcomes, {});
}

bool AgentBehaviorManager::emergency() const {
  return impl_->ctx.emergency;
}
bool AgentBehaviorManager::awaiting_plan() const {
  return impl_->ctx.emergency && impl_->ctx.link_ok;
}
std::uint64_t AgentBehaviorManager::plan_version() const {
  return impl_->ctx.queue.plan_version;
}
const TaskQueue& AgentBehaviorManager::queue() const {
  return impl_->ctx.queue;
}
std::optional<std::size_t> AgentBehaviorManager::current_step() const {
  if (impl_->ctx.idle()) return std::nullopt;
  return impl_->ctx.index;
}
bt::Tree& AgentBehaviorManager::tree() {
  return impl_->tree;
}
const AgentConfig& AgentBehaviorManager::config() const {
  return impl_->config;
}

}  // namespace linecrew::agent
