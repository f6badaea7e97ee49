// The simulated controller alone: landing with and without a station under the UAV, work that
// ends at its exact time within a world step, the depletion tolerance.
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
  uav.battery.travel_rate = 1.0;
  uav.battery.hover_rate = 0.5;
  uav.battery.work_rate = 2.0;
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
  /// A command done where the UAV is (an image, a monitor, a hold), lasting `duration`.
  agent::Command here(CommandKind kind, double duration) const {
    agent::Command command;
    command.kind = kind;
    command.target = world.uavs[0].position;
    command.duration = duration;
    return command;
  }
  /// The flight that follows in these tests: toward the station at the UAV's height, along -x.
  static agent::Command toward_station() {
    agent::Command go;
    go.kind = CommandKind::go_to;
    go.target = model::Vec3(0, 0, 20);
    return go;
  }
  model::Scenario scenario = one_uav(300.0);
  sim::WorldState world;
};

TEST_F(SimController, SensorsReadInPlaceAreTheSensors) {
  // read_sensors fills the agent's one Sensors object every tick: it must leave exactly what
  // sensors() returns, whatever the object held before (a tool carried, then none).
  sim::SimulatedController controller(world, 0);
  const auto same = [](const agent::Sensors& a, const agent::Sensors& b) {
    return a.position == b.position && a.charge == b.charge && a.has_tool == b.has_tool &&
           a.tool == b.tool && a.landed == b.landed;
  };
  agent::Sensors out;
  out.tool = "a tool name longer than any short-string buffer";
  out.has_tool = true;
  controller.read_sensors(out);
  EXPECT_TRUE(same(out, controller.sensors()));
  EXPECT_EQ(out.tool, "");
  world.uavs[0].has_tool = true;
  world.uavs[0].tool = "wrench";
  world.uavs[0].landed = true;
  run(controller, 3);
  controller.read_sensors(out);
  EXPECT_TRUE(same(out, controller.sensors()));
  EXPECT_EQ(out.tool, "wrench");
  EXPECT_TRUE(out.landed);
}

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

TEST_F(SimController, AnImageEndsAtItsExactTimeAndTheRestOfTheStepGoesToTheNextCommand) {
  sim::SimulatedController controller(world, 0);
  const agent::Command image = here(CommandKind::take_image, 0.25);
  controller.start(image);
  run(controller, 3);  // 0.3 s: the image ends 0.05 s before the third step's end
  ASSERT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 2.0 * 0.25, 1e-12);  // work only, no hover yet
  // The next command, started at the next tick, runs those 0.05 s too: 0.15 s of travel.
  controller.start(toward_station());
  run(controller, 1);
  EXPECT_NEAR(world.uavs[0].position.x(), 50.0 - 5.0 * 0.15, 1e-9);
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 0.5 - 1.0 * 0.15, 1e-12);
}

TEST_F(SimController, WithoutANextCommandTheRestOfTheStepIsAHover) {
  sim::SimulatedController controller(world, 0);
  const agent::Command image = here(CommandKind::take_image, 0.25);
  controller.start(image);
  run(controller, 4);  // the fourth step idles: its 0.1 s and the third's last 0.05 s hover
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 2.0 * 0.25 - 0.5 * 0.15, 1e-12);
  EXPECT_NEAR(world.uavs[0].hover_wait, 0.15, 1e-12);
}

TEST_F(SimController, AFlightEndsAtItsArrivalAndTheNextCommandGetsTheRest) {
  sim::SimulatedController controller(world, 0);
  agent::Command go;
  go.kind = CommandKind::go_to;
  go.target = model::Vec3(48.7, 0, 20);  // 1.3 m: 0.26 s at 5 m/s
  controller.start(go);
  run(controller, 3);
  ASSERT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 0.26, 1e-12);
  controller.start(here(CommandKind::take_image, 0.14));  // 0.04 s carried + 0.1 s: one step
  run(controller, 1);
  EXPECT_EQ(controller.poll().status, CommandStatus::succeeded);
}

