// The mission tree's leaf nodes: conditions read the mission state; stateful actions drive
// the low-level controller one command at a time and never block.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "linecrew/agent/mission_tree.hpp"
#include "linecrew/agent/timed_work.hpp"
#include "linecrew/agent/vec3_port.hpp"
#include "linecrew/bt/actions/stateful_action_node.hpp"
#include "linecrew/bt/factory.hpp"
#include "linecrew/check/tolerance.hpp"
#include "mission_context.hpp"

namespace linecrew::agent::detail {
namespace {

using bt::Status;
using model::Vec3;

/// Base of the controller-driven actions: start a command in on_start(), follow it with
/// poll() in on_running(), cancel it when halted (a new queue, an emergency, a preemption).
class ControllerAction : public bt::StatefulActionNode {
 public:
  ControllerAction(const bt::NodeConfig& config, MissionContext& ctx)
      : bt::StatefulActionNode(config), ctx_(ctx) {}

 protected:
  Status begin(const Command& command) {
    ctx_.start(this, command);
    return Status::Running;
  }
  /// Maps the controller's state to a status (recording failure reasons).
  Status follow() {
    if (ctx_.command_owner() != this) return fail("command lost");
    const CommandState state = ctx_.poll();
    switch (state.status) {
      case CommandStatus::running:
        return Status::Running;
      case CommandStatus::succeeded:
        ctx_.release(this);  // a finished command has nothing to cancel
        return Status::Success;
      case CommandStatus::failed:
        ctx_.release(this);
        return fail(state.failure_reason.empty()
                        ? std::string(to_string(command_kind())) + " failed"
                        : state.failure_reason);
      case CommandStatus::idle:
        break;
    }
    return fail("controller went idle");
  }
  Status on_running() override { return follow(); }
  void on_halted() override { ctx_.cancel(this); }
  Status fail(std::string reason) {
    ctx_.last_failure = std::move(reason);
    return Status::Failure;
  }
  virtual CommandKind command_kind() const = 0;
  template <class T>
  std::optional<T> in(const char* port) const {
    return get_input<T>(port);
  }
  /// Reads the port at `index` of the type's ports() list (the `k...` constants next to it):
  /// the ports a leaf reads every tick skip the lookup by name.
  template <class T>
  std::optional<T> in(std::size_t index) const {
    return get_input<T>(index);
  }

  MissionContext& ctx_;
};

/// GoTo(target, arrive_by): fly to a place. Landed with a known speed, the UAV stays on the
/// ground until it must leave to arrive by `arrive_by` (as the plan's timeline assumes), so no
/// unplanned hover drains the battery.
class GoTo final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static constexpr std::size_t kTarget = 0, kArriveBy = 1;  // in ports()
  static bt::PortsList ports() {
    return {bt::input_port<Vec3>("target", "where to fly"),
            bt::input_port<double>("arrive_by", "planned arrival time (optional)").optional()};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::go_to; }
  Status on_start() override {
    const auto target = in<Vec3>("target");
    if (!target) return fail("go to: no target");
    if (ctx_.near(*target)) return Status::Success;
    if (!must_leave(*target)) return Status::Running;  // stays landed, no command yet
    return fly(*target);
  }
  Status on_running() override {
    if (ctx_.command_owner() == this) return follow();
    const auto target = in<Vec3>(kTarget);
    if (!target) return fail("go to: no target");
    return must_leave(*target) ? fly(*target) : Status::Running;
  }

 private:
  bool must_leave(const Vec3& target) const {
    const Sensors& s = ctx_.sensors();
    const auto arrive_by = in<double>(kArriveBy);
    if (!s.landed || !arrive_by || ctx_.config.speed <= 0.0) return true;
    return ctx_.now >= *arrive_by - model::distance(s.position, target) / ctx_.config.speed - 1e-9;
  }
  Status fly(const Vec3& target) {
    Command c;
    c.kind = CommandKind::go_to;
    c.target = target;
    return begin(c);
  }
};

/// Base of the discrete work (an image, a hand-over): while the planner is silent for longer
/// than config.pause_after it is not started, and a running one is dropped; the UAV hovers
/// where it is and starts the work afresh once the planner is heard again.
class DiscreteWork : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;

