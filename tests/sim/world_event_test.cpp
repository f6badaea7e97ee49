// sim::apply_world_event alone: each world-side event does what the simulator's events do.
#include <gtest/gtest.h>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/sim/world_event.hpp"

namespace linecrew {
namespace {

using agent::CommandKind;
using agent::CommandStatus;

class WorldEvent : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario.name = "events";
    scenario.world.stations.push_back({"S1", model::Vec3(0, 0, 0)});
    scenario.world.workers.push_back({"W1", model::Vec3(10, 0, 0)});
    model::Uav uav;
    uav.id = "U1";
    uav.type = "SafetyACW";
    uav.speed = 5.0;
    uav.home_station = "S1";
    uav.start_position = model::Vec3(50, 0, 20);  // airborne
    uav.battery.capacity = 100.0;
    uav.initial_charge = 10.0;
    scenario.uavs.push_back(uav);
    world = sim::WorldState::from_scenario(scenario, battery::default_battery_model());
  }
  template <typename Body>
  static sim::Event at(double t, Body body) {
    return {t, std::move(body)};
  }
  model::Scenario scenario;
  sim::WorldState world;
};

TEST_F(WorldEvent, AChargeDropBelowZeroInTheAirBringsTheUavDown) {
  sim::SimulatedController controller(world, 0);
  agent::Command hover;
  hover.kind = CommandKind::hold;
  controller.start(hover);
  const auto effect =
      sim::apply_world_event(world, &controller, at(1, sim::BatteryDrop{"U1", 10.5}));
  EXPECT_TRUE(effect.applied);
  EXPECT_EQ(effect.uav, 0);
  EXPECT_TRUE(effect.battery_fault);
  EXPECT_TRUE(effect.uav_down);
  EXPECT_TRUE(world.uavs[0].depleted);
  EXPECT_FALSE(world.uavs[0].alive);
  EXPECT_DOUBLE_EQ(world.uavs[0].fault_energy, 10.5);
  EXPECT_DOUBLE_EQ(world.uavs[0].min_charge, -0.5);
  EXPECT_EQ(controller.poll().status, CommandStatus::failed);
}

TEST_F(WorldEvent, ADropToZeroWithinTheToleranceIsNoFall) {
  sim::SimulatedController controller(world, 0);
  const auto effect =
      sim::apply_world_event(world, &controller, at(1, sim::BatteryDrop{"U1", 10.0}));
  EXPECT_TRUE(effect.battery_fault);
  EXPECT_FALSE(effect.uav_down);
  EXPECT_TRUE(world.uavs[0].alive);
}

TEST_F(WorldEvent, DrainFactorsCompound) {
  sim::SimulatedController controller(world, 0);
  sim::apply_world_event(world, &controller, at(1, sim::DrainFactor{"U1", 1.5}));
  const auto effect =
      sim::apply_world_event(world, &controller, at(2, sim::DrainFactor{"U1", 2.0}));
  EXPECT_TRUE(effect.battery_fault);
  EXPECT_FALSE(effect.uav_down);
  EXPECT_DOUBLE_EQ(world.uavs[0].drain_factor, 3.0);
}

TEST_F(WorldEvent, AUavFailureStopsItForGood) {
  sim::SimulatedController controller(world, 0);
  const auto effect = sim::apply_world_event(world, &controller, at(1, sim::UavFailure{"U1"}));
  EXPECT_TRUE(effect.uav_down);
  EXPECT_FALSE(effect.battery_fault);
  EXPECT_FALSE(world.uavs[0].alive);
  EXPECT_FALSE(world.uavs[0].depleted);
}

TEST_F(WorldEvent, ATaskFailureFailsTheNextTaskCommandAtTheTasksPlacesOnly) {
  sim::SimulatedController controller(world, 0);
  const model::Vec3 place(50, 0, 20);
  sim::apply_world_event(world, &controller, at(1, sim::TaskFailure{"U1", "A1/wp0", "camera"}),
                         {place});
  agent::Command image;
  image.kind = CommandKind::take_image;
  image.duration = 1.0;
  image.target = model::Vec3(60, 0, 20);  // another task's place: not this one
  controller.start(image);
  EXPECT_EQ(controller.poll().status, CommandStatus::running);
  image.target = place;
  controller.start(image);
  ASSERT_EQ(controller.poll().status, CommandStatus::failed);
  EXPECT_EQ(controller.poll().failure_reason, "camera");
}

TEST_F(WorldEvent, AWorkerStartsWalkingTheirPath) {
  const auto effect = sim::apply_world_event(
      world, nullptr, at(1, sim::WorkerMove{"W1", {model::Vec3(10, 30, 0)}, 2.0}));
  EXPECT_TRUE(effect.applied);
  EXPECT_EQ(effect.uav, -1);
  world.advance_workers(5.0);
  EXPECT_NEAR(world.workers[0].position.y(), 10.0, 1e-9);
}

TEST_F(WorldEvent, LinkAndCrewEventsAndUavsNotFlownHereAreNotApplied) {
  sim::SimulatedController controller(world, 0);
  EXPECT_FALSE(
      sim::apply_world_event(world, &controller, at(1, sim::CommDropout{"U1", 5.0})).applied);
  EXPECT_FALSE(sim::apply_world_event(world, &controller, at(1, sim::CancelAction{"A1"})).applied);
  const auto other = sim::apply_world_event(world, nullptr, at(1, sim::UavFailure{"U1"}));
  EXPECT_FALSE(other.applied);
  EXPECT_EQ(other.uav, 0);
  EXPECT_TRUE(world.uavs[0].alive);
  EXPECT_FALSE(sim::apply_world_event(world, &controller, at(1, sim::UavFailure{"U9"})).applied);
}

}  // namespace
}  // namespace linecrew
