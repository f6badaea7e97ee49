// The Gantt chart model built from plans: bars per step, travel, relays, sync groups.
#include <gtest/gtest.h>

#include "linecrew/check/validator.hpp"
#include "linecrew/viz/gantt.hpp"
#include "viz/viz_fixtures.hpp"

namespace linecrew {
namespace {

using viz::BarKind;

std::vector<BarKind> kinds(const viz::GanttRow& row) {
  std::vector<BarKind> out;
  for (const auto& bar : row.bars) out.push_back(bar.kind);
  return out;
}

TEST(GanttFromPlan, FixturePlanHasOneBarPerStepPlusTravelAndWaits) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto plan = testing::small_plan(problem);
  ASSERT_TRUE(check::validate(problem, plan).empty());
  const auto chart = viz::gantt_from_plan(problem, plan);

  ASSERT_EQ(chart.rows.size(), 2u);
  EXPECT_EQ(chart.rows[0].uav, "U1");
  EXPECT_EQ(chart.rows[0].type, "PhysicalACW");
  EXPECT_EQ(chart.rows[1].uav, "U2");
  // U1 leaves S1 at once: every step is preceded by travel.
  const std::vector<BarKind> u1 = {
      BarKind::travel, BarKind::inspect, BarKind::travel,  BarKind::inspect, BarKind::travel,
      BarKind::tool,   BarKind::travel,  BarKind::deliver, BarKind::travel,  BarKind::monitor};
  EXPECT_EQ(kinds(chart.rows[0]), u1);
  // U2 sits landed at S1 until it must leave to be on time for the coalition.
  const std::vector<BarKind> u2 = {BarKind::wait, BarKind::travel, BarKind::monitor};
  EXPECT_EQ(kinds(chart.rows[1]), u2);

  const auto& r0 = chart.rows[0].bars;
  EXPECT_EQ(r0[1].label, "A1");
  EXPECT_EQ(r0[1].task, "A1/wp0");
  EXPECT_EQ(r0[5].label, "+wrench");
  EXPECT_EQ(r0[7].label, "A3");
  EXPECT_EQ(r0[9].label, "A2");
  // Travel bars span departure to arrival: S1 → (50,0) at 10 m/s.
  EXPECT_NEAR(r0[0].start, 0.0, 1e-9);
  EXPECT_NEAR(r0[0].end, 5.0, 1e-9);
  // Consecutive bars tile the row without overlap.
  for (std::size_t i = 1; i < r0.size(); ++i) EXPECT_GE(r0[i].start, r0[i - 1].end - 1e-9);

  // The crew-2 monitor: both members in one sync group, starting together.
  const auto& m1 = chart.rows[0].bars.back();
  const auto& m2 = chart.rows[1].bars.back();
  EXPECT_FALSE(m1.sync_group.empty());
  EXPECT_EQ(m1.sync_group, m2.sync_group);
  EXPECT_DOUBLE_EQ(m1.start, m2.start);
  EXPECT_EQ(m1.slot, 0);
  EXPECT_EQ(m2.slot, 1);
  EXPECT_FALSE(m1.relay_in || m1.relay_out || m2.relay_in || m2.relay_out);

  EXPECT_DOUBLE_EQ(chart.t0, 0.0);
  EXPECT_DOUBLE_EQ(chart.t1, m1.end);
  EXPECT_NE(chart.title.find("small"), std::string::npos);
}

TEST(GanttFromPlan, ChargeCurveFollowsTheTimeline) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto plan = testing::small_plan(problem);
  const auto chart = viz::gantt_from_plan(problem, plan);
  ASSERT_TRUE(chart.rows[0].charge.has_value());
  const auto& curve = *chart.rows[0].charge;
  ASSERT_GE(curve.size(), 2u);
  EXPECT_DOUBLE_EQ(curve.front().second, 1000.0);
  const auto timeline = check::derive_timeline(problem, plan);
  EXPECT_NEAR(curve.back().second, timeline[0].final_charge, 1e-9);
  for (std::size_t i = 1; i < curve.size(); ++i) {
    EXPECT_GE(curve[i].first, curve[i - 1].first);
    EXPECT_LE(curve[i].second, curve[i - 1].second + 1e-9);  // no recharge in this plan
  }
  EXPECT_DOUBLE_EQ(chart.rows[0].capacity, 1000.0);
  EXPECT_DOUBLE_EQ(chart.rows[0].reserve, 100.0);
}

