#pragma once
/// \file Settings of one simulation run.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "linecrew/planner/planner.hpp"

namespace linecrew::sim {

/// Which on-board agent the simulator builds when no AgentFactory is passed.
enum class AgentKind {
  behavior_tree,  ///< agent::AgentBehaviorManager (the mission tree) via BehaviorTreeAgent
  plan_follower   ///< the minimal reference executor PlanFollower
};

/// "bt" / "follower".
std::string_view to_string(AgentKind kind);
/// "bt" / "behavior_tree" / "follower" / "plan_follower"; nullopt for anything else.
std::optional<AgentKind> parse_agent_kind(std::string_view text);

/// Everything that tunes a run besides the scenario and the events. Times in seconds.
struct SimConfig {
  double dt = 0.1;              ///< world step; the clock is step × dt (integer counter, no drift)
  double control_period = 0.1;  ///< agents tick their trees this often (rounded to whole steps)
  double beacon_period = 1.0;   ///< agents and planner send beacons this often
  double watchdog_timeout = 5.0;  ///< planner side: beacon silence longer than this → UAV lost
  double agent_timeout = 4.0;     ///< agent side: planner silence longer than this → emergency
  std::uint64_t seed = 1;  ///< seeds the simulator's own randomness (none in the fault-free path)
  double max_time = 4.0 * 3600.0;  ///< mission clock limit, seconds after the scenario start
  std::string planner = "greedy";  ///< make_planner() name when no planner is passed in
  planner::PlannerOptions planner_options;  ///< `clock` is ignored: the simulator has no wall clock
  int retry_limit = 2;  ///< a task failing at the controller is re-planned this many times
  bool replan_on_task_finished = true;  ///< the paper's "task finished" trigger
  /// A battery fault is declared when the charge the plan still needs, minus the shortfall
  /// against the plan, would cross the reserve; shortfalls below this fraction of capacity are
  /// treated as simulation noise.
  double battery_margin = 0.01;
  /// A UAV lost while finishing an image or hand-over may have finished it unheard: that task
  /// is held back from replanning this long (or until the UAV is back), so it is not done twice.
  double unconfirmed_hold = 90.0;
  AgentKind agent = AgentKind::behavior_tree;  ///< the agent when no AgentFactory is given
  double pause_after = 1.5;         ///< agents pause discrete work after this much planner silence
  double trace_state_period = 1.0;  ///< per-UAV state lines in the trace this often (0: every step)
  double arrival_tolerance = 0.05;  ///< metres: go_to is done when this close
};

}  // namespace linecrew::sim
