#pragma once
/// \file What the simulator needs of an on-board agent, and the built-in plan follower.
///
/// The simulator talks to agents only through AgentPort, so the behavior-tree Agent Behavior
/// Manager (agent::AgentBehaviorManager, through an adapter) and the minimal PlanFollower
/// below are interchangeable: SimConfig::agent chooses.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "linecrew/agent/controller.hpp"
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
/// the step), reports outcomes, continues work in progress across a new queue, and runs the
/// emergency protocol on planner silence. The reference executor for the simulator.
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
  void begin_step(double now);
  void start_perform(double now);
  void end_step(double now, agent::OutcomeKind kind, std::string reason);
  void halt_current(double now, const char* reason);
  agent::Command perform_command(const agent::QueuedStep& step) const;
  void issue(const agent::Command& command);
  /// Hover (or stay landed) until further notice: one hold command, not one per tick.
  void hold_once();
  /// Fly to the nearest station and land there (queue done, or emergency).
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
  double last_planner_beacon_ = 0.0;
  bool emergency_ = false;
  bool awaiting_plan_ = false;
  bool holding_ = false;
  double now_ = 0.0;
  std::vector<agent::TaskOutcome> outcomes_;
  agent::CommandKind issued_ = agent::CommandKind::hold;  // kind of the last command started
};

}  // namespace linecrew::sim