TEST(GanttFromPlan, RelayTakeOverAndHandOverAreFlagged) {
  const auto c = testing::relay_case();
  ASSERT_TRUE(check::validate(c.problem, c.plan).empty());
  const auto chart = viz::gantt_from_plan(c.problem, c.plan);
  ASSERT_EQ(chart.rows.size(), 2u);
  const viz::GanttBar* leaving = nullptr;
  for (const auto& bar : chart.rows[0].bars) {
    if (bar.kind == BarKind::monitor) leaving = &bar;
  }
  const viz::GanttBar* taking = nullptr;
  for (const auto& bar : chart.rows[1].bars) {
    if (bar.kind == BarKind::monitor) taking = &bar;
  }
  ASSERT_TRUE(leaving && taking);
  EXPECT_TRUE(leaving->relay_out);
  EXPECT_FALSE(leaving->relay_in);
  EXPECT_TRUE(taking->relay_in);
  EXPECT_FALSE(taking->relay_out);
  EXPECT_DOUBLE_EQ(leaving->end, taking->start);
  EXPECT_TRUE(leaving->sync_group.empty());  // crew 1: nothing to synchronise
  EXPECT_EQ(chart.rows[0].bars.back().kind, BarKind::recharge);
}

TEST(GanttFromPlan, WorkDoneBeforeThePlanIsNotATakeOver) {
  auto c = testing::relay_case();
  c.problem.state.progress.push_back({"A2/monitor", 50.0, false});
  c.plan.uavs.erase(c.plan.uavs.begin());
  const auto chart = viz::gantt_from_plan(c.problem, c.plan);
  for (const auto& bar : chart.rows[1].bars) EXPECT_FALSE(bar.relay_in);
}

TEST(GanttFromPlan, Fig3PlanIsFeasibleAndShowsRelayAndSync) {
  const auto problem = model::make_problem(testing::fig3_scenario());
  const auto plan = testing::fig3_plan(problem);
  for (const auto& v : check::validate(problem, plan)) ADD_FAILURE() << check::describe(v);
  const auto chart = viz::gantt_from_plan(problem, plan);
  ASSERT_EQ(chart.rows.size(), 4u);
  int relay_in = 0, relay_out = 0, synced = 0;
  for (const auto& row : chart.rows) {
    for (const auto& bar : row.bars) {
      relay_in += bar.relay_in;
      relay_out += bar.relay_out;
      synced += bar.kind == BarKind::monitor && bar.sync_group == "A2/monitor@0.00";
    }
  }
  EXPECT_EQ(relay_in, 1);
  EXPECT_EQ(relay_out, 1);
  EXPECT_EQ(synced, 2);
}

TEST(GanttFromPlan, UavsWithoutStepsGetEmptyRowsAndUnknownOnesComeLast) {
  const auto problem = model::make_problem(testing::small_scenario());
  model::Plan plan;
  plan.uavs.push_back({"X9", {}});
  const auto chart = viz::gantt_from_plan(problem, plan);
  ASSERT_EQ(chart.rows.size(), 3u);
  EXPECT_TRUE(chart.rows[0].bars.empty());
  EXPECT_EQ(chart.rows[2].uav, "X9");
  EXPECT_EQ(chart.rows[2].type, "?");
  EXPECT_GT(chart.t1, chart.t0);
}

}  // namespace
}  // namespace linecrew