 protected:
  virtual Status start_work() = 0;
  /// Checked every tick while the work's command runs: a status ends the work (a chase given up).
  virtual std::optional<Status> supervise() { return std::nullopt; }
  Status on_start() override {
    if (ctx_.paused) return hold();
    return start_work();
  }
  Status on_running() override {
    if (waiting_) {
      if (ctx_.paused) {
        // The hover is not in the plan: once it would cross the landing margin, go and land.
        if (ctx_.queue_slack() < -ctx_.margin_noise()) {
          ctx_.report_margin_short("hovering while the planner is silent");
        }
        return Status::Running;
      }
      waiting_ = false;
      return start_work();
    }
    if (ctx_.paused && ctx_.command_owner() == this &&
        ctx_.poll().status == CommandStatus::running) {
      ctx_.cancel(this);
      ctx_.stop_work();
      return hold();
    }
    if (const auto stop = supervise()) return *stop;
    return follow();
  }
  void on_halted() override {
    waiting_ = false;
    ControllerAction::on_halted();
  }

 private:
  Status hold() {
    Command c;
    c.kind = CommandKind::hold;
    c.target = ctx_.sensors().position;
    waiting_ = true;
    return begin(c);
  }
  bool waiting_ = false;
};

/// TakeImage(target, duration): one image of the waypoint, `duration` seconds of work. A new
/// queue that keeps the step but asks for another amount of work (a fragment piece the
/// planner shortened or lengthened) re-times the running command to what is left.
class TakeImage final : public DiscreteWork {
 public:
  using DiscreteWork::DiscreteWork;
  static bt::PortsList ports() {
    return {bt::input_port<Vec3>("target", "the waypoint").optional(),
            bt::input_port<double>("duration", "seconds of work").with_default("0")};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::take_image; }
  Status start_work() override {
    ctx_.begin_work();
    return issue();
  }
  std::optional<Status> supervise() override {
    // Read every tick: the step's length follows the queue in force.
    if (ctx_.command_owner() == this && work_left().moved_from(issued_end_)) issue();
    return std::nullopt;
  }

 private:
  TimedWork work_left() const {
    return timed_work(ctx_.now, in<double>("duration").value_or(0.0), ctx_.progress());
  }
  /// The image command for the work left (all of it at the start; none left: at once).
  Status issue() {
    const TimedWork work = work_left();
    Command c;
    c.kind = CommandKind::take_image;
    c.target = in<Vec3>("target").value_or(ctx_.sensors().position);
    c.duration = std::max(0.0, work.left);
    issued_end_ = work.end;
    return begin(c);
  }
  double issued_end_ = 0.0;
};

