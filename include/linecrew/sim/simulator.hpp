#pragma once
/// \file The deterministic fleet simulator: the simulated world (kinematics, battery,
/// controllers, workers, links, faults) wired to one mission::MissionControl and one agent per
/// UAV through the same messages a deployment uses; traces and a summary. See docs/sim.md.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/battery/battery_model.hpp"
#include "linecrew/mission/mission_control.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/planner/planner.hpp"
#include "linecrew/sim/agent_port.hpp"
#include "linecrew/sim/events.hpp"
#include "linecrew/sim/sim_config.hpp"
#include "linecrew/sim/simulated_controller.hpp"
#include "linecrew/sim/summary.hpp"
#include "linecrew/sim/trace.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew::sim {

/// Mission control's names, as the simulator has always exported them.
using mission::ReplanRecord;
using mission::to_string;
using mission::Trigger;

/// Builds the agent of one UAV. Without one, SimConfig::agent chooses (BehaviorTreeAgent or
/// PlanFollower).
using AgentFactory = std::function<std::unique_ptr<AgentPort>(
    const model::Uav& uav, agent::Controller& controller, const model::Scenario& scenario,
    const SimConfig& config)>;

/// A whole mission, stepped deterministically. Time is the simulator's own clock:
/// start_time + step × dt. Planning decisions are mission control's; the simulator moves the
/// world and carries messages (with drop-outs) between it and the agents.
class Simulator {
 public:
  /// `planner` nullptr: make_planner(config.mission.planner). `trace` may be nullptr (no
  /// trace). Throws io::InputError naming the field when the scenario breaks a loader rule
  /// (io::check_scenario: a code-built scenario with a non-finite or out-of-range number) or
  /// an event names something the scenario lacks (check_event_references),
  /// std::invalid_argument for an unknown planner or a dt that
  /// cannot advance the clock (not finite, <= 0, or lost in rounding at the scenario's start
  /// time or at its horizon start_time + max_time).
  Simulator(model::Scenario scenario, EventTimeline events, SimConfig config = {},
            std::unique_ptr<planner::Planner> planner = nullptr, TraceSink* trace = nullptr,
            AgentFactory agents = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advance one dt (the first call makes the initial plan). False once the mission is over.
  bool step();
  /// Step until the mission is over (all work resolved and no events left, or max_time).
  const Summary& run();
  /// Called every `every` steps during run() with the current time (progress display).
  void on_progress(std::function<void(double now, double max_time)> callback,
                   std::uint64_t every = 3000);

  double now() const;
  std::uint64_t steps() const;
  bool finished() const;
  /// The summary so far (complete after run() or once finished()).
  const Summary& summary();
  /// The plan in force.
  const model::Plan& plan() const;
  const std::vector<ReplanRecord>& replans() const;
  const WorldState& world() const;
  const model::Scenario& scenario() const;
  /// Mission control as the simulator drives it (open work, fleet state as reported, plan).
  const mission::MissionControl& mission() const;
  /// Check every plan with check::validate (counted in the summary; slow for big fleets).
  void set_validate_plans(bool on);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Run one mission and return its summary (convenience for tests and campaigns).
Summary simulate(const model::Scenario& scenario, const EventTimeline& events,
                 const SimConfig& config = {}, TraceSink* trace = nullptr);

}  // namespace linecrew::sim
