#pragma once
/// \file One simulated UAV flying on the clock an agent node injects: the simulator's own
/// kinematics and battery (sim::WorldState, sim::SimulatedController), stepped to the mission
/// time the node reads from its clock. What `linecrew agent-node` flies when no autopilot is
/// plugged in.

#include <cstddef>
#include <string>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/dds/world_fault.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/simulated_controller.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew::dds {

/// The world of one UAV (its body, and the workers it may watch) and its simulated controller.
class SimulatedUav {
 public:
  /// Throws std::invalid_argument when the scenario has no UAV `uav`. `scenario` and `battery`
  /// must outlive the object.
  SimulatedUav(const model::Scenario& scenario, const std::string& uav,
               const battery::BatteryModel& battery, double arrival_tolerance = 0.05,
               double max_step = 0.1);
  SimulatedUav(const SimulatedUav&) = delete;
  SimulatedUav& operator=(const SimulatedUav&) = delete;

  /// The controller the agent commands.
  agent::Controller& controller() { return controller_; }
  /// Advance the world to mission time `now` (from the last call; the first call only sets
  /// the time) in steps of at most `max_step`, as the simulator steps it.
  void advance_to(double now);
  /// Apply a fault now. CommDropout is the node's business (a link, not the world): ignored.
  void apply(const WorldFault& fault);

  const sim::UavBody& body() const { return world_.uavs[index_]; }

  /// The body's physical state and measurements as JSON (position, charge, landed, tool, alive,
  /// drain factor, energy, distance, waiting): what a restarted node takes up again, since the
  /// UAV itself does not restart with its software.
  nlohmann::json state_json() const;
  /// Take up a state written by state_json(); io::InputError (with the field's pointer) when
  /// it is malformed. The command that was running is not: the agent starts it again.
  void restore_state(const nlohmann::json& state);
  const sim::WorldState& world() const { return world_; }

 private:
  sim::WorldState world_;
  std::size_t index_;
  sim::SimulatedController controller_;
  double max_step_;
  double time_ = 0.0;
  bool started_ = false;
};

}  // namespace linecrew::dds
