#pragma once
/// \file The deterministic fleet simulator: planner and one agent per UAV in the loop, world
/// stepped at a fixed dt, events and faults, watchdog, traces and a summary. See docs/sim.md.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/battery/battery_model.hpp"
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
#include "linecrew/sim/watchdog.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew::sim {

/// Why the planner planned again (the paper's triggers; `initial` is the first plan).
enum class Trigger {
  initial,
  task_finished,
  task_failed,
  new_action,
  action_updated,
  action_cancelled,
  uav_lost,
  uav_back,
  battery_fault,
  work_released  ///< a lost UAV's unconfirmed work is released after SimConfig::unconfirmed_hold
};

std::string_view to_string(Trigger trigger);

/// One plan made during the run.
struct ReplanRecord {
  double time = 0.0;
  std::uint64_t version = 0;
  std::vector<Trigger> triggers;
  std::size_t unassignable = 0;
  std::size_t violations = 0;  ///< validator findings (when checking is on)
};

/// Builds the agent of one UAV. Without one, SimConfig::agent chooses (BehaviorTreeAgent or
/// PlanFollower).
using AgentFactory = std::function<std::unique_ptr<AgentPort>(
    const model::Uav& uav, agent::Controller& controller, const model::Scenario& scenario,
    const SimConfig& config)>;

/// A whole mission, stepped deterministically. Time is the simulator's own clock:
/// start_time + step × dt. The planner's options.clock is never set.
class Simulator {
 public:
  /// `planner` nullptr: make_planner(config.planner). `trace` may be nullptr (no trace).
  /// Throws io::InputError when an event names something the scenario lacks
  /// (check_event_references), std::invalid_argument for dt <= 0 or an unknown planner.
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
