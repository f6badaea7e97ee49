#pragma once
/// \file The Cyclone DDS transport: one DDS participant per node, one topic per message kind
/// with the QoS of topics.hpp, the generated C types on the wire (wire.hpp).

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "linecrew/dds/transport.hpp"

namespace linecrew::dds {

/// A DDS call failed (what() names the call and Cyclone's return code).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where the participant lives.
struct CycloneOptions {
  /// DDS domain id (`--domain`); nodes talk only within one domain.
  std::uint32_t domain = 0;
  /// Cyclone XML configuration (network interface, peers, multicast...). Empty: Cyclone reads
  /// the CYCLONEDDS_URI environment variable, else its defaults.
  std::string config;
};

/// A Cyclone configuration that keeps all traffic on network interface `interface` and sends
/// only unicast to `peers` (addresses; discovery probes up to `max_participants` participant
/// indices on each): no multicast at all, nothing reaches any other address.
std::string unicast_config(const std::string& interface, const std::vector<std::string>& peers,
                           int max_participants = 64);
/// unicast_config("lo", {"127.0.0.1"}): every node on this host, nothing leaves it.
std::string loopback_config(int max_participants = 64);

/// A Transport over Cyclone DDS. Readers and writers exist for exactly the endpoints given.
/// Thread-compatible (one thread uses it at a time); Cyclone's own threads do the network.
class CycloneTransport final : public Transport {
 public:
  /// Throws TransportError when the participant, a topic, a reader or a writer cannot be made
  /// (e.g. a malformed configuration, or no usable network interface).
  explicit CycloneTransport(Endpoints endpoints, CycloneOptions options = {});
  ~CycloneTransport() override;
  CycloneTransport(const CycloneTransport&) = delete;
  CycloneTransport& operator=(const CycloneTransport&) = delete;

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

  /// Block until every matched reader acknowledged what this node sent on `topic` (reliable
  /// topics), or `timeout` passed; true when acknowledged.
  bool wait_for_acks(Topic topic, std::chrono::nanoseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace linecrew::dds
