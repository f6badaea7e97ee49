// The Cyclone DDS transport (see cyclone_transport.hpp).
#include "linecrew/dds/cyclone_transport.hpp"

#include <dds/dds.h>

#include <array>
#include <stdexcept>
#include <string>

#include "linecrew/dds/wire.hpp"

namespace linecrew::dds {
namespace {

dds_entity_t checked(dds_entity_t result, const char* call, std::string_view what) {
  if (result < 0)
    throw TransportError(std::string(call) + "(" + std::string(what) +
                         ") failed: " + dds_strretcode(result));
  return result;
}

// The QoS of topics.hpp as a Cyclone QoS object (owned by the caller).
dds_qos_t* make_qos(const TopicQos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos,
                       q.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE
                                                              : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(500));
  dds_qset_durability(qos, q.durability == Durability::transient_local
                               ? DDS_DURABILITY_TRANSIENT_LOCAL
                               : DDS_DURABILITY_VOLATILE);
  const dds_history_kind_t kind =
      q.history_depth <= 0 ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST;
  const int32_t depth = q.history_depth <= 0 ? 0 : q.history_depth;
  dds_qset_history(qos, kind, depth);
  // What a transient-local writer keeps for late joiners is the durability service's history
  // (Cyclone's default: the last sample only): the same as the topic's own.
  if (q.durability == Durability::transient_local)
    dds_qset_durability_service(qos, 0, kind, depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  return qos;
}

const dds_topic_descriptor_t& descriptor_of(Topic topic) {
  switch (topic) {
    case Topic::task_queue:
      return WireOf<agent::TaskQueue>::descriptor();
    case Topic::planner_beacon:
      return WireOf<agent::PlannerBeacon>::descriptor();
    case Topic::beacon:
      return WireOf<agent::Beacon>::descriptor();
    case Topic::task_outcome:
      return WireOf<agent::TaskOutcome>::descriptor();
    case Topic::crew_request:
      return WireOf<CrewRequest>::descriptor();
    case Topic::crew_reply:
      return WireOf<CrewReply>::descriptor();
    case Topic::mission_status:
      return WireOf<MissionStatus>::descriptor();
  }
  throw std::logic_error("dds: unknown topic");
}

}  // namespace

std::string unicast_config(const std::string& interface, const std::vector<std::string>& peers,
                           int max_participants) {
  std::string xml =
      "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"" + interface +
      "\" multicast=\"false\"/></Interfaces><AllowMulticast>false</AllowMulticast>"
      "</General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" +
      std::to_string(max_participants) + "</MaxAutoParticipantIndex><Peers>";
  for (const auto& peer : peers) xml += "<Peer address=\"" + peer + "\"/>";
  return xml + "</Peers></Discovery></Domain></CycloneDDS>";
}

std::string loopback_config(int max_participants) {
  return unicast_config("lo", {"127.0.0.1"}, max_participants);
}

struct CycloneTransport::Impl {
  Endpoints endpoints;
  dds_entity_t domain = 0;  // created only for an explicit configuration
  dds_entity_t participant = 0;
  dds_entity_t waitset = 0;
  std::array<dds_entity_t, kTopicCount> writers{};
  std::array<dds_entity_t, kTopicCount> readers{};

  dds_entity_t writer(Topic topic) const {
    const dds_entity_t w = writers[static_cast<std::size_t>(topic)];
    if (w == 0)
      throw std::logic_error("dds: this node does not send on " +
                             std::string(spec(topic).dds_name));
    return w;
  }

  template <typename T>
  void write(const T& value) {
    auto sample = to_wire(value);
    const dds_return_t rc = dds_write(writer(WireOf<T>::topic), &sample.get());
    if (rc < 0)
      throw TransportError("dds_write(" + std::string(spec(WireOf<T>::topic).dds_name) +
                           ") failed: " + dds_strretcode(rc));
  }

  // Take everything `reader` holds, converting each valid sample into `out`.
  template <typename T>
  void take(Topic topic, std::vector<T>& out, std::vector<std::string>& rejected) {
    const dds_entity_t reader = readers[static_cast<std::size_t>(topic)];
    if (reader == 0) return;
    constexpr std::size_t kBatch = 32;
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    for (;;) {
      samples[0] = nullptr;  // loan from the reader
      const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;  // instance state changes only
        try {
          T value = from_wire(*static_cast<const typename WireOf<T>::type*>(samples[i]));
          if constexpr (std::is_same_v<T, agent::TaskQueue>) {
            if (!endpoints.uav.empty() && value.uav != endpoints.uav) continue;
          }
          out.push_back(std::move(value));
        } catch (const WireError& e) {
          rejected.push_back(std::string(spec(topic).dds_name) + ": " + e.what());
        }
      }
      dds_return_loan(reader, samples, n);
      if (static_cast<std::size_t>(n) < kBatch) break;
    }
  }
};

