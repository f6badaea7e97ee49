#pragma once
/// \file One UAV's on-board node: the Agent Behavior Manager with the mission tree
/// (sim::BehaviorTreeAgent, exactly as the simulator runs it) on any agent::Controller — the
/// simulated one (SimulatedUav) or a real autopilot — connected to mission control through a
/// Transport. Time is injected; the node reads no clock.
///
/// ```cpp
/// MyAutopilot autopilot;                                   // implements agent::Controller
/// dds::CycloneTransport link(dds::Endpoints::agent("UAV-1"), {.domain = 7});
/// dds::AgentNode node(dds::agent_node_config(scenario, "UAV-1"), autopilot, link);
/// loop every control period:
///   link.poll(inbox); clock.sync(...planner beacons...); node.receive(inbox); inbox.clear();
///   node.step(clock.now(wall_seconds()));
/// ```

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "linecrew/agent/agent_config.hpp"
#include "linecrew/agent/controller.hpp"
#include "linecrew/dds/transport.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/sim/behavior_tree_agent.hpp"
#include "linecrew/sim/sim_config.hpp"

namespace linecrew::dds {

/// The agent settings for `uav` of `scenario`, the same the simulator gives its agents
/// (sim::behavior_tree_agent_config with `config`'s agent timeout, pause_after, beacon period
/// and arrival tolerance). Throws std::invalid_argument for an unknown UAV.
agent::AgentConfig agent_node_config(const model::Scenario& scenario, const std::string& uav,
                                     const sim::SimConfig& config = {});

/// Where an agent stands in its plan: the steps of plan `plan_version` before `next_step` are
/// over (reported done or failed). An agent that restarts resumes from it instead of doing
/// those steps again (the node's caller keeps it on board, e.g. in a file).
struct ResumePoint {
  std::uint64_t plan_version = 0;
  std::size_t next_step = 0;
  bool operator==(const ResumePoint&) const = default;
};

/// The on-board side of one UAV.
class AgentNode {
 public:
  /// `controller` and `transport` must outlive the node. Throws bt::LoadError for a tree that
  /// does not load (config.tree_xml).
  AgentNode(agent::AgentConfig config, agent::Controller& controller, Transport& transport);

  /// After a restart: when the queue of `point.plan_version` arrives, start at its step
  /// `point.next_step` (outcomes and beacons keep the queue's own step indices).
  void resume_from(ResumePoint point);
  /// Take this UAV's queues and the planner beacons from `inbox` (applied at the next step).
  void receive(const Inbox& inbox);
  /// One control period at mission time `now` (non-decreasing): tick the mission tree, send its
  /// outcomes (each batch followed by a fresh beacon) and the periodic beacon when due.
  void step(double now);
  /// Send a beacon now without ticking (before the mission clock is known).
  void send_beacon(double now);
  /// Complete every beacon with what the platform measures (e.g. the battery management
  /// system's drain factor) before it is sent.
  void set_beacon_completion(std::function<void(agent::Beacon&)> complete);

  /// The steps over so far (what resume_from takes after a restart).
  ResumePoint progress() const { return progress_; }
  std::uint64_t outcomes_sent() const { return outcomes_sent_; }
  /// The outcomes the last step() sent (for logs).
  const std::vector<agent::TaskOutcome>& last_outcomes() const { return outcomes_; }
  std::uint64_t beacons_sent() const { return beacons_sent_; }
  const sim::BehaviorTreeAgent& agent() const { return agent_; }
  sim::BehaviorTreeAgent& agent() { return agent_; }

 private:
  agent::Beacon beacon_now(double now);
  std::string uav_;
  sim::BehaviorTreeAgent agent_;
  Transport* transport_;
  std::function<void(agent::Beacon&)> complete_;
  ResumePoint resume_;
  std::size_t offset_ = 0;  // steps cut off the front of the resumed queue
  std::uint64_t offset_version_ = 0;
  ResumePoint progress_;
  std::uint64_t outcomes_sent_ = 0;
  std::uint64_t beacons_sent_ = 0;
  std::vector<agent::TaskOutcome> outcomes_;
};

}  // namespace linecrew::dds
