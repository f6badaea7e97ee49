#pragma once
/// \file The DDS topics linecrew uses, their ROS 2 names and their QoS — one table that the
/// Cyclone transport, the tests and docs/deploy.md follow.

#include <array>
#include <cstddef>
#include <string_view>

namespace linecrew::dds {

/// The topics, one per message kind.
enum class Topic {
  task_queue,
  planner_beacon,
  beacon,
  task_outcome,
  crew_request,
  crew_reply,
  mission_status
};
inline constexpr std::size_t kTopicCount = 7;

enum class Reliability { best_effort, reliable };
enum class Durability { volatile_durability, transient_local };

/// The QoS of a topic (writers and readers alike). `history_depth` 0 means keep-all.
struct TopicQos {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_durability;
  int history_depth = 1;
};

/// One topic: its DDS name (ROS 2's "rt/" prefix), the ROS 2 name, the DDS type name (ROS 2's
/// `pkg::msg::dds_::Type_` mangling), the key field (empty: keyless) and the QoS.
struct TopicSpec {
  Topic topic;
  std::string_view dds_name;
  std::string_view ros_name;
  std::string_view type_name;
  std::string_view key;
  TopicQos qos;
};

/// Queues: reliable, transient-local, keep-last 1 per UAV, so an agent that starts late or
/// restarts gets its current queue. Outcomes and crew requests: reliable, transient-local,
/// keep-all — never lost, replayed to a planner that (re)starts later (receivers de-duplicate).
/// Beacons: best-effort, keep-last (a lost beacon is replaced by the next). Status: reliable,
/// transient-local, keep-last 1 (a viewer that starts late sees the current picture).
inline constexpr std::array<TopicSpec, kTopicCount> kTopics{{
    {Topic::task_queue,
     "rt/linecrew/task_queue",
     "/linecrew/task_queue",
     "linecrew_msgs::msg::dds_::TaskQueue_",
     "uav",
     {Reliability::reliable, Durability::transient_local, 1}},
    {Topic::planner_beacon,
     "rt/linecrew/planner_beacon",
     "/linecrew/planner_beacon",
     "linecrew_msgs::msg::dds_::PlannerBeacon_",
     "",
     {Reliability::best_effort, Durability::volatile_durability, 1}},
    {Topic::beacon,
     "rt/linecrew/beacon",
     "/linecrew/beacon",
     "linecrew_msgs::msg::dds_::Beacon_",
     "uav",
     {Reliability::best_effort, Durability::volatile_durability, 1}},
    {Topic::task_outcome,
     "rt/linecrew/task_outcome",
     "/linecrew/task_outcome",
     "linecrew_msgs::msg::dds_::TaskOutcome_",
     "uav",
     {Reliability::reliable, Durability::transient_local, 0}},
    {Topic::crew_request,
     "rt/linecrew/crew_request",
     "/linecrew/crew_request",
     "linecrew_msgs::msg::dds_::CrewRequest_",
     "origin",
     {Reliability::reliable, Durability::transient_local, 0}},
    {Topic::crew_reply,
     "rt/linecrew/crew_reply",
     "/linecrew/crew_reply",
     "linecrew_msgs::msg::dds_::CrewReply_",
     "origin",
     {Reliability::reliable, Durability::volatile_durability, 0}},
    {Topic::mission_status,
     "rt/linecrew/mission_status",
     "/linecrew/mission_status",
     "linecrew_msgs::msg::dds_::MissionStatus_",
     "",
     {Reliability::reliable, Durability::transient_local, 1}},
}};

/// The row of `topic`.
constexpr const TopicSpec& spec(Topic topic) {
  return kTopics[static_cast<std::size_t>(topic)];
}

}  // namespace linecrew::dds
