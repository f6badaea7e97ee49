// The behavior-tree agent in the simulator: agent::AgentBehaviorManager behind AgentPort.
#include "linecrew/sim/behavior_tree_agent.hpp"

#include <algorithm>
#include <utility>

namespace linecrew::sim {

std::string_view to_string(AgentKind kind) {
  return kind == AgentKind::behavior_tree ? "bt" : "follower";
}

std::optional<AgentKind> parse_agent_kind(std::string_view text) {
  if (text == "bt" || text == "behavior_tree") return AgentKind::behavior_tree;
  if (text == "follower" || text == "plan_follower") return AgentKind::plan_follower;
  return std::nullopt;
}

std::string_view to_string(TraceLevel level) {
  return level == TraceLevel::full ? "full" : "compact";
}

std::optional<TraceLevel> parse_trace_level(std::string_view text) {
  if (text == "full") return TraceLevel::full;
  if (text == "compact") return TraceLevel::compact;
  return std::nullopt;
}

agent::AgentConfig behavior_tree_agent_config(const model::Uav& uav,
                                              const model::Scenario& scenario,
                                              const SimConfig& config) {
  agent::AgentConfig c;
  c.uav_id = uav.id;
  c.capacity = uav.battery.capacity;
  // Battery management is the planner's (recharge steps, the simulator's battery trigger):
  // the agent's own thresholds stay off so it never leaves the plan on its own.
  c.critical_charge = 0.0;
  c.enough_charge = 0.0;
  c.watchdog_timeout = config.agent_timeout;
  c.pause_after = config.pause_after;
  c.beacon_period = config.beacon_period;
  // The controller ends go_to within arrival_tolerance; "near" must include that.
  c.arrival_tolerance = std::max(2.0 * config.arrival_tolerance, 1e-3);
  c.speed = uav.speed;
  c.home_station = uav.home_station;
  c.home_position = home_position(uav, scenario);
  c.stations = station_places(scenario.world);
  for (const auto& depot : scenario.world.depots)
    for (const auto& tool : depot.tools) c.tool_depots.emplace(tool, depot.position);
  c.tool_handling_time = scenario.tool_handling_time;
  c.late_monitor_full_length = true;  // as PlanFollower: the work decides, not the clock
  return c;
}

BehaviorTreeAgent::BehaviorTreeAgent(agent::AgentConfig config, agent::Controller& controller)
    : manager_(std::move(config), controller) {
  outcomes_.reserve(4);
}

void BehaviorTreeAgent::receive(const agent::TaskQueue& queue) {
  manager_.receive(queue);
}

void BehaviorTreeAgent::receive(const agent::PlannerBeacon& beacon) {
  manager_.receive(beacon);
}

void BehaviorTreeAgent::tick(double now) {
  const bool was_emergency = manager_.emergency();
  root_ = manager_.tick(now);
  std::vector<agent::TaskOutcome> produced = manager_.take_outcomes();
  const bool started_emergency = !was_emergency && manager_.emergency();
  for (auto& outcome : produced) {
    if (started_emergency && outcome.outcome == agent::OutcomeKind::failure &&
        (outcome.reason == "planner link lost" || outcome.reason == "battery critical")) {
      outcome.outcome = agent::OutcomeKind::halted;
    }
    outcomes_.push_back(std::move(outcome));
  }
}

agent::Beacon BehaviorTreeAgent::beacon(double now) {
  agent::Beacon b = manager_.beacon(now);
  b.bt_status = std::string(status());
  return b;
}

void BehaviorTreeAgent::take_outcomes(std::vector<agent::TaskOutcome>& out) {
  for (auto& outcome : outcomes_) out.push_back(std::move(outcome));
  outcomes_.clear();
}

std::string_view BehaviorTreeAgent::status() const {
  if (manager_.emergency()) return "emergency";
  if (!manager_.current_step()) return "idle";
  switch (root_) {
    case bt::Status::Running:
      return "running";
    case bt::Status::Success:
      return "success";
    case bt::Status::Failure:
      return "failure";
    case bt::Status::Skipped:
      return "skipped";
    case bt::Status::Idle:
      break;
  }
  return "running";
}

}  // namespace linecrew::sim
