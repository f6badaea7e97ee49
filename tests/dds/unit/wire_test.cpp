// Every message survives value → generated C type → value unchanged, and received samples that
// do not convert are errors naming the field, never crashes or silent defaults.
#include <gtest/gtest.h>

#include "linecrew/dds/wire.hpp"

namespace {
using namespace linecrew;

template <typename T>
T round_trip(const T& value) {
  auto sample = dds::to_wire(value);
  return dds::from_wire(sample.get());
}

model::Task monitor_task() {
  model::Task t;
  t.id = "watch-W1/monitor";
  t.action_id = "watch-W1";
  t.kind = model::TaskKind::monitor;
  t.capability = "monitor";
  t.position = {1.5, -2.25, 18};
  t.viewpoints = {{7.5, -2.25, 21}, {-4.5, -2.25, 21}};
  t.duration = 900;
  t.crew_size = 2;
  t.hard_crew = false;
  t.split = model::SplitPolicy::relay;
  t.fragment_overhead = 3;
  t.min_fragment = 30;
  t.priority = 3;
  t.arrival_time = 12.5;
  t.deadline = 1200;
  t.tool = "insulator";
  t.worker = "W1";
  t.waypoint_index = -1;
  return t;
}

agent::TaskQueue sample_queue() {
  agent::TaskQueue q;
  q.uav = "UAV-2";
  q.plan_version = 7;
  q.sent_at = 301.25;
  agent::QueuedStep execute;
  execute.step = {model::StepKind::execute, "watch-W1/monitor", 1, 120.5, 60, "", "", 400, 460.5};
  execute.place = {7.5, -2.25, 21};
  execute.task = monitor_task();
  agent::QueuedStep recharge;
  recharge.step = {model::StepKind::recharge, "", 0, 0, 0, "S1", "", 470, 520};
  recharge.place = {40, -60, 0};
  agent::QueuedStep pick;
  pick.step = {model::StepKind::pick_tool, "", 0, 0, 5, "", "clamp", 530, 535};
  pick.place = {150, -80, 0};
  q.steps = {execute, recharge, pick};
  return q;
}

TEST(Wire, TaskQueueRoundTripsWithOptionalsSetAndUnset) {
  agent::TaskQueue q = sample_queue();
  EXPECT_EQ(round_trip(q), q);
  q.steps[0].task->deadline.reset();
  q.steps[0].task->tool.reset();
  q.steps[0].task->viewpoints.clear();
  EXPECT_EQ(round_trip(q), q);
  q.steps.clear();
  EXPECT_EQ(round_trip(q), q);
}

TEST(Wire, BeaconsAndOutcomesRoundTrip) {
  agent::Beacon b;
  b.uav = "UAV-1";
  b.time = 12.3;
  b.plan_version = 3;
  b.current_step = 2;
  b.current_task = "inspect-span-1/wp3";
  b.current_kind = "execute";
  b.progress = 4.5;
  b.bt_status = "running";
  b.charge = 512.25;
  b.position = {1, 2, 3};
  b.tool = "clamp";
  b.landed = true;
  b.emergency = true;
  b.awaiting_plan = true;
  b.drain_factor = 1.25;
  EXPECT_EQ(round_trip(b), b);
  const agent::PlannerBeacon pb{99.5, 12};
  EXPECT_EQ(round_trip(pb), pb);
  agent::TaskOutcome o = agent::outcome_of(sample_queue(), 0, "UAV-2", 460.5,
                                           agent::OutcomeKind::halted, 59.5, "new plan");
  o.offset = 30.0;
  o.run_from = 12.25;  // a continued run
  EXPECT_EQ(round_trip(o), o);
  EXPECT_EQ(round_trip(o).step_kind, model::StepKind::execute);
}

TEST(Wire, CrewRequestsCarryTheActionAsScenarioJson) {
  dds::CrewRequest r;
  r.origin = "crew-tablet-1";
  r.request_id = 4;
  r.kind = dds::CrewRequestKind::new_action;
  r.action = {"insulator-to-W2", 2.0, 60.0, 300.0, model::DeliverRequest{"insulator", "W2", 10.0}};
  EXPECT_EQ(round_trip(r), r);
  auto sample = dds::to_wire(r);
  EXPECT_NE(std::string(sample.get().action_json).find("\"deliver\""), std::string::npos);
  r.kind = dds::CrewRequestKind::update_action;
  r.action.request = model::InspectRequest{{{1, 2, 3}, {4, 5, 6}}, 8.0};
  EXPECT_EQ(round_trip(r), r);
  dds::CrewRequest cancel;
  cancel.origin = "o";
  cancel.kind = dds::CrewRequestKind::cancel_action;
  cancel.action.id = "watch-W1";
  EXPECT_EQ(round_trip(cancel).action.id, "watch-W1");
  const dds::CrewReply reply{"o", 4, false, "/waypoints: must not be empty"};
  EXPECT_EQ(round_trip(reply), reply);
}

TEST(Wire, MissionStatusRoundTrips) {
  dds::MissionStatus s;
  s.time = 50;
  s.plan_version = 4;
  s.replans = 3;
  s.resolved = false;
  s.uavs = {{"UAV-1", dds::UavState::lost, 300, "a/wp1", "execute", 3, 41.5},
            {"UAV-2", dds::UavState::awaiting_plan, 100, "", "idle", 0, 49}};
  s.tasks = {{"a/wp1", "a", dds::TaskFate::done, "", 33.5},
             {"b/monitor", "b", dds::TaskFate::unassignable, "no capable UAV", 0}};
  EXPECT_EQ(round_trip(s), s);
}

TEST(Wire, OutOfRangeEnumerationsAreErrorsNamingTheField) {
  auto outcome = dds::to_wire(agent::TaskOutcome{});
  outcome.get().step_kind = 9;
  try {
    dds::from_wire(outcome.get());
    FAIL() << "accepted step kind 9";
  } catch (const dds::WireError& e) {
    EXPECT_STREQ(e.what(), "TaskOutcome.step_kind: 9 is not a step kind");
  }
  outcome.get().step_kind = 0;
  outcome.get().outcome = 3;
  EXPECT_THROW(dds::from_wire(outcome.get()), dds::WireError);

  auto queue = dds::to_wire(sample_queue());
  queue.get().steps._buffer[0].task._buffer[0].kind = 200;
  EXPECT_THROW(dds::from_wire(queue.get()), dds::WireError);
}

TEST(Wire, MalformedCrewActionsNameTheJsonPointer) {
  dds::CrewRequest r;
  r.origin = "o";
  r.action = {"a", 1.0, 0.0, std::nullopt, model::InspectRequest{{{1, 2, 3}}, 5.0}};
  auto sample = dds::to_wire(r);
  dds_free(sample.get().action_json);
  sample.get().action_json = dds_string_dup(R"({"id":"a","kind":"inspect","waypoints":[]})");
  try {
    dds::from_wire(sample.get());
    FAIL() << "accepted an inspect action without waypoints";
  } catch (const dds::WireError& e) {
    EXPECT_NE(std::string(e.what()).find("CrewRequest.action_json: /waypoints"), std::string::npos)
        << e.what();
  }
  dds_free(sample.get().action_json);
  sample.get().action_json = dds_string_dup("{not json");
  EXPECT_THROW(dds::from_wire(sample.get()), dds::WireError);
  // The action's own id must be the one the request names.
  auto other = dds::to_wire(r);
  dds_free(other.get().action_id);
  other.get().action_id = dds_string_dup("b");
  EXPECT_THROW(dds::from_wire(other.get()), dds::WireError);
}

}  // namespace