TEST_F(SimController, ATimedMonitorEndsAtItsExactTimeLikeAnImage) {
  // A monitor given its work length ends within the step (issue 16: ended on the next tick it
  // worked up to a tick longer than the plan gave energy for); the rest goes to the next command.
  sim::SimulatedController controller(world, 0);
  const agent::Command monitor = here(CommandKind::monitor, 0.25);
  controller.start(monitor);
  run(controller, 3);
  ASSERT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 2.0 * 0.25, 1e-12);  // 0.25 s of work, no more
  controller.start(toward_station());
  run(controller, 1);
  EXPECT_NEAR(world.uavs[0].position.x(), 50.0 - 5.0 * 0.15, 1e-9);
  // Without a duration it runs until cancelled, as before.
  agent::Command open = monitor;
  open.duration = 0.0;
  controller.start(open);
  run(controller, 30);
  EXPECT_EQ(controller.poll().status, CommandStatus::running);
}

TEST_F(SimController, ATimedHoldEndsItsDurationAfterItsStartCountingTheCarriedPart) {
  sim::SimulatedController controller(world, 0);
  const agent::Command image = here(CommandKind::take_image, 0.25);
  controller.start(image);
  run(controller, 3);  // ends 0.05 s before the step's end
  ASSERT_EQ(controller.poll().status, CommandStatus::succeeded);
  // Started at the next tick for 0.12 s: it holds the carried 0.05 s and 0.12 s more, ending
  // 0.02 s into its second step, which it hands on to the next command.
  agent::Command hold;
  hold.kind = CommandKind::hold;
  hold.duration = 0.12;
  controller.start(hold);
  run(controller, 1);
  EXPECT_EQ(controller.poll().status, CommandStatus::running);
  run(controller, 1);
  ASSERT_EQ(controller.poll().status, CommandStatus::succeeded);
  EXPECT_NEAR(world.uavs[0].hover_wait, 0.17, 1e-12);
  EXPECT_NEAR(world.uavs[0].charge, 300.0 - 0.5 - 0.5 * 0.17, 1e-12);
  controller.start(toward_station());
  run(controller, 1);
  EXPECT_NEAR(world.uavs[0].position.x(), 50.0 - 5.0 * 0.18, 1e-9);
}

TEST_F(SimController, ACommandEndingAtOnceCarriesAtMostOneStep) {
  sim::SimulatedController controller(world, 0);
  agent::Command stay;
  stay.kind = CommandKind::go_to;
  stay.target = world.uavs[0].position;  // already there
  for (int k = 0; k < 5; ++k) {
    controller.start(stay);
    run(controller, 1);
  }
  controller.start(toward_station());
  run(controller, 1);
  EXPECT_NEAR(world.uavs[0].position.x(), 50.0 - 5.0 * 0.2, 1e-9);  // its step + one carried
}

TEST_F(SimController, RoundingBelowZeroIsNoFallButAnyRealShortfallIs) {
  sim::SimulatedController controller(world, 0);
  world.uavs[0].charge = 0.05 + 1e-9;  // a hover of 0.1 s costs 0.05
  run(controller, 1);
  EXPECT_TRUE(world.uavs[0].alive);
  EXPECT_FALSE(world.uavs[0].depleted);
  world.uavs[0].charge = 0.05 - 1e-9;  // 1e-9 short: rounding, within check::kTolerance
  run(controller, 1);
  EXPECT_TRUE(world.uavs[0].alive);
  EXPECT_DOUBLE_EQ(world.uavs[0].charge, 0.0);
  EXPECT_GE(world.uavs[0].min_charge, 0.0);
  run(controller, 1);  // 0.05 short: it falls
  EXPECT_TRUE(world.uavs[0].depleted);
  EXPECT_FALSE(world.uavs[0].alive);
}

}  // namespace
}  // namespace linecrew
