#pragma once
/// \file What tunes mission control (the High-Level Planner loop). What tunes the simulated
/// world (dt, control period, drain, arrival tolerance) is sim::SimConfig.

#include <string>

#include "linecrew/planner/planner.hpp"

namespace linecrew::mission {

/// Settings of one MissionControl. Times in seconds of the mission clock.
struct MissionConfig {
  /// Beacon silence longer than this declares a UAV lost (trigger `uav_lost`).
  double watchdog_timeout = 5.0;
  /// The watchdog is checked at the first tick and then every `watchdog_period` (the agents'
  /// beacon period is the natural value); <= 0: at every tick.
  double watchdog_period = 1.0;
  /// A task failing at the controller is planned again this many times, then reported failed.
  int retry_limit = 2;
  bool replan_on_task_finished = true;  ///< the paper's "task finished" trigger
  /// Battery fault: the reported charge is short of the plan's derived charge by more than
  /// this fraction of capacity, and the plan's rest before its next recharge would then cross
  /// the reserve. Smaller shortfalls are measurement noise.
  double battery_margin = 0.01;
  /// A UAV lost with an image or hand-over within `unconfirmed_window` seconds of its end may
  /// have finished it unheard: that task is held back from planning for `unconfirmed_hold`
  /// seconds (or until the UAV is heard again), so it is not done twice. The simulator sets the
  /// window to the agents' pause_after + one beacon period + one dt.
  double unconfirmed_hold = 90.0;
  double unconfirmed_window = 2.6;
  /// The initial plan waits until every UAV has been heard or this long after the first tick
  /// (a planner started, or restarted, among flying agents); 0: plan at the first tick from
  /// what is known (the scenario's start state, and any beacons received).
  double startup_wait = 0.0;
  /// With the greedy planner: use planner::repair (keep the plan in force re-timed from the
  /// reported state, insert what is uncovered) for replans whose triggers are only
  /// `new_action` and `task_finished`, or only `uav_lost` of one UAV; it falls back to a full
  /// replan by itself. Much cheaper for big fleets, but a finished task no longer reallocates
  /// the rest. Off by default: a full replan is what the simulator's traces are recorded with.
  bool repair = false;
  /// Check every plan with check::validate against the fleet state it was made from
  /// (PlanViolation records, ReplanRecord::violations; slow for big fleets).
  bool validate_plans = false;
  /// The scenario has passed io::check_scenario already (io::load_scenario just read it): the
  /// MissionControl constructor then skips its own check, a JSON round trip of the scenario.
  bool scenario_checked = false;
  std::string planner = "greedy";  ///< planner::make_planner name when no planner is passed in
  planner::PlannerOptions planner_options;  ///< `clock` is ignored: mission control has no clock
};

}  // namespace linecrew::mission
