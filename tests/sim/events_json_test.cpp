// Event timelines: JSON round trip and pointer-precise errors.
#include <gtest/gtest.h>

#include "linecrew/model/lowering.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "linecrew/sim/simulator.hpp"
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

TEST(SimEventsJson, ReferencesAreCheckedAgainstTheScenario) {
  // sim_scenario: UAVs U1..U3, worker W1, actions A1.. with tasks such as A1/wp0 (generated).
  const auto scenario = testing::sim_scenario(5, 3, 6);
  ASSERT_NE(scenario.find_action("A1"), nullptr);
  const std::string first_task = model::lower_tasks(scenario).front().id;
  auto error_of = [&](const std::string& events) {
    try {
      sim::events_from_json(nlohmann::json::parse(R"({"events": [)" + events + "]}"), scenario);
    } catch (const io::InputError& e) {
      return e.pointer() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(R"({"time": 1, "kind": "battery_drop", "uav": "U9", "amount": 5})"),
            "/events/0/uav: unknown UAV \"U9\"");
  EXPECT_EQ(error_of(R"({"time": 1, "kind": "cancel_action", "action": "NOPE"})"),
            "/events/0/action: unknown action \"NOPE\"");
  EXPECT_EQ(error_of(R"({"time": 1, "kind": "task_failure", "uav": "U1", "task": "X/wp9"})"),
            "/events/0/task: unknown task \"X/wp9\"");
  EXPECT_EQ(error_of(R"({"time": 1, "kind": "worker_move", "worker": "W9", "path": [[0, 0, 0]]})"),
            "/events/0/worker: unknown worker \"W9\"");
  EXPECT_EQ(error_of(R"({"time": 1, "kind": "new_action", "action": {"id": "A1", "kind": "inspect",
                         "waypoints": [[1, 2, 3]]}})"),
            "/events/0/action/id: action \"A1\" already exists (use update_action to change it)");
  // Pointers follow the file, not the time order; an added action is known from its time on.
  const std::string add_x = R"({"time": 50, "kind": "new_action", "action": {"id": "X",
                                "kind": "inspect", "waypoints": [[1, 2, 3]]}})";
  EXPECT_EQ(error_of(add_x + R"(, {"time": 10, "kind": "cancel_action", "action": "X"})"),
            "/events/1/action: action \"X\" is only added at t = 50, after this event");
  EXPECT_EQ(error_of(add_x + R"(, {"time": 60, "kind": "cancel_action", "action": "X"},
                        {"time": 70, "kind": "task_failure", "uav": "U2", "task": "X/wp0"},
                        {"time": 5, "kind": "task_failure", "uav": "U1", "task": ")" +
                     first_task + R"("})"),
            "no error");
  // The simulator refuses such a timeline too, rather than skipping the event.
  sim::EventTimeline bad;
  bad.events.push_back({1.0, sim::UavFailure{"U9"}});
  EXPECT_THROW(sim::Simulator(scenario, bad, testing::fast_config()), io::InputError);
}

}  // namespace
}  // namespace linecrew
