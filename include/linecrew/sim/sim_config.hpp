#pragma once
/// \file Settings of one simulation run.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "linecrew/mission/mission_config.hpp"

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

/// How much the trace says (docs/sim.md, "Trace").
enum class TraceLevel {
  full,    ///< every record, every beacon, a state line per UAV every trace_state_period
  compact  ///< no beacon / planner_beacon lines; a UAV's state line only when its command,
           ///< step, task, tree status, landed or tool changed, else every compact_state_period
};

/// "full" / "compact".
std::string_view to_string(TraceLevel level);
/// "full" / "compact"; nullopt for anything else.
std::optional<TraceLevel> parse_trace_level(std::string_view text);

/// What tunes the simulated world (and its agents) besides the scenario and the events; what
/// tunes mission control is `mission`. Times in seconds.
struct SimConfig {
  double dt = 0.1;              ///< world step; the clock is step × dt (integer counter, no drift)
  double control_period = 0.1;  ///< agents tick their trees this often (rounded to whole steps)
  double beacon_period = 1.0;   ///< agents and planner send beacons this often
  double agent_timeout = 4.0;   ///< agent side: planner silence longer than this → emergency
  std::uint64_t seed = 1;  ///< seeds the simulator's own randomness (none in the fault-free path)
  double max_time = 4.0 * 3600.0;  ///< mission clock limit, seconds after the scenario start
  AgentKind agent = AgentKind::behavior_tree;  ///< the agent when no AgentFactory is given
  double pause_after = 1.5;         ///< agents pause discrete work after this much planner silence
  double trace_state_period = 1.0;  ///< per-UAV state lines in the trace this often (0: every step)
  TraceLevel trace_level = TraceLevel::full;
  double compact_state_period = 10.0;  ///< compact traces: longest gap between a UAV's states
  double arrival_tolerance = 0.05;     ///< metres: go_to is done when this close
  /// Mission control's settings. The simulator derives two of them from its own: the
  /// watchdog is checked at every beacon round (`watchdog_period`), and `unconfirmed_window`
  /// is pause_after + beacon_period + dt (work an agent could finish unheard).
  mission::MissionConfig mission;
};

}  // namespace linecrew::sim
