// Endpoints of each role and the inbox.
#include "linecrew/dds/transport.hpp"

#include <utility>

namespace linecrew::dds {
namespace {
std::bitset<kTopicCount> topics(std::initializer_list<Topic> list) {
  std::bitset<kTopicCount> bits;
  for (const Topic t : list) bits.set(static_cast<std::size_t>(t));
  return bits;
}
}  // namespace

Endpoints Endpoints::planner() {
  return {
      topics({Topic::task_queue, Topic::planner_beacon, Topic::mission_status, Topic::crew_reply}),
      topics({Topic::beacon, Topic::task_outcome, Topic::crew_request}),
      {}};
}

Endpoints Endpoints::agent(std::string uav) {
  return {topics({Topic::beacon, Topic::task_outcome}),
          topics({Topic::task_queue, Topic::planner_beacon}), std::move(uav)};
}

Endpoints Endpoints::crew() {
  return {topics({Topic::crew_request}), topics({Topic::crew_reply, Topic::mission_status}), {}};
}

Endpoints Endpoints::observer() {
  return {{}, topics({Topic::beacon, Topic::planner_beacon, Topic::mission_status}), {}};
}

Endpoints Endpoints::launcher() {
  return {topics({Topic::crew_request}),
          topics({Topic::crew_reply, Topic::mission_status, Topic::planner_beacon}),
          {}};
}

void Inbox::clear() {
  queues.clear();
  planner_beacons.clear();
  beacons.clear();
  outcomes.clear();
  crew_requests.clear();
  crew_replies.clear();
  statuses.clear();
  rejected.clear();
}

bool Inbox::empty() const {
  return queues.empty() && planner_beacons.empty() && beacons.empty() && outcomes.empty() &&
         crew_requests.empty() && crew_replies.empty() && statuses.empty() && rejected.empty();
}

}  // namespace linecrew::dds
