#include <gtest/gtest.h>

#include <cmath>

#include "linecrew/model/lowering.hpp"
#include "support/fixtures.hpp"

namespace linecrew {
namespace {

TEST(Lowering, InspectGivesOneUnsplitSingleUavTaskPerWaypoint) {
  const auto s = testing::small_scenario();
  const auto tasks = model::lower(s.actions[0], s.world);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].id, "A1/wp0");
  EXPECT_EQ(tasks[1].id, "A1/wp1");
  for (int i = 0; i < 2; ++i) {
    const auto& t = tasks[static_cast<std::size_t>(i)];
    EXPECT_EQ(t.crew_size, 1);
    EXPECT_EQ(t.split, model::SplitPolicy::none);
    EXPECT_EQ(t.kind, model::TaskKind::inspect);
    EXPECT_EQ(t.capability, "inspect");
    EXPECT_EQ(t.waypoint_index, i);
    EXPECT_DOUBLE_EQ(t.duration, 10.0);
    EXPECT_EQ(t.action_id, "A1");
  }
  EXPECT_EQ(tasks[1].position, model::Vec3(60, 0, 0));
}

TEST(Lowering, MonitorGivesOneRelayTaskWithViewpointsAtStandoff) {
  auto s = testing::small_scenario();
  auto& m = std::get<model::MonitorRequest>(s.actions[1].request);
  m.crew_size = 3;
  m.height = 4.0;
  const auto tasks = model::lower(s.actions[1], s.world);
  ASSERT_EQ(tasks.size(), 1u);
  const auto& t = tasks[0];
  EXPECT_EQ(t.split, model::SplitPolicy::relay);
  EXPECT_EQ(t.crew_size, 3);
  EXPECT_TRUE(t.hard_crew);
  EXPECT_EQ(t.worker, "W1");
  ASSERT_EQ(t.viewpoints.size(), 3u);
  const model::Vec3 worker(0, 100, 0);
  for (const auto& v : t.viewpoints) {
    EXPECT_NEAR(std::hypot(v.x() - worker.x(), v.y() - worker.y()), 5.0, 1e-9);
    EXPECT_NEAR(v.z(), 4.0, 1e-12);
  }
  // Distinct viewpoints, evenly spread: pairwise distance of an equilateral triangle.
  EXPECT_NEAR(model::distance(t.viewpoints[0], t.viewpoints[1]), 5.0 * std::sqrt(3.0), 1e-9);
  EXPECT_DOUBLE_EQ(t.priority, 2.0);
}

TEST(Lowering, DeliverNeedsToolAndCapability) {
  const auto s = testing::small_scenario();
  const auto tasks = model::lower(s.actions[2], s.world);
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0].capability, "deliver");
  EXPECT_EQ(tasks[0].tool, std::optional<std::string>("wrench"));
  EXPECT_EQ(tasks[0].position, model::Vec3(0, 100, 0));
  EXPECT_EQ(tasks[0].crew_size, 1);
}

TEST(Lowering, UnknownWorkerThrows) {
  auto s = testing::small_scenario();
  std::get<model::MonitorRequest>(s.actions[1].request).worker = "nobody";
  EXPECT_THROW(model::lower(s.actions[1], s.world), std::invalid_argument);
}

TEST(Lowering, ProblemHasEveryTaskAndInitialState) {
  auto s = testing::small_scenario();
  s.uavs[1].start_position = model::Vec3(5, 5, 0);
  s.uavs[1].initial_charge = 400;
  const auto p = model::make_problem(s);
  EXPECT_EQ(p.tasks.size(), 4u);
  ASSERT_EQ(p.state.uavs.size(), 2u);
  EXPECT_TRUE(p.state.uavs[0].landed);   // starts on its home station
  EXPECT_FALSE(p.state.uavs[1].landed);  // starts elsewhere: airborne
  EXPECT_DOUBLE_EQ(p.state.uavs[0].charge, 1000);
  EXPECT_DOUBLE_EQ(p.state.uavs[1].charge, 400);
}

TEST(Lowering, StartLandedOverridesTheHomeStationRule) {
  auto s = testing::small_scenario();
  s.uavs[0].start_landed = false;  // on its home station, but hovering there
  s.uavs[1].start_position = model::Vec3(5, 5, 0);
  s.uavs[1].start_landed = true;  // on the ground away from any station
  const auto p = model::make_problem(s);
  EXPECT_FALSE(p.state.uavs[0].landed);
  EXPECT_TRUE(p.state.uavs[1].landed);
}

}  // namespace
}  // namespace linecrew