/// MonitorWorker(worker, target, until, length): hold the viewpoint watching the worker until
/// the fragment's work (`length` s, when given) is done, else until its time `until` is up (or
/// the tree is halted because the planner took it away).
class MonitorWorker final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static constexpr std::size_t kTarget = 1, kUntil = 2, kLength = 3;  // in ports()
  static bt::PortsList ports() {
    return {bt::input_port<std::string>("worker", "worker id").with_default(""),
            bt::input_port<Vec3>("target", "the viewpoint").optional(),
            bt::input_port<double>("until", "end time of the fragment"),
            bt::input_port<double>("length", "seconds of work the fragment asks for").optional()};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::monitor; }
  Status on_start() override {
    const auto until = in<double>("until");
    if (!until) return fail("monitor: no end time");
    const bool full_length = ctx_.config.late_monitor_full_length && in<double>("length");
    if (ctx_.now >= *until && !full_length) {
      return fail("monitor: the fragment's time was over on arrival");
    }
    ctx_.begin_work();
    const Status status = issue();
    if (ctx_.now >= *until) check_margin(until);  // a late fragment, before it spends anything
    return status;
  }
  Status on_running() override {
    // Read every tick: a new queue keeping this step may move its end. With a length the
    // fragment's work decides (a late start still monitors the whole fragment), else the time.
    const auto length = in<double>(kLength);
    const auto until = in<double>(kUntil);
    const bool over =
        length ? check::at_least(ctx_.progress(), *length) : (until && ctx_.now >= *until);
    if (over) {
      ctx_.cancel(this);
      return Status::Success;
    }
    // A new queue that asks for more or less work than the command was given re-times it.
    if (length && ctx_.command_owner() == this &&
        timed_work(ctx_.now, *length, ctx_.progress()).moved_from(issued_end_))
      issue();
    check_margin(until);
    const Status status = follow();
    // The controller ended the timed work itself, at its exact time within the step.
    if (status == Status::Success && length) ctx_.finish_work(*length);
    return status;
  }

 private:
  /// Starts the monitor command; with a length it lasts the work left, so the controller ends
  /// it within the step instead of on the next tick (which would work up to a tick longer than
  /// the plan gives energy for).
  Status issue() {
    Command c;
    c.kind = CommandKind::monitor;
    c.worker = in<std::string>("worker").value_or("");
    c.target = in<Vec3>("target").value_or(ctx_.sensors().position);
    // Without a length the time decides: an open-ended command (the tree ends it).
    issued_end_ = std::numeric_limits<double>::infinity();
    if (const auto length = in<double>("length")) {
      const TimedWork work = timed_work(ctx_.now, *length, ctx_.progress());
      issued_end_ = work.end;
      c.duration = std::max(0.0, work.end - ctx_.now);
    }
    return begin(c);
  }
  double issued_end_ = 0.0;

  /// Monitoring past the fragment's end, or away from the viewpoint (the controller follows a
  /// walking worker), is not in the plan: once the rest of the queue would cross the landing
  /// margin the agent stops and goes to land.
  void check_margin(const std::optional<double>& until) {
    if (ctx_.command_owner() != this) return;
    const bool late = until && ctx_.now > *until;
    const auto target = in<Vec3>(kTarget);
    const bool away =
        target && model::distance(ctx_.sensors().position, *target) > ctx_.config.arrival_tolerance;
    if ((late || away) && ctx_.queue_slack() < -ctx_.margin_noise()) {
      ctx_.report_margin_short(late ? "monitor: the late fragment's full length"
                                    : "monitor: following the worker");
    }
  }
};

/// PickTool(tool): pick the tool at the depot where the UAV is.
class PickTool final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static bt::PortsList ports() { return {bt::input_port<std::string>("tool", "tool id")}; }

 protected:
  CommandKind command_kind() const override { return CommandKind::pick_tool; }
  Status on_start() override {
    const std::string tool = in<std::string>("tool").value_or("");
    if (tool.empty()) return fail("pick tool: no tool named");
    const Sensors s = ctx_.sensors();
    if (s.has_tool && s.tool == tool) return Status::Success;
    if (s.has_tool) return fail("pick tool: already carrying " + s.tool);
    Command c;
    c.kind = CommandKind::pick_tool;
    c.tool = tool;
    c.target = s.position;
    c.duration = ctx_.tool_handling_duration();
    return begin(c);
  }
};

/// DropTool(tool): drop the carried tool (if it is `tool`, or any when empty) where it is.
class DropTool final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static bt::PortsList ports() {
    return {
        bt::input_port<std::string>("tool", "tool id; empty: the carried one").with_default("")};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::drop_tool; }
  Status on_start() override {
    const std::string tool = in<std::string>("tool").value_or("");
    const Sensors s = ctx_.sensors();
    if (!s.has_tool || (!tool.empty() && s.tool != tool))
      return Status::Success;  // nothing to drop
    Command c;
    c.kind = CommandKind::drop_tool;
    c.tool = s.tool;
    c.target = s.position;
    c.duration = ctx_.tool_handling_duration();
    return begin(c);
  }
};

