#pragma once
/// \file A link that can be cut for a while: a Transport decorator for the simulated drop-outs
/// the launcher replays (`comm_dropout`). While down nothing passes either way; best-effort
/// messages (beacons) are lost, reliable ones are held and pass when the link is back, as DDS
/// reliability delivers them after a real cut.

#include <map>
#include <string>

#include "linecrew/dds/transport.hpp"

namespace linecrew::dds {

/// Wraps `inner`; up until told otherwise.
class LinkGate final : public Transport {
 public:
  explicit LinkGate(Transport& inner) : inner_(&inner) {}

  /// The link is down from now until mission time `until` (later cuts extend it).
  void cut_until(double until);
  /// Mission time passes: the link comes back once `until` is reached, and what was held goes.
  void update(double now);
  bool up() const { return up_; }
  /// Best-effort messages lost while down (both ways).
  std::uint64_t dropped() const { return dropped_; }

  void send(const agent::TaskQueue& queue) override;
  void send(const agent::PlannerBeacon& beacon) override;
  void send(const agent::Beacon& beacon) override;
  void send(const agent::TaskOutcome& outcome) override;
  void send(const CrewRequest& request) override;
  void send(const CrewReply& reply) override;
  void send(const MissionStatus& status) override;
  void poll(Inbox& inbox) override;
  bool wait(std::chrono::nanoseconds timeout) override;
  std::size_t matched(Topic topic) override;

 private:
  void flush();
  Transport* inner_;
  bool up_ = true;
  double until_ = 0.0;
  std::uint64_t dropped_ = 0;
  Inbox held_out_;                                     // reliable messages to send when back
  Inbox held_in_;                                      // reliable messages received while down
  std::map<std::string, agent::TaskQueue> queues_in_;  // keep-last 1 per UAV, as the topic
};

}  // namespace linecrew::dds
