#pragma once
/// \file How nodes exchange messages: the Transport interface (users plug their own; linecrew
/// ships Cyclone DDS and an in-memory bus), the endpoints of each role and the inbox a poll
/// fills. Transports carry values; they neither keep time nor interpret what they carry.

#include <bitset>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/dds/crew_request.hpp"
#include "linecrew/dds/mission_status.hpp"
#include "linecrew/dds/topics.hpp"

namespace linecrew::dds {

/// Which topics a node writes and which it reads. Sending on a topic not in `sends` is a
/// programming error (std::logic_error).
struct Endpoints {
  std::bitset<kTopicCount> sends;
  std::bitset<kTopicCount> hears;
  /// Non-empty: of the task queues, only this UAV's are delivered (an agent's own).
  std::string uav;

  bool sends_on(Topic t) const { return sends.test(static_cast<std::size_t>(t)); }
  bool hears_on(Topic t) const { return hears.test(static_cast<std::size_t>(t)); }

  /// Mission control: queues, planner beacon, status, crew replies out; beacons, outcomes,
  /// crew requests in.
  static Endpoints planner();
  /// One UAV's agent: beacons and outcomes out; its queue and the planner beacon in.
  static Endpoints agent(std::string uav);
  /// A crew tool: requests out; replies and status in.
  static Endpoints crew();
  /// A viewer (`linecrew fleet`): beacons, planner beacon and status in; nothing out.
  static Endpoints observer();
  /// The launcher: crew requests out; replies, status and the planner beacon (mission clock) in.
  static Endpoints launcher();
};

/// Everything that arrived since the last poll, per kind in arrival order.
struct Inbox {
  std::vector<agent::TaskQueue> queues;
  std::vector<agent::PlannerBeacon> planner_beacons;
  std::vector<agent::Beacon> beacons;
  std::vector<agent::TaskOutcome> outcomes;
  std::vector<CrewRequest> crew_requests;
  std::vector<CrewReply> crew_replies;
  std::vector<MissionStatus> statuses;
  /// Samples that arrived but do not convert (WireError text): reported, never dropped silently.
  std::vector<std::string> rejected;

  void clear();
  bool empty() const;
};

/// A node's connection to the others. Implementations: CycloneTransport (Cyclone DDS, between
/// processes and hosts), MemoryBus endpoints (one process; tests). send() never blocks for
/// long; poll() never blocks; wait() blocks until something arrives or the timeout passes.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual void send(const agent::TaskQueue& queue) = 0;
  virtual void send(const agent::PlannerBeacon& beacon) = 0;
  virtual void send(const agent::Beacon& beacon) = 0;
  virtual void send(const agent::TaskOutcome& outcome) = 0;
  virtual void send(const CrewRequest& request) = 0;
  virtual void send(const CrewReply& reply) = 0;
  virtual void send(const MissionStatus& status) = 0;
  /// Append what arrived since the last call to `inbox`.
  virtual void poll(Inbox& inbox) = 0;
  /// Block until something may be polled or `timeout` passed; true when something arrived.
  virtual bool wait(std::chrono::nanoseconds timeout) = 0;
  /// Peers matched on `topic`: remote readers of a topic this node sends, else remote writers.
  virtual std::size_t matched(Topic topic) = 0;
};

}  // namespace linecrew::dds