/// DeliverTool(tool, worker, duration, target): hand the carried tool over to the worker.
class DeliverTool final : public DiscreteWork {
 public:
  using DiscreteWork::DiscreteWork;
  static bt::PortsList ports() {
    return {bt::input_port<std::string>("tool", "tool id").with_default(""),
            bt::input_port<std::string>("worker", "worker id").with_default(""),
            bt::input_port<double>("duration", "seconds of work").with_default("0"),
            bt::input_port<Vec3>("target", "where the worker is").optional()};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::hand_over_tool; }
  Status start_work() override {
    const std::string tool = in<std::string>("tool").value_or("");
    const Sensors s = ctx_.sensors();
    if (!s.has_tool || (!tool.empty() && s.tool != tool)) {
      return fail("deliver: tool " + (tool.empty() ? std::string("(any)") : tool) + " not carried");
    }
    Command c;
    c.kind = CommandKind::hand_over_tool;
    c.tool = s.tool;
    c.worker = in<std::string>("worker").value_or("");
    c.duration = in<double>("duration").value_or(0.0);
    c.target = in<Vec3>("target").value_or(s.position);
    ctx_.begin_work();
    started_ = ctx_.now;
    commanded_ = c.duration;  // a new queue keeping the step shortens its length, not this command
    return begin(c);
  }
  /// The controller follows a worker who walks away; the plan gave neither the time nor the
  /// energy for it: bounded in time and distance, and by the landing margin.
  std::optional<Status> supervise() override {
    if (ctx_.command_owner() != this) return std::nullopt;
    const auto target = in<Vec3>("target");
    if (!target) return std::nullopt;
    const double away = model::distance(ctx_.sensors().position, *target);
    const double lasted = ctx_.now - started_;
    if (away > ctx_.config.max_chase_distance || lasted > commanded_ + ctx_.config.max_chase_time) {
      ctx_.cancel(this);
      return fail("hand-over: worker out of reach (" + std::to_string(away) +
                  " m from the planned place after " + std::to_string(lasted) + " s)");
    }
    if (away > ctx_.config.arrival_tolerance && ctx_.queue_slack() < -ctx_.margin_noise()) {
      ctx_.report_margin_short("hand-over: chasing the worker");
    }
    return std::nullopt;
  }

 private:
  double started_ = 0.0;
  double commanded_ = 0.0;
};

/// LandAndRecharge(station, until): land at the station where the UAV is and charge to full;
/// with `until`, stop (SUCCESS) at that time even if not full (a planned wait at a station).
class LandAndRecharge final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static constexpr std::size_t kUntil = 1;  // in ports()
  static bt::PortsList ports() {
    return {bt::input_port<std::string>("station", "station id").with_default(""),
            bt::input_port<double>("until", "stop charging at this time (optional)").optional()};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::land_and_charge; }
  bool time_up() const {
    const auto until = in<double>(kUntil);
    return until && ctx_.now >= *until;
  }
  Status on_running() override {
    if (time_up()) {
      ctx_.cancel(this);
      return Status::Success;
    }
    return follow();
  }
  Status on_start() override {
    if (time_up()) return Status::Success;
    Command c;
    c.kind = CommandKind::land_and_charge;
    c.station = in<std::string>("station").value_or("");
    c.target = ctx_.sensors().position;
    return begin(c);
  }
};

/// WaitUntil(time): hover (or stay landed) until an absolute time; at once when it is past.
class WaitUntil final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static constexpr std::size_t kTime = 0;  // in ports()
  static bt::PortsList ports() {
    return {bt::input_port<double>("time", "absolute time to wait for")};
  }

 protected:
  CommandKind command_kind() const override { return CommandKind::hold; }
  Status on_start() override {
    const auto time = in<double>("time");
    if (!time) return fail("wait: no time");
    if (ctx_.now >= *time) return Status::Success;
    return hold_until(*time);
  }
  Status on_running() override {
    const auto time = in<double>(kTime);
    if (!time || ctx_.now >= *time) {
      ctx_.cancel(this);
      return Status::Success;
    }
    if (ctx_.command_owner() == this && *time != until_) return hold_until(*time);  // moved
    return follow();
  }

 private:
  /// A timed hold: the controller ends it at `time` within its step, so the next command
  /// starts on time instead of a tick later (a tick of hover the plan did not give).
  Status hold_until(double time) {
    Command c;
    c.kind = CommandKind::hold;
    c.target = ctx_.sensors().position;
    c.duration = time - ctx_.now;
    until_ = time;
    return begin(c);
  }
  double until_ = 0.0;
};

