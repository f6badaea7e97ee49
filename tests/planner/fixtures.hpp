#pragma once
// Hand-built scenarios shared by the planner tests (JSON IO lives in another branch).

#include <cstdint>

#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/planner/generator.hpp"

namespace linecrew::planner::testing {

/// A UAV with the generator's tight battery shape, landed at S1.
inline model::Uav make_uav(const std::string& id, const std::string& type,
                           std::vector<std::string> caps, double capacity = 200.0) {
  model::Uav u;
  u.id = id;
  u.type = type;
  u.capabilities = std::move(caps);
  u.speed = 5.0;
  u.start_position = model::Vec3(0, 0, 0);
  u.home_station = "S1";
  u.battery.capacity = capacity;
  u.battery.reserve = 20.0;
  u.battery.travel_rate = 1.0;
  u.battery.hover_rate = 0.8;
  u.battery.work_rate = 1.2;
  u.battery.recharge_fixed_time = 30.0;
  u.battery.recharge_rate = 2.0;
  return u;
}

/// The paper's Fig. 3: two UAVs; deliver, inspect, monitor, inspect; only UAV-1 can deliver;
/// the monitor outlasts one battery.
inline model::Scenario fig3_scenario() {
  model::Scenario s;
  s.name = "fig3";
  s.world.stations = {{"S1", model::Vec3(0, 0, 0)}, {"S2", model::Vec3(90, 10, 0)}};
  s.world.depots = {{"D1", model::Vec3(20, 0, 0), {"clamp"}}};
  s.world.workers = {{"W1", model::Vec3(100, 0, 0)}};
  s.uavs = {make_uav("UAV-1", "PhysicalACW", {"deliver", "inspect", "monitor"}),
            make_uav("UAV-2", "SafetyACW", {"monitor", "inspect"})};
  model::Action deliver{"A1-deliver", 1.0, 0.0, std::nullopt,
                        model::DeliverRequest{"clamp", "W1", 5.0}};
  model::Action inspect1{
      "A2-inspect", 1.0, 0.0, std::nullopt,
      model::InspectRequest{{model::Vec3(60, 30, 10), model::Vec3(70, 30, 10)}, 5.0}};
  model::Action monitor{"A3-monitor", 1.0, 0.0, std::nullopt,
                        model::MonitorRequest{"W1", 1, 5.0, 3.0, 250.0}};
  model::Action inspect2{
      "A4-inspect", 1.0, 0.0, std::nullopt,
      model::InspectRequest{{model::Vec3(40, -30, 10), model::Vec3(50, -30, 10)}, 5.0}};
  s.actions = {deliver, inspect1, monitor, inspect2};
  return s;
}

/// One more inspect action, "NEW" (tasks NEW/wp0 and NEW/wp1), priority 2, for repair tests.
inline model::Action new_inspect_action() {
  return {"NEW", 2.0, 0.0, std::nullopt,
          model::InspectRequest{{model::Vec3(100, 100, 15), model::Vec3(110, 100, 15)}, 5.0}};
}

/// A generated problem of `family`; `arrival_spread` > 0 spreads the tasks' arrivals.
inline model::Problem generated_problem(ScenarioFamily family, int uavs, int tasks,
                                        std::uint64_t seed, double arrival_spread = 0.0) {
  GeneratorOptions g;
  g.family = family;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  g.arrival_spread = arrival_spread;
  return model::make_problem(generate_scenario(g));
}

}  // namespace linecrew::planner::testing
