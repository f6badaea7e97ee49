// A scenario built in code is held to the loader's rules where it enters mission control (and
// so the simulator and the planner node), once: a caller that loaded it from a file says so and
// the round trip is not made again (issue 16).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "linecrew/io/input_error.hpp"
#include "linecrew/mission/mission_control.hpp"

namespace linecrew {
namespace {

/// Two inspection UAVs at one station, one waypoint to image.
model::Scenario two_uavs() {
  using model::Vec3;
  model::Scenario s;
  s.name = "checked";
  s.world.stations = {{"S1", Vec3(0, 0, 0)}};
  for (const char* id : {"U1", "U2"}) {
    model::Uav u;
    u.id = id;
    u.type = "SafetyACW";
    u.capabilities = {"inspect"};
    u.speed = 5;
    u.home_station = "S1";
    u.battery = {1000, 50, 1, 1, 1, 10, 5};
    s.uavs.push_back(u);
  }
  s.actions.push_back({"I", 1.0, 0.0, std::nullopt, model::InspectRequest{{Vec3(20, 0, 10)}, 5.0}});
  return s;
}

TEST(MissionScenarioCheck, CodeBuiltScenarioOutOfBoundsIsRefusedByField) {
  model::Scenario scenario = two_uavs();
  scenario.uavs[1].speed = std::numeric_limits<double>::infinity();
  try {
    mission::MissionControl control(scenario, mission::MissionConfig{});
    ADD_FAILURE() << "an infinite speed was accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::strstr(e.what(), "/uavs/1/speed"), nullptr) << e.what();
  }
  scenario = two_uavs();
  scenario.world.stations.at(0).position.x() = 1e12;
  EXPECT_THROW((mission::MissionControl{scenario, mission::MissionConfig{}}), io::InputError);
}

TEST(MissionScenarioCheck, AScenarioTheCallerLoadedIsNotCheckedAgain) {
  // The flag is the caller's word that io::load_scenario read it: no second round trip (the
  // same bad value passes, which no loaded scenario can hold).
  model::Scenario scenario = two_uavs();
  scenario.uavs[1].speed = std::numeric_limits<double>::infinity();
  mission::MissionConfig config;
  config.scenario_checked = true;
  EXPECT_NO_THROW((mission::MissionControl{scenario, config}));
  EXPECT_NO_THROW((mission::MissionControl{two_uavs(), mission::MissionConfig{}}));
}

}  // namespace
}  // namespace linecrew
