// The simulated world's bodies and walking workers.
#include "linecrew/sim/world_state.hpp"

#include "linecrew/check/timeline.hpp"

namespace linecrew::sim {

WorldState WorldState::from_scenario(const model::Scenario& scenario,
                                     const battery::BatteryModel& battery) {
  WorldState world;
  world.scenario = &scenario;
  world.battery = &battery;
  const model::FleetState initial = model::initial_state(scenario);
  world.uavs.reserve(scenario.uavs.size());
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    const model::Uav& uav = scenario.uavs[i];
    UavBody body;
    body.spec = &uav;
    body.position = uav.start_position;
    body.charge = uav.start_charge();
    body.min_charge = body.charge;
    if (const model::UavState* state = initial.find(uav.id)) body.landed = state->landed;
    if (uav.tool) {
      body.has_tool = true;
      body.tool = *uav.tool;
    }
    world.uavs.push_back(std::move(body));
  }
  for (const auto& worker : scenario.world.workers) {
    WorkerBody body;
    body.id = worker.id;
    body.position = worker.position;
    world.workers.push_back(std::move(body));
  }
  world.images.reserve(16);
  return world;
}

int WorldState::uav_index(const std::string& id) const {
  for (std::size_t i = 0; i < uavs.size(); ++i)
    if (uavs[i].spec->id == id) return static_cast<int>(i);
  return -1;
}

int WorldState::worker_index(const std::string& id) const {
  for (std::size_t i = 0; i < workers.size(); ++i)
    if (workers[i].id == id) return static_cast<int>(i);
  return -1;
}

void WorldState::advance_workers(double dt) {
  for (auto& worker : workers) {
    double budget = worker.speed * dt;
    while (budget > 0.0 && worker.next < worker.path.size()) {
      const model::Vec3 to = worker.path[worker.next] - worker.position;
      const double gap = to.norm();
      if (gap <= budget) {
        worker.position = worker.path[worker.next];
        ++worker.next;
        budget -= gap;
      } else {
        worker.position += to * (budget / gap);
        budget = 0.0;
      }
    }
  }
}

}  // namespace linecrew::sim
