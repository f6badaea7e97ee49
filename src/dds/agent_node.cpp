// One UAV's on-board node (see agent_node.hpp).
#include "linecrew/dds/agent_node.hpp"

#include <stdexcept>
#include <utility>

namespace linecrew::dds {

agent::AgentConfig agent_node_config(const model::Scenario& scenario, const std::string& uav,
                                     const sim::SimConfig& config) {
  for (const auto& u : scenario.uavs)
    if (u.id == uav) return sim::behavior_tree_agent_config(u, scenario, config);
  throw std::invalid_argument("dds: the scenario has no UAV \"" + uav + "\"");
}

AgentNode::AgentNode(agent::AgentConfig config, agent::Controller& controller, Transport& transport)
    : uav_(config.uav_id), agent_(std::move(config), controller), transport_(&transport) {}

void AgentNode::resume_from(ResumePoint point) {
  resume_ = point;
  progress_ = point;
}

void AgentNode::receive(const Inbox& inbox) {
  for (const auto& queue : inbox.queues) {
    if (queue.uav != uav_) continue;
    if (resume_.next_step > 0 && queue.plan_version == resume_.plan_version &&
        resume_.next_step <= queue.steps.size()) {
      // Steps already over before the restart are not flown again.
      agent::TaskQueue rest = queue;
      rest.steps.erase(rest.steps.begin(),
                       rest.steps.begin() + static_cast<std::ptrdiff_t>(resume_.next_step));
      offset_ = resume_.next_step;
      offset_version_ = queue.plan_version;
      resume_ = {};
      agent_.receive(rest);
      continue;
    }
    agent_.receive(queue);
  }
  for (const auto& beacon : inbox.planner_beacons) agent_.receive(beacon);
}

agent::Beacon AgentNode::beacon_now(double now) {
  agent::Beacon b = agent_.beacon(now);
  if (offset_ > 0 && b.plan_version == offset_version_ && b.current_step >= 0)
    b.current_step += static_cast<int>(offset_);
  if (complete_) complete_(b);
  return b;
}

void AgentNode::send_beacon(double now) {
  transport_->send(beacon_now(now));
  ++beacons_sent_;
}

void AgentNode::set_beacon_completion(std::function<void(agent::Beacon&)> complete) {
  complete_ = std::move(complete);
}

void AgentNode::step(double now) {
  agent_.tick(now);
  outcomes_.clear();
  agent_.take_outcomes(outcomes_);
  for (auto& outcome : outcomes_) {
    if (offset_ > 0 && outcome.plan_version == offset_version_ && outcome.step_index >= 0)
      outcome.step_index += static_cast<int>(offset_);
    if (outcome.outcome != agent::OutcomeKind::halted && outcome.step_index >= 0) {
      const ResumePoint after{outcome.plan_version,
                              static_cast<std::size_t>(outcome.step_index) + 1};
      if (after.plan_version > progress_.plan_version ||
          (after.plan_version == progress_.plan_version && after.next_step > progress_.next_step))
        progress_ = after;
    }
    transport_->send(outcome);
    ++outcomes_sent_;
  }
  // The periodic schedule is the agent's own; a batch of outcomes is followed by a fresh
  // beacon, as in the simulator, so mission control sees the state they leave behind.
  const bool due = agent_.manager().poll_beacon(now).has_value();
  if (due || !outcomes_.empty()) send_beacon(now);
}

}  // namespace linecrew::dds
