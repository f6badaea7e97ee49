#pragma once
/// \file What the simulator needs of an on-board agent, and the built-in plan follower.
///
/// The simulator talks to agents only through AgentPort, so the behavior-tree Agent Behavior
/// Manager (agent::AgentBehaviorManager, through an adapter) and the minimal PlanFollower
/// below are interchangeable: SimConfig::agent chooses.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "linecrew/agent/controller.hpp"
#include "linecrew/agent/landing_margin.hpp"
#include "linecrew/agent/messages.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/sim_config.hpp"

namespace linecrew::sim {

/// One UAV's on-board agent as the simulator drives it.
class AgentPort {
 public:
  virtual ~AgentPort() = default;
  virtual void receive(const agent::TaskQueue& queue) = 0;
  virtual void receive(const agent::PlannerBeacon& beacon) = 0;
  /// One control period: read the controller, advance the mission logic, command it.
  virtual void tick(double now) = 0;
  /// The agent's report now (also sent right after outcomes, and before every replan).
  virtual agent::Beacon beacon(double now) = 0;
  /// Append the outcomes produced since the last call to `out`.
  virtual void take_outcomes(std::vector<agent::TaskOutcome>& out) = 0;
  /// Root status of its mission logic, for traces ("running", "idle", "emergency", ...).
  virtual std::string_view status() const = 0;
};

/// Settings of the plan follower.
struct FollowerConfig {
  std::string uav;
  model::Vec3 home = model::Vec3::Zero();  ///< station to land at in an emergency
  std::string home_station;
  /// Stations (id, position): with its queue done, or in an emergency, the UAV lands at the
  /// nearest one instead of hovering its battery away. Empty: `home`.
  std::vector<std::pair<std::string, model::Vec3>> stations;
  double planner_timeout = 4.0;  ///< planner silence → emergency (go home, land, wait)
  /// Planner silence after which discrete work (images, hand-overs) is not started or finished:
  /// the planner could not hear of it and might give it to another UAV. Monitoring goes on.
  double pause_after = 1.5;
  double tool_handling_time = 5.0;
  /// "At the place" means within this distance (m); the controller stops a go_to within its
  /// own arrival tolerance, so this should be at least that.
  double arrival_tolerance = 0.1;
  /// The UAV's battery as planned (reserve, rates). Set, the follower never spends energy its
  /// plan did not give it without checking the landing margin (agent::LandingMargin, the same
  /// arithmetic as the behavior-tree agent's; docs/sim.md "Agents"). Unset: no such checks
  /// (the hand-over chase bounds still apply).
  std::optional<model::BatterySpec> battery;
  /// The arithmetic of those checks; nullptr: the constant-rate default. Must outlive the
  /// follower.
  const battery::BatteryModel* battery_model = nullptr;
  /// Shortfall against the landing margin (fraction of capacity) treated as execution noise.
  double margin_noise = 0.01;
  /// A hand-over whose worker walks away is given up this far (m) from the planned place ...
  double max_chase_distance = 15.0;
  /// ... or this long (s) beyond its planned length.
  double max_chase_time = 10.0;
};

/// Where `uav` lands on its own: its home station (its start position when that is unknown).
model::Vec3 home_position(const model::Uav& uav, const model::Scenario& scenario);
/// The scenario's stations as (id, position), the form both agents are configured with.
std::vector<std::pair<std::string, model::Vec3>> station_places(const model::World& world);
/// The plan follower's settings for `uav` in a simulation with `config`.
FollowerConfig follower_config(const model::Uav& uav, const model::Scenario& scenario,
                               const SimConfig& config);

/// A minimal agent without a behavior tree: executes its queue step by step exactly as plans
/// are meant to run (leave a station just in time, travel, hover until the step's start, do
/// the step), reports outcomes, continues work in progress across a new queue (when the new
/// plan has it going on now), and runs the emergency protocol on planner silence and, with a
/// battery configured, when the landing margin is crossed. The reference executor for the
/// simulator.
class PlanFollower final : public AgentPort {
 public:
  PlanFollower(FollowerConfig config, agent::Controller& controller, double speed);

  void receive(const agent::TaskQueue& queue) override;
  void receive(const agent::PlannerBeacon& beacon) override;
  void tick(double now) override;
  agent::Beacon beacon(double now) override;
  void take_outcomes(std::vector<agent::TaskOutcome>& out) override;
  std::string_view status() const override;

 private:
  enum class Phase { begin, depart_wait, travel, pre_wait, perform };
  /// Runs the queue's steps from the current phase; a few transitions may happen in one tick.
  void run_steps(double now, bool silent);
  /// The perform phase of the current step; true when the step ended (the next may begin).
  bool perform(double now);
  /// Would going on cross the landing margin (or the planned station be out of reach)?
  bool margin_short(double now, bool silent) const;
  /// Slack of the rest of the queue followed from where the UAV is now.
  double queue_slack(double now) const;
  /// Battery emergency: the current and remaining execute steps are reported halted, the UAV
  /// goes to land at the nearest station and asks for a plan.
  void battery_emergency(double now);
  void begin_step(double now);
  void start_perform(double now);
  void end_step(double now, agent::OutcomeKind kind, std::string reason);
  void halt_current(double now, const char* reason);
  agent::Command perform_command(const agent::QueuedStep& step) const;
  void issue(const agent::Command& command);
  /// Hover (or stay landed) until further notice: one hold command, not one per tick.
  void hold_once(double duration = 0.0);  // hold; with a duration, a timed one
  /// Fly to the nearest station and land there (queue done, or emergency); out of its reach,
  /// land where it is.
  void go_land();
  bool landing_ = false;  // go_land in progress
  std::string landing_station_;
  bool discrete(const agent::QueuedStep& step) const;
  bool same_work(const agent::QueuedStep& a, const agent::QueuedStep& b) const;

  FollowerConfig config_;
  agent::Controller* controller_;
  double speed_;
  agent::TaskQueue queue_;
  std::size_t index_ = 0;
  Phase phase_ = Phase::begin;
  bool has_queue_ = false;
  double perform_start_ = 0.0;
  double work_base_ = 0.0;  // work already done on the current step before perform_start_
  double run_from_ = 0.0;   // offset where the performing step's run began (TaskOutcome)
  double commanded_ = 0.0;  // duration of the running perform command
  double timed_end_ = 0.0;  // when the running timed work (monitor, image) ends (tick time)
  std::optional<agent::LandingMargin> margin_;  // with a battery configured
  std::uint64_t margin_reported_ = 0;           // plan version of the last battery emergency
  bool margin_reported_any_ = false;
  double last_planner_beacon_ = 0.0;
  bool emergency_ = false;
  bool awaiting_plan_ = false;
  bool holding_ = false;
  double now_ = 0.0;
  std::vector<agent::TaskOutcome> outcomes_;
  agent::CommandKind issued_ = agent::CommandKind::hold;  // kind of the last command started
};

}  // namespace linecrew::sim