/// LandAtOnce: land where the UAV is, away from any station (no station within reach); SUCCESS
/// once landed. The last resort of a UAV that would otherwise fall out of the sky.
class LandAtOnce final : public ControllerAction {
 public:
  using ControllerAction::ControllerAction;
  static bt::PortsList ports() { return {}; }

 protected:
  CommandKind command_kind() const override { return CommandKind::land; }
  Status on_start() override {
    const Sensors s = ctx_.sensors();
    if (s.landed) return Status::Success;
    Command c;
    c.kind = CommandKind::land;
    c.target = s.position;
    return begin(c);
  }
  Status on_running() override {
    if (ctx_.sensors().landed) {
      ctx_.release(this);  // landed, it stays on the ground; nothing to cancel
      return Status::Success;
    }
    return follow();
  }
};

bt::PortsList target_port() {
  return {bt::input_port<Vec3>("target", "the place")};
}

}  // namespace

void register_mission_leaves(bt::Factory& f, MissionContext& ctx) {
  MissionContext* c = &ctx;
  auto cond = [&f](const char* id, auto fn, bt::PortsList ports = {}) {
    f.register_condition(
        id, [fn](bt::TreeNode& node) { return fn(node) ? Status::Success : Status::Failure; },
        std::move(ports));
  };
  // --- conditions ----------------------------------------------------------------------
  cond("IsEmergency", [c](bt::TreeNode&) { return c->emergency; });
  cond("IsMissionOver", [c](bt::TreeNode&) { return c->mission_over(); });
  cond("IsBatteryEnough", [c](bt::TreeNode&) { return !c->low_battery; });
  cond("IsBatteryFull", [c](bt::TreeNode&) { return c->battery_full(); });
  cond("IsIdle", [c](bt::TreeNode&) { return c->idle(); });
  cond("IsTaskInspect",
       [c](bt::TreeNode&) { return c->is_current_task(model::TaskKind::inspect); });
  cond("IsTaskMonitor",
       [c](bt::TreeNode&) { return c->is_current_task(model::TaskKind::monitor); });
  cond("IsTaskDeliver",
       [c](bt::TreeNode&) { return c->is_current_task(model::TaskKind::deliver); });
  cond("IsTaskRecharge", [c](bt::TreeNode&) { return c->is_current(model::StepKind::recharge); });
  cond("IsTaskWait", [c](bt::TreeNode&) { return c->is_current(model::StepKind::wait); });
  cond("IsTaskPickTool", [c](bt::TreeNode&) { return c->is_current(model::StepKind::pick_tool); });
  cond("IsTaskDropTool", [c](bt::TreeNode&) { return c->is_current(model::StepKind::drop_tool); });
  // One behaviour, several names: the figures distinguish what the place is.
  for (const char* id : {"IsNearStation", "IsNearWaypoint", "IsNearWorker", "IsNearChargingSpot",
                         "IsNearDepot", "IsNearPlace"}) {
    cond(
        id,
        [c](bt::TreeNode& node) {
          // target_port() declares one port: index 0 (read every tick; no lookup by name).
          const auto target = node.get_input<Vec3>(std::size_t{0});
          return target && c->near(*target);
        },
        target_port());
  }
  cond("HasTool",
       [c](bt::TreeNode& node) {
         const Sensors& s = c->sensors();
         const std::string tool = node.get_input<std::string>("tool").value_or("");
         return s.has_tool && (tool.empty() || s.tool == tool);
       },
       {bt::input_port<std::string>("tool", "tool id; empty: any").with_default("")});
  cond("NeedToDropTool",
       [c](bt::TreeNode& node) {
         const auto tool = c->tool_to_drop();
         if (!tool) return false;
         node.set_output("tool", *tool);
         node.set_output("depot", c->depot_of(*tool).value_or(c->sensors().position));
         return true;
       },
       {bt::output_port<std::string>("tool", "the tool to drop"),
        bt::output_port<Vec3>("depot", "where to drop it")});
  cond("IsLanded", [c](bt::TreeNode&) { return c->sensors().landed; });
  cond("IsStationOutOfReach",
       [c](bt::TreeNode& node) {
         const auto target = node.get_input<Vec3>("target");
         return target && c->out_of_reach(*target);
       },
       {bt::input_port<Vec3>("target", "the station")});
  cond("CanAffordToolDetour",
       [c](bt::TreeNode& node) {
         const auto target = node.get_input<Vec3>("target");
         if (!target) return false;
         std::string why;
         if (c->detour_fits(*target, c->tool_handling_duration(),
                            node.get_input<bool>("on_time").value_or(false), why)) {
           return true;
         }
         c->last_failure = "landing margin: " + why;
         return false;
       },
       {bt::input_port<Vec3>("target", "the depot"),
        bt::input_port<bool>("on_time", "also keep the current step on time")
            .with_default("false")});
  cond("IsLandedWait", [c](bt::TreeNode&) {
    const QueuedStep* step = c->current();
    return step != nullptr && step->step.kind == model::StepKind::wait &&
           !step->step.station.empty();
  });

  // --- step bookkeeping ----------------------------------------------------------------
  f.register_sync_action("CompleteStep", [c](bt::TreeNode&) {
    c->complete_step();
    return Status::Success;
  });
  // Counts a failed own tool drop (Drop Tool Tree) and fails, so that the tree behaves as
  // without it; after AgentConfig::max_own_drop_attempts, NeedToDropTool stops asking.
  f.register_sync_action("NoteToolDropFailure", [c](bt::TreeNode&) {
    ++c->own_drop_failures;
    return Status::Failure;
  });
  f.register_sync_action("ReportStepFailure", [c](bt::TreeNode&) {
    c->fail_step(c->last_failure.empty() ? std::string("step could not be executed")
                                         : c->last_failure);
    return Status::Success;
  });

  // --- controller actions ------------------------------------------------------------------
  auto action = [&f, c]<class T>(const char* id, bt::PortsList ports) {
    f.register_builder(
        id, [c](const bt::NodeConfig& config) { return std::make_unique<T>(config, *c); },
        std::move(ports), bt::NodeKind::Action);
  };
  action.operator()<GoTo>("GoTo", GoTo::ports());
  action.operator()<TakeImage>("TakeImage", TakeImage::ports());
  action.operator()<MonitorWorker>("MonitorWorker", MonitorWorker::ports());
  action.operator()<PickTool>("PickTool", PickTool::ports());
  action.operator()<DropTool>("DropTool", DropTool::ports());
  action.operator()<DeliverTool>("DeliverTool", DeliverTool::ports());
  action.operator()<LandAndRecharge>("LandAndRecharge", LandAndRecharge::ports());
  action.operator()<WaitUntil>("WaitUntil", WaitUntil::ports());
  action.operator()<LandAtOnce>("LandAtOnce", LandAtOnce::ports());
}

}  // namespace linecrew::agent::detail

