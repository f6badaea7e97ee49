#pragma once
/// \file A simulated low-level controller: implements agent::Controller on a UAV body of the
/// simulated world, one command at a time, advanced by the world step.

#include <cstddef>
#include <string>
#include <vector>

#include "linecrew/agent/controller.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew::sim {

/// Kinematics and battery of one UAV under the agent's commands. Travel is a straight line at
/// cruise speed (as in plans); a recharge lasts battery.recharge_duration() and ends full. A
/// `land_and_charge` away from every station (more than kStationRadius from each) lands without
/// charging and never succeeds; `land` lands where the UAV is and succeeds.
/// Energy: travel rate while moving, work rate during take_image / monitor / hand-over, hover
/// rate while holding airborne or handling a tool; nothing while landed; all × drain factor.
/// A flight, image, hand-over or tool handling ends at its exact time within a world step; the
/// rest of that step goes to the next command started at the next control tick (or to a hover
/// when none is), so the plan's timeline does not slip by a step per command. A charge within
/// check::kTolerance below 0 is rounding (set to 0); below that, airborne, the UAV falls.
class SimulatedController final : public agent::Controller {
 public:
  /// A UAV within this distance (m) of a station's position is on its pad and can charge.
  static constexpr double kStationRadius = 1.0;

  SimulatedController(WorldState& world, std::size_t uav, double arrival_tolerance = 0.05);

  void start(const agent::Command& command) override;
  agent::CommandState poll() override;
  void cancel() override;
  agent::Sensors sensors() const override;
  void read_sensors(agent::Sensors& out) const override;

  /// Advance the running command by `dt` seconds of world time.
  void advance(double dt);
  /// Make the next task command (take image, monitor, hand-over) fail with `reason`; when
  /// `places` is not empty, only a command whose target is within 0.5 m of one of them.
  /// Each call arms one more failure (the latest places and reason apply).
  void arm_failure(std::vector<model::Vec3> places, std::string reason);
  /// The UAV stops for good (permanent failure): it drops to the ground where it is.
  void fail_permanently();

  const agent::Command& command() const { return command_; }
  agent::CommandStatus status() const { return status_; }

 private:
  void finish(bool ok, std::string reason = {});
  /// The command ended `rest` seconds before the end of its step: the next command (or the
  /// hover with none) gets that time in its first step.
  void carry(double rest);
  bool at_station(const model::Vec3& at) const;
  void drain(double energy);
  /// Move toward `target` for at most `dt`; returns seconds spent moving.
  double move_toward(const model::Vec3& target, double dt);

  WorldState* world_;
  std::size_t index_;
  double tolerance_;
  agent::Command command_;
  agent::CommandStatus status_ = agent::CommandStatus::idle;
  std::string failure_reason_;
  double elapsed_ = 0.0;        // seconds since the command started
  double charge_start_ = 0.0;   // land_and_charge: charge at landing
  double charge_total_ = 0.0;   // land_and_charge: total duration
  double carry_ = 0.0;          // seconds left of the step in which the last command ended
  double started_carry_ = 0.0;  // of which the current command got at its first step
  double step_ = 0.0;           // the world step being advanced
  bool at_station_ = false;     // land_and_charge: on a station's pad
  model::Vec3 monitor_offset_ = model::Vec3::Zero();  // monitor: viewpoint relative to the worker
  int worker_ = -1;                                   // monitor / hand-over: worker index
  int armed_ = 0;
  std::vector<model::Vec3> armed_places_;
  std::string armed_reason_;
};

}  // namespace linecrew::sim
