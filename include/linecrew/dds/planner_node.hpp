#pragma once
/// \file The ground side: mission control (mission::MissionControl, the same loop the
/// simulator runs) connected to the agents and the crew through a Transport. It de-duplicates
/// what a network may deliver twice, answers every crew request, sends the queues mission
/// control issues, the planner beacon (the mission clock) and a mission status. Time is
/// injected; the node reads no clock.

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "linecrew/dds/transport.hpp"
#include "linecrew/mission/mission_control.hpp"

namespace linecrew::dds {

/// Settings of the planner node.
struct PlannerNodeConfig {
  mission::MissionConfig mission;
  /// The planner beacon (the agents' watchdog and clock) goes out this often (mission seconds).
  /// It is best-effort: over a lossy link a beat several times per agent beacon period keeps
  /// the agents' watchdog from firing on a few lost beats.
  double heartbeat_period = 0.25;
  /// The mission status goes out this often, and at once after a plan or a task's fate.
  double status_period = 1.0;
};

/// Mission control on a transport.
class PlannerNode {
 public:
  /// Throws std::invalid_argument for an unknown planner name (as MissionControl).
  PlannerNode(model::Scenario scenario, PlannerNodeConfig config, Transport& transport,
              std::unique_ptr<planner::Planner> planner = nullptr);

  /// Feed what arrived at mission time `now`: beacons; outcomes, each (uav, plan version, step
  /// index) once; crew requests, each (origin, request id) applied once and always answered
  /// (accepted, or refused with the reason). Samples that did not convert are recorded as
  /// RequestRefused.
  void receive(const Inbox& inbox, double now);
  /// Time passes: mission control ticks; its queues go out; the beacon and the status when due
  /// (and the status at once after a plan or a task's fate).
  void step(double now);

  /// What mission control said since the last call (queues included, already sent).
  std::vector<mission::MissionRecord> take_records();
  /// The picture published on the status topic.
  MissionStatus status(double now) const;
  const mission::MissionControl& control() const { return control_; }

  std::uint64_t duplicate_outcomes() const { return duplicate_outcomes_; }
  std::uint64_t duplicate_requests() const { return duplicate_requests_; }
  /// Messages sent and received (queues, beacons, outcomes, requests, replies, statuses).
  std::uint64_t messages() const { return messages_; }

 private:
  void drain(double now);
  void apply(const CrewRequest& request, double now);
  void publish_status(double now);

  mission::MissionControl control_;
  PlannerNodeConfig config_;
  Transport* transport_;
  std::vector<mission::MissionRecord> records_;
  std::set<std::tuple<std::string, std::uint64_t, int>> outcomes_seen_;
  std::map<std::pair<std::string, std::uint64_t>, CrewReply> replies_;
  std::set<std::string> heard_;  // UAVs whose beacons arrived
  double next_beacon_ = -1e300;
  double next_status_ = -1e300;
  bool status_due_ = true;
  std::uint64_t duplicate_outcomes_ = 0;
  std::uint64_t duplicate_requests_ = 0;
  std::uint64_t messages_ = 0;
};

}  // namespace linecrew::dds
