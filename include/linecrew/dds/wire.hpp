#pragma once
/// \file Conversions between linecrew's messages and the C types idlc generates from
/// idl/linecrew_msgs.idl. Value → wire never fails; wire → value checks what the type system
/// cannot (enumeration ranges, at most one element in an optional, the crew request's action
/// JSON) and throws WireError naming the field.

#include <cstring>
#include <stdexcept>
#include <string>

#include <dds/dds.h>

#include "linecrew/agent/messages.hpp"
#include "linecrew/dds/crew_request.hpp"
#include "linecrew/dds/linecrew_msgs.h"
#include "linecrew/dds/mission_status.hpp"
#include "linecrew/dds/topics.hpp"

namespace linecrew::dds {

/// A received sample that does not convert; what() names the field, e.g.
/// "TaskOutcome.step_kind: 9 is not a step kind".
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Short names of the generated C types.
namespace wire {
using Vec3 = linecrew_msgs_msg_dds__Vec3_;
using Task = linecrew_msgs_msg_dds__Task_;
using Step = linecrew_msgs_msg_dds__Step_;
using QueuedStep = linecrew_msgs_msg_dds__QueuedStep_;
using TaskQueue = linecrew_msgs_msg_dds__TaskQueue_;
using PlannerBeacon = linecrew_msgs_msg_dds__PlannerBeacon_;
using Beacon = linecrew_msgs_msg_dds__Beacon_;
using TaskOutcome = linecrew_msgs_msg_dds__TaskOutcome_;
using CrewRequest = linecrew_msgs_msg_dds__CrewRequest_;
using CrewReply = linecrew_msgs_msg_dds__CrewReply_;
using MissionStatus = linecrew_msgs_msg_dds__MissionStatus_;
}  // namespace wire

/// Owns one generated C sample (zeroed at construction) and frees everything it points to.
template <typename Sample>
class WireSample {
 public:
  explicit WireSample(const dds_topic_descriptor_t& descriptor) : descriptor_(&descriptor) {
    std::memset(&sample_, 0, sizeof sample_);
  }
  ~WireSample() { dds_sample_free(&sample_, descriptor_, DDS_FREE_CONTENTS); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  WireSample(WireSample&& other) noexcept : descriptor_(other.descriptor_), sample_(other.sample_) {
    std::memset(&other.sample_, 0, sizeof other.sample_);  // the contents moved here
  }
  WireSample& operator=(WireSample&&) = delete;

  Sample& get() { return sample_; }
  const Sample& get() const { return sample_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  Sample sample_;
};

/// Value type ↔ C type ↔ topic.
template <typename T>
struct WireOf;
#define LINECREW_DDS_WIRE_OF(Value, Wire, TopicName)    \
  template <>                                           \
  struct WireOf<Value> {                                \
    using type = wire::Wire;                            \
    static constexpr Topic topic = Topic::TopicName;    \
    static const dds_topic_descriptor_t& descriptor() { \
      return linecrew_msgs_msg_dds__##Wire##__desc;     \
    }                                                   \
  }
LINECREW_DDS_WIRE_OF(agent::TaskQueue, TaskQueue, task_queue);
LINECREW_DDS_WIRE_OF(agent::PlannerBeacon, PlannerBeacon, planner_beacon);
LINECREW_DDS_WIRE_OF(agent::Beacon, Beacon, beacon);
LINECREW_DDS_WIRE_OF(agent::TaskOutcome, TaskOutcome, task_outcome);
LINECREW_DDS_WIRE_OF(CrewRequest, CrewRequest, crew_request);
LINECREW_DDS_WIRE_OF(CrewReply, CrewReply, crew_reply);
LINECREW_DDS_WIRE_OF(MissionStatus, MissionStatus, mission_status);
#undef LINECREW_DDS_WIRE_OF

/// Fill `out` (zeroed) from a value; strings and buffers are allocated with dds_alloc so that
/// dds_sample_free releases them (WireSample does).
void to_wire(const agent::TaskQueue& in, wire::TaskQueue& out);
void to_wire(const agent::PlannerBeacon& in, wire::PlannerBeacon& out);
void to_wire(const agent::Beacon& in, wire::Beacon& out);
void to_wire(const agent::TaskOutcome& in, wire::TaskOutcome& out);
/// The action travels as its scenario JSON (io::to_json), compact; a cancel carries only the id.
void to_wire(const CrewRequest& in, wire::CrewRequest& out);
void to_wire(const CrewReply& in, wire::CrewReply& out);
void to_wire(const MissionStatus& in, wire::MissionStatus& out);

/// The sample of a value, owned.
template <typename T>
WireSample<typename WireOf<T>::type> to_wire(const T& value) {
  WireSample<typename WireOf<T>::type> sample(WireOf<T>::descriptor());
  to_wire(value, sample.get());
  return sample;
}

/// Back to values; throw WireError on what does not convert.
agent::TaskQueue from_wire(const wire::TaskQueue& in);
agent::PlannerBeacon from_wire(const wire::PlannerBeacon& in);
agent::Beacon from_wire(const wire::Beacon& in);
agent::TaskOutcome from_wire(const wire::TaskOutcome& in);
/// The action JSON is parsed with io::action_from_json: a malformed one is a WireError
/// "CrewRequest.action_json: <pointer>: <reason>"; its id must equal `action_id`.
CrewRequest from_wire(const wire::CrewRequest& in);
CrewReply from_wire(const wire::CrewReply& in);
MissionStatus from_wire(const wire::MissionStatus& in);

}  // namespace linecrew::dds
