// The in-process transport (see memory_bus.hpp).
#include "linecrew/dds/memory_bus.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace linecrew::dds {

/// One endpoint: what it was sent and not yet polled, and (for transient-local topics) what it
/// sent, for endpoints that connect later.
class MemoryEndpoint final : public Transport {
 public:
  MemoryEndpoint(MemoryBus& bus, Endpoints endpoints)
      : bus_(&bus), endpoints_(std::move(endpoints)) {}
  ~MemoryEndpoint() override {
    if (bus_) std::erase(bus_->endpoints_, this);
  }

  void send(const agent::TaskQueue& m) override {
    publish(m);
    history_.queues[m.uav] = m;
  }
  void send(const agent::PlannerBeacon& m) override { publish(m); }
  void send(const agent::Beacon& m) override { publish(m); }
  void send(const agent::TaskOutcome& m) override {
    publish(m);
    history_.outcomes.push_back(m);
  }
  void send(const CrewRequest& m) override {
    publish(m);
    history_.crew_requests.push_back(m);
  }
  void send(const CrewReply& m) override { publish(m); }
  void send(const MissionStatus& m) override {
    publish(m);
    history_.status.assign(1, m);
  }

  void poll(Inbox& inbox) override {
    auto move_all = [](auto& from, auto& to) {
      to.insert(to.end(), std::make_move_iterator(from.begin()),
                std::make_move_iterator(from.end()));
      from.clear();
    };
    move_all(pending_.queues, inbox.queues);
    move_all(pending_.planner_beacons, inbox.planner_beacons);
    move_all(pending_.beacons, inbox.beacons);
    move_all(pending_.outcomes, inbox.outcomes);
    move_all(pending_.crew_requests, inbox.crew_requests);
    move_all(pending_.crew_replies, inbox.crew_replies);
    move_all(pending_.statuses, inbox.statuses);
  }
  bool wait(std::chrono::nanoseconds) override { return !pending_.empty(); }
  std::size_t matched(Topic topic) override {
    std::size_t n = 0;
    for (const MemoryEndpoint* other : bus_->endpoints_) {
      if (other == this) continue;
      if (endpoints_.sends_on(topic) ? other->endpoints_.hears_on(topic)
                                     : other->endpoints_.sends_on(topic))
        ++n;
    }
    return n;
  }

  /// Deliver this endpoint's transient-local history to `late` (just connected).
  void replay_to(MemoryEndpoint& late) const {
    for (const auto& [uav, q] : history_.queues) late.deliver(q);
    for (const auto& o : history_.outcomes) late.deliver(o);
    for (const auto& r : history_.crew_requests) late.deliver(r);
    for (const auto& s : history_.status) late.deliver(s);
  }

  void detach() { bus_ = nullptr; }

 private:
  struct History {
    std::map<std::string, agent::TaskQueue> queues;  // keep-last 1 per UAV
    std::vector<agent::TaskOutcome> outcomes;        // keep-all
    std::vector<CrewRequest> crew_requests;          // keep-all
    std::vector<MissionStatus> status;               // keep-last 1
  };

  template <typename T>
  static constexpr Topic topic_of() {
    if constexpr (std::is_same_v<T, agent::TaskQueue>)
      return Topic::task_queue;
    else if constexpr (std::is_same_v<T, agent::PlannerBeacon>)
      return Topic::planner_beacon;
    else if constexpr (std::is_same_v<T, agent::Beacon>)
      return Topic::beacon;
    else if constexpr (std::is_same_v<T, agent::TaskOutcome>)
      return Topic::task_outcome;
    else if constexpr (std::is_same_v<T, CrewRequest>)
      return Topic::crew_request;
    else if constexpr (std::is_same_v<T, CrewReply>)
      return Topic::crew_reply;
    else
      return Topic::mission_status;
  }

  template <typename T>
  void deliver(const T& m) {
    if (!endpoints_.hears_on(topic_of<T>())) return;
    if constexpr (std::is_same_v<T, agent::TaskQueue>) {
      if (!endpoints_.uav.empty() && m.uav != endpoints_.uav) return;
      pending_.queues.push_back(m);
    } else if constexpr (std::is_same_v<T, agent::PlannerBeacon>) {
      pending_.planner_beacons.push_back(m);
    } else if constexpr (std::is_same_v<T, agent::Beacon>) {
      pending_.beacons.push_back(m);
    } else if constexpr (std::is_same_v<T, agent::TaskOutcome>) {
      pending_.outcomes.push_back(m);
    } else if constexpr (std::is_same_v<T, CrewRequest>) {
      pending_.crew_requests.push_back(m);
    } else if constexpr (std::is_same_v<T, CrewReply>) {
      pending_.crew_replies.push_back(m);
    } else {
      pending_.statuses.push_back(m);
    }
  }

  template <typename T>
  void check_sends() const {
    if (!endpoints_.sends_on(topic_of<T>()))
      throw std::logic_error("dds: this node does not send on " +
                             std::string(spec(topic_of<T>()).dds_name));
  }

  template <typename T>
  void publish(const T& m) {
    check_sends<T>();
    for (MemoryEndpoint* other : bus_->endpoints_)
      if (other != this) other->deliver(m);
  }
  MemoryBus* bus_;
  Endpoints endpoints_;
  Inbox pending_;
  History history_;
};

MemoryBus::~MemoryBus() {
  for (MemoryEndpoint* e : endpoints_) e->detach();
}

std::unique_ptr<Transport> MemoryBus::connect(Endpoints endpoints) {
  auto endpoint = std::make_unique<MemoryEndpoint>(*this, std::move(endpoints));
  for (const MemoryEndpoint* other : endpoints_) other->replay_to(*endpoint);
  endpoints_.push_back(endpoint.get());
  return endpoint;
}

}  // namespace linecrew::dds