namespace linecrew::agent {

const std::vector<std::string_view>& mission_leaf_types() {
  static const std::vector<std::string_view> names = {"IsEmergency",
                                                      "IsMissionOver",
                                                      "IsBatteryEnough",
                                                      "IsBatteryFull",
                                                      "IsIdle",
                                                      "IsTaskInspect",
                                                      "IsTaskMonitor",
                                                      "IsTaskDeliver",
                                                      "IsTaskRecharge",
                                                      "IsTaskWait",
                                                      "IsTaskPickTool",
                                                      "IsTaskDropTool",
                                                      "IsNearStation",
                                                      "IsNearWaypoint",
                                                      "IsNearWorker",
                                                      "IsNearChargingSpot",
                                                      "IsNearDepot",
                                                      "IsNearPlace",
                                                      "HasTool",
                                                      "NeedToDropTool",
                                                      "IsLanded",
                                                      "IsLandedWait",
                                                      "IsStationOutOfReach",
                                                      "CanAffordToolDetour",
                                                      "CompleteStep",
                                                      "ReportStepFailure",
                                                      "NoteToolDropFailure",
                                                      "GoTo",
                                                      "TakeImage",
                                                      "MonitorWorker",
                                                      "PickTool",
                                                      "DropTool",
                                                      "DeliverTool",
                                                      "LandAndRecharge",
                                                      "WaitUntil",
                                                      "LandAtOnce"};
  return names;
}

}  // namespace linecrew::agent
