// The Cyclone transport on loopback, in one process: what each role hears, the QoS that
// matter (transient-local queues for late joiners, keep-all outcomes), rejected samples.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>

#include "dds_loopback.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/wire.hpp"

namespace {
using namespace linecrew;
using namespace std::chrono_literals;

dds::CycloneOptions options() {
  return {linecrew::testing::loopback_domain(), ""};
}

// Poll `t` into `inbox` until `done()` or 5 s pass.
bool poll_until(dds::Transport& t, dds::Inbox& inbox, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    t.wait(50ms);
    t.poll(inbox);
  }
  return done();
}

agent::TaskQueue queue_for(const std::string& uav, std::uint64_t version) {
  agent::TaskQueue q;
  q.uav = uav;
  q.plan_version = version;
  agent::QueuedStep step;
  step.step.kind = model::StepKind::recharge;
  step.step.station = "S1";
  q.steps.push_back(step);
  return q;
}

TEST(CycloneTransport, AgentsGetTheirOwnQueueEvenWhenTheyStartLate) {
  dds::CycloneTransport planner(dds::Endpoints::planner(), options());
  dds::CycloneTransport early(dds::Endpoints::agent("U1"), options());
  dds::Inbox inbox;
  // Wait for discovery so that the "early" agent truly hears it live.
  ASSERT_TRUE(
      poll_until(early, inbox, [&] { return planner.matched(dds::Topic::task_queue) > 0; }));
  planner.send(queue_for("U1", 1));
  planner.send(queue_for("U2", 1));
  planner.send(queue_for("U1", 2));  // keep-last 1 per UAV: the newest is what a late joiner gets
  ASSERT_TRUE(poll_until(early, inbox, [&] {
    return !inbox.queues.empty() && inbox.queues.back().plan_version == 2;
  }));
  for (const auto& q : inbox.queues) EXPECT_EQ(q.uav, "U1");

  dds::CycloneTransport late(dds::Endpoints::agent("U2"), options());
  dds::Inbox late_inbox;
  ASSERT_TRUE(poll_until(late, late_inbox, [&] { return !late_inbox.queues.empty(); }));
  ASSERT_EQ(late_inbox.queues.size(), 1u);
  EXPECT_EQ(late_inbox.queues[0], queue_for("U2", 1));
}

TEST(CycloneTransport, EveryOutcomeArrivesInOrderAndBeaconsReachThePlanner) {
  dds::CycloneTransport agent(dds::Endpoints::agent("U1"), options());
  // Written before the planner exists: transient-local keep-all replays them all.
  for (int i = 0; i < 40; ++i) {
    agent::TaskOutcome o;
    o.uav = "U1";
    o.plan_version = 1;
    o.step_index = i;
    agent.send(o);
  }
  dds::CycloneTransport planner(dds::Endpoints::planner(), options());
  dds::Inbox inbox;
  ASSERT_TRUE(poll_until(planner, inbox, [&] { return inbox.outcomes.size() >= 40; }));
  ASSERT_EQ(inbox.outcomes.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(inbox.outcomes[static_cast<std::size_t>(i)].step_index, i);

  agent::Beacon b;
  b.uav = "U1";
  b.charge = 42;
  ASSERT_TRUE(poll_until(planner, inbox, [&] {
    agent.send(b);  // best-effort: repeat until one arrives
    return !inbox.beacons.empty();
  }));
  EXPECT_EQ(inbox.beacons.back(), b);
}

TEST(CycloneTransport, CrewRequestsAndRepliesRoundTrip) {
  dds::CycloneTransport planner(dds::Endpoints::planner(), options());
  dds::CycloneTransport crew(dds::Endpoints::crew(), options());
  dds::CrewRequest request;
  request.origin = "crew-1";
  request.request_id = 1;
  request.action = {"a", 1.0, 0.0, std::nullopt, model::InspectRequest{{{1, 2, 3}}, 5.0}};
  crew.send(request);
  dds::Inbox at_planner, at_crew;
  ASSERT_TRUE(poll_until(planner, at_planner, [&] { return !at_planner.crew_requests.empty(); }));
  EXPECT_EQ(at_planner.crew_requests[0], request);
  ASSERT_TRUE(
      poll_until(crew, at_crew, [&] { return crew.matched(dds::Topic::crew_request) > 0; }));
  planner.send(dds::CrewReply{"crew-1", 1, true, ""});
  ASSERT_TRUE(poll_until(crew, at_crew, [&] { return !at_crew.crew_replies.empty(); }));
  EXPECT_TRUE(at_crew.crew_replies[0].accepted);
}

TEST(CycloneTransport, SamplesThatDoNotConvertAreReportedNotDropped) {
  dds::CycloneTransport planner(dds::Endpoints::planner(), options());
  // A foreign writer on the outcome topic sending a step kind linecrew does not know.
  const dds_entity_t participant = dds_create_participant(options().domain, nullptr, nullptr);
  ASSERT_GT(participant, 0);
  const auto& outcome_spec = dds::spec(dds::Topic::task_outcome);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t topic =
      dds_create_topic(participant, &dds::WireOf<agent::TaskOutcome>::descriptor(),
                       std::string(outcome_spec.dds_name).c_str(), qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(writer, 0);
  auto sample = dds::to_wire(agent::TaskOutcome{});
  sample.get().step_kind = 42;
  ASSERT_EQ(dds_write(writer, &sample.get()), DDS_RETCODE_OK);
  dds::Inbox inbox;
  ASSERT_TRUE(poll_until(planner, inbox, [&] { return !inbox.rejected.empty(); }));
  EXPECT_NE(inbox.rejected[0].find("rt/linecrew/task_outcome: TaskOutcome.step_kind: 42"),
            std::string::npos)
      << inbox.rejected[0];
  EXPECT_TRUE(inbox.outcomes.empty());
  dds_delete(participant);
}

TEST(CycloneTransport, SendingOnATopicTheRoleDoesNotWriteIsAnError) {
  dds::CycloneTransport observer(dds::Endpoints::observer(), options());
  EXPECT_THROW(observer.send(agent::Beacon{}), std::logic_error);
}

}  // namespace
