// Event timelines: JSON round trip and pointer-precise errors.
#include <gtest/gtest.h>

#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

TEST(SimEventsJson, RoundTripsEveryKind) {
  const auto text = R"({"events": [
    {"time": 5, "kind": "battery_drop", "uav": "U1", "amount": 30},
    {"time": 1, "kind": "new_action", "action": {"id": "X", "kind": "inspect", "waypoints": [[1, 2, 3]]}},
    {"time": 2, "kind": "cancel_action", "action": "A1"},
    {"time": 3, "kind": "drain_factor", "uav": "U2", "factor": 1.5},
    {"time": 4, "kind": "comm_dropout", "uav": "U2", "until": 9},
    {"time": 6, "kind": "uav_failure", "uav": "U3"},
    {"time": 7, "kind": "task_failure", "uav": "U1", "task": "A1/wp0", "reason": "camera"},
    {"time": 8, "kind": "worker_move", "worker": "W1", "path": [[1, 0, 0], [2, 0, 0]], "speed": 1.2}
  ]})";
  const sim::EventTimeline timeline = sim::events_from_json(nlohmann::json::parse(text));
  ASSERT_EQ(timeline.events.size(), 8u);
  EXPECT_EQ(timeline.events.front().kind(), sim::EventKind::new_action);  // sorted by time
  EXPECT_EQ(sim::events_from_json(sim::to_json(timeline)), timeline);
}

TEST(SimEventsJson, ErrorsNameThePointer) {
  auto error_of = [](const char* text) {
    try {
      sim::events_from_json(nlohmann::json::parse(text));
    } catch (const io::InputError& e) {
      return e.pointer();
    }
    return std::string("no error");
  };
  EXPECT_EQ(
      error_of(R"({"events": [{"time": 1, "kind": "battery_drop", "uav": "U1", "amount": -1}]})"),
      "/events/0/amount");
  EXPECT_EQ(error_of(R"({"events": [{"time": 1, "kind": "meteor", "uav": "U1"}]})"),
            "/events/0/kind");
  EXPECT_EQ(
      error_of(R"({"events": [{"time": 5, "kind": "comm_dropout", "uav": "U1", "until": 2}]})"),
      "/events/0/until");
  EXPECT_EQ(
      error_of(R"({"events": [{"time": 1, "kind": "uav_failure", "uav": "U1", "colour": 2}]})"),
      "/events/0/colour");
  EXPECT_EQ(
      error_of(
          R"({"events": [{"time": 1, "kind": "new_action", "action": {"id": "X", "kind": "inspect"}}]})"),
      "/events/0/action/waypoints");
}

TEST(SimEventsJson, GeneratedFaultsAreDeterministicAndRoundTrip) {
  const auto scenario = testing::sim_scenario(5, 4, 8);
  sim::FaultOptions options;
  options.seed = 11;
  options.drain_faults = 1;
  options.uav_failures = 1;
  options.cancellations = 1;
  const auto a = sim::generate_faults(scenario, options);
  EXPECT_EQ(a, sim::generate_faults(scenario, options));
  EXPECT_GE(a.events.size(), 6u);
  EXPECT_EQ(sim::events_from_json(sim::to_json(a)), a);
}

}  // namespace
}  // namespace linecrew
