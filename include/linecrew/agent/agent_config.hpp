#pragma once
/// \file Configuration of one Agent Behavior Manager (one per UAV).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/geometry.hpp"
#include "linecrew/model/uav.hpp"

namespace linecrew::agent {

/// Everything an agent needs to know that is not in its task queue. Charges are in the
/// battery's energy units, times in seconds, distances in metres.
struct AgentConfig {
  std::string uav_id;
  double capacity = 100.0;        ///< full charge
  double critical_charge = 10.0;  ///< below it (airborne): the emergency protocol starts
  /// Below it the tree recharges on its own before doing more work ("battery enough"); once
  /// triggered it holds until the battery is full, so charging never stops at the threshold.
  double enough_charge = 20.0;
  /// A gap in planner beacons longer than this starts the emergency protocol; <= 0 disables.
  double watchdog_timeout = 10.0;
  double beacon_period = 1.0;      ///< poll_beacon() yields one beacon per period
  double arrival_tolerance = 1.0;  ///< "near" a place means within this distance
  /// Cruise speed, m/s. When known (> 0) a landed UAV stays landed until it must leave to
  /// arrive at the step's start, as the plan's timeline assumes; 0: leave at once.
  double speed = 0.0;
  std::string home_station;  ///< station id the agent returns to on its own
  model::Vec3 home_position = model::Vec3::Zero();
  /// Where each tool is dropped / picked when the agent decides on its own (the queue's
  /// pick/drop steps carry their own places). The simulator fills it from the scenario.
  std::map<std::string, model::Vec3> tool_depots;
  /// Stations (id, position) the agent may land at on its own. Non-empty: when the queue is
  /// done (or before the first one), in an emergency and for its own recharges the agent flies
  /// to the station nearest to where it is at that moment instead of `home_station`.
  std::vector<std::pair<std::string, model::Vec3>> stations;
  /// Planner silence (s) after which discrete work (TakeImage, DeliverTool) is not started, and
  /// is dropped when running: the planner could not hear of it and might give it to another UAV.
  /// The UAV hovers in place and starts the work afresh once the planner is heard. <= 0: never.
  double pause_after = 0.0;
  /// Failed attempts at dropping a wrong or unneeded tool on the agent's own decision (Drop Tool
  /// Tree) after which it keeps the tool for the current step; the count starts again with the
  /// next step or queue. A step that then cannot work with that tool fails and is reported.
  int max_own_drop_attempts = 3;
  /// Seconds a pick / drop takes at a depot (a queued pick/drop step lasts at least its planned
  /// length).
  double tool_handling_time = 0.0;
  /// A monitor fragment reached only after its end time: false → MonitorWorker fails (the
  /// window is over, the planner replans it); true → it is monitored for its whole length
  /// anyway (MonitorWorker with a `length`), as the simulator's plan follower does.
  bool late_monitor_full_length = false;
  /// The UAV's battery as the planner plans it (reserve, rates; its capacity should equal
  /// `capacity`). Set, the agent never spends energy its plan did not give it without checking
  /// the landing margin (agent::LandingMargin, docs/agent.md "Landing margin"): an unplanned
  /// detour is made only when the rest of the queue still keeps the reserve; a hand-over chase, a
  /// late monitor fragment, a monitor following its worker or a paused hover stop once the queue
  /// would cross it; a UAV that cannot keep reserve + the flight to the nearest station goes
  /// straight there (emergency protocol, "battery critical"), and one that cannot reach any
  /// station lands where it is. Unset: no such checks.
  std::optional<model::BatterySpec> battery;
  /// The battery arithmetic for those checks; nullptr: the constant-rate default. Must outlive
  /// the agent.
  const battery::BatteryModel* battery_model = nullptr;
  /// Shortfall against the landing margin, as a fraction of `capacity`, that the continuous
  /// checks treat as execution noise (a plan followed on a control tick spends up to a few
  /// ticks' worth more than planned). Decisions about unplanned detours allow none.
  double margin_noise = 0.01;
  /// A hand-over whose worker walks away is given up (the step fails, "hand-over: worker out of
  /// reach") once the UAV is this far from the place the plan gave (m) ...
  double max_chase_distance = 15.0;
  /// ... or the hand-over has lasted this long beyond its planned length (s).
  double max_chase_time = 10.0;
  /// BT.CPP v4 XML replacing the default mission tree (same leaves); empty: the default.
  std::string tree_xml;
};

}  // namespace linecrew::agent
