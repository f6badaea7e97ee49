// The simulated controller alone: landing with and without a station under the UAV.
#include <gtest/gtest.h>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/sim/simulated_controller.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew {
namespace {

using agent::CommandKind;
using agent::CommandStatus;

/// One UAV, 20 m up, 50 m from the only station.
model::Scenario one_uav(double charge) {
  model::Scenario scenario;
  scenario.name = "controller";
  scenario.world.stations.push_back({"S1", model::Vec3(0, 0, 0)});
  model::Uav uav;
  uav.id = "U1";
  uav.type = "PhysicalACW";
  uav.speed = 5.0;
  uav.home_station = "S1";
  uav.start_position = model::Vec3(50, 0, 20);
  uav.battery.capacity = 600.0;
  uav.initial_charge = charge;
  uav.battery.reserve = 60.0;
  scenario.uavs.push_back(uav);
  return scenario;
}

class SimController : public ::testing::Test {
 protected:
  void SetUp() override {
    world = sim::WorldState::from_scenario(scenario, battery::default_battery_model());
  }
  void run(sim::SimulatedController& controller, int steps, double dt = 0.1) {
    for (int k = 0; k < steps; ++k) controller.advance(dt);
  }
  model::Scenario scenario = one_uav(300.0);
  sim::WorldState world;
};

TEST_F(SimController, LandAndChargeAwayFromEveryStationChargesNothingAndNeverSucceeds) {
  sim::SimulatedController controller(world, 0);
  ASSERT_FALSE(world.uavs[0].landed);
  const double before = world.uavs[0].charge;
  agent::Command command;
  command.kind = CommandKind::land_and_charge;
  command.station = "S1";
  controller.start(command);
  run(controller, 2000);  // 200 s, far beyond any recharge time
  EXPECT_TRUE(world.uavs[0].landed);
  EXPECT_DOUBLE_EQ(world.uavs[0].charge, before);
  EXPECT_EQ(controller.poll().status, CommandStatus::running);
}

TEST_F(SimController, LandAndChargeOnAStationPadChargesToFull) {
  world.uavs[0].position = model::Vec3(0.5, 0, 0);  // within the pad's radius
  sim::SimulatedController controller(world, 0);
  agent::Command command;
  command.kind = CommandKind::land_and_charge;
  command.station = "S1";
  controller.start(command);
  run(controller, 20000);
  EXPECT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_DOUBLE_EQ(world.uavs[0].charge, 600.0);
}

TEST_F(SimController, LandLandsWhereItIsAndSucceedsWithoutCharging) {
  sim::SimulatedController controller(world, 0);
  const double before = world.uavs[0].charge;
  agent::Command command;
  command.kind = CommandKind::land;
  command.target = world.uavs[0].position;
  controller.start(command);
  run(controller, 1);
  EXPECT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_TRUE(world.uavs[0].landed);
  EXPECT_EQ(world.uavs[0].position, model::Vec3(50, 0, 20));
  EXPECT_DOUBLE_EQ(world.uavs[0].charge, before);
  run(controller, 100);  // landed, with no command: nothing drains
  EXPECT_DOUBLE_EQ(world.uavs[0].charge, before);
}

}  // namespace
}  // namespace linecrew