CycloneTransport::CycloneTransport(Endpoints endpoints, CycloneOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.endpoints = std::move(endpoints);
  if (!options.config.empty())
    d.domain = checked(dds_create_domain(options.domain, options.config.c_str()),
                       "dds_create_domain", "configuration");
  try {
    d.participant = checked(dds_create_participant(options.domain, nullptr, nullptr),
                            "dds_create_participant", "domain " + std::to_string(options.domain));
    d.waitset = checked(dds_create_waitset(d.participant), "dds_create_waitset", "");
    for (const TopicSpec& t : kTopics) {
      const std::size_t i = static_cast<std::size_t>(t.topic);
      if (!d.endpoints.sends_on(t.topic) && !d.endpoints.hears_on(t.topic)) continue;
      dds_qos_t* qos = make_qos(t.qos);
      const std::string name(t.dds_name);
      const dds_entity_t topic =
          dds_create_topic(d.participant, &descriptor_of(t.topic), name.c_str(), qos, nullptr);
      if (topic >= 0 && d.endpoints.sends_on(t.topic))
        d.writers[i] = dds_create_writer(d.participant, topic, qos, nullptr);
      if (topic >= 0 && d.endpoints.hears_on(t.topic))
        d.readers[i] = dds_create_reader(d.participant, topic, qos, nullptr);
      dds_delete_qos(qos);
      checked(topic, "dds_create_topic", name);
      if (d.writers[i] < 0) checked(d.writers[i], "dds_create_writer", name);
      if (d.readers[i] < 0) checked(d.readers[i], "dds_create_reader", name);
      if (d.readers[i] > 0) {
        const dds_entity_t condition =
            checked(dds_create_readcondition(d.readers[i], DDS_ANY_STATE),
                    "dds_create_readcondition", name);
        checked(dds_waitset_attach(d.waitset, condition, static_cast<dds_attach_t>(i)),
                "dds_waitset_attach", name);
      }
    }
  } catch (...) {
    if (d.participant > 0) dds_delete(d.participant);
    if (d.domain > 0) dds_delete(d.domain);
    throw;
  }
}

CycloneTransport::~CycloneTransport() {
  // Deleting the participant deletes its topics, readers, writers, conditions and waitset.
  if (impl_->participant > 0) dds_delete(impl_->participant);
  if (impl_->domain > 0) dds_delete(impl_->domain);
}

void CycloneTransport::send(const agent::TaskQueue& queue) {
  impl_->write(queue);
}
void CycloneTransport::send(const agent::PlannerBeacon& beacon) {
  impl_->write(beacon);
}
void CycloneTransport::send(const agent::Beacon& beacon) {
  impl_->write(beacon);
}
void CycloneTransport::send(const agent::TaskOutcome& outcome) {
  impl_->write(outcome);
}
void CycloneTransport::send(const CrewRequest& request) {
  impl_->write(request);
}
void CycloneTransport::send(const CrewReply& reply) {
  impl_->write(reply);
}
void CycloneTransport::send(const MissionStatus& status) {
  impl_->write(status);
}

void CycloneTransport::poll(Inbox& inbox) {
  Impl& d = *impl_;
  d.take(Topic::task_queue, inbox.queues, inbox.rejected);
  d.take(Topic::planner_beacon, inbox.planner_beacons, inbox.rejected);
  d.take(Topic::beacon, inbox.beacons, inbox.rejected);
  d.take(Topic::task_outcome, inbox.outcomes, inbox.rejected);
  d.take(Topic::crew_request, inbox.crew_requests, inbox.rejected);
  d.take(Topic::crew_reply, inbox.crew_replies, inbox.rejected);
  d.take(Topic::mission_status, inbox.statuses, inbox.rejected);
}

bool CycloneTransport::wait(std::chrono::nanoseconds timeout) {
  const dds_return_t n = dds_waitset_wait(impl_->waitset, nullptr, 0, timeout.count());
  return n > 0;
}

std::size_t CycloneTransport::matched(Topic topic) {
  const std::size_t i = static_cast<std::size_t>(topic);
  if (impl_->writers[i] > 0) {
    dds_publication_matched_status_t status;
    if (dds_get_publication_matched_status(impl_->writers[i], &status) == DDS_RETCODE_OK)
      return status.current_count;
  } else if (impl_->readers[i] > 0) {
    dds_subscription_matched_status_t status;
    if (dds_get_subscription_matched_status(impl_->readers[i], &status) == DDS_RETCODE_OK)
      return status.current_count;
  }
  return 0;
}

bool CycloneTransport::wait_for_acks(Topic topic, std::chrono::nanoseconds timeout) {
  return dds_wait_for_acks(impl_->writer(topic), timeout.count()) == DDS_RETCODE_OK;
}

}  // namespace linecrew::dds
