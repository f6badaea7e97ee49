// Seeded random scenarios. Only util::Rng is used, so output is identical across platforms.
#include "linecrew/planner/generator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "linecrew/util/rng.hpp"

namespace linecrew::planner {
namespace {

model::Vec3 random_point(util::Rng& rng, double size, double z_lo, double z_hi) {
  return {std::round(rng.uniform(0.0, size)), std::round(rng.uniform(0.0, size)),
          std::round(rng.uniform(z_lo, z_hi))};
}

}  // namespace

model::Scenario generate_scenario(const GeneratorOptions& options) {
  util::Rng rng(options.seed);
  model::Scenario s;
  s.name = "generated-u" + std::to_string(options.uavs) + "-t" + std::to_string(options.tasks) +
           "-s" + std::to_string(options.seed);
  const double size = options.site_size;

  const int stations = std::max(1, (options.uavs + 3) / 4);
  for (int i = 0; i < stations; ++i) {
    s.world.stations.push_back({"S" + std::to_string(i + 1), random_point(rng, size, 0.0, 0.0)});
  }
  s.world.depots.push_back({"D1", random_point(rng, size, 0.0, 0.0), {"wrench", "insulator"}});
  if (options.uavs > 4)
    s.world.depots.push_back({"D2", random_point(rng, size, 0.0, 0.0), {"clamp"}});
  const int workers = std::clamp(options.tasks / 8 + 1, 1, 12);
  for (int i = 0; i < workers; ++i) {
    s.world.workers.push_back({"W" + std::to_string(i + 1), random_point(rng, size, 0.0, 20.0)});
  }
  std::vector<std::string> tools;
  for (const auto& depot : s.world.depots)
    tools.insert(tools.end(), depot.tools.begin(), depot.tools.end());

  static const char* kTypes[] = {"PhysicalACW", "InspectionACW", "SafetyACW"};
  int monitor_capable = 0;
  bool any_deliver = false;
  for (int i = 0; i < options.uavs; ++i) {
    model::Uav uav;
    uav.id = "U" + std::to_string(i + 1);
    const int type = i % 3;
    uav.type = kTypes[type];
    switch (type) {
      case 0:
        uav.capabilities = {"deliver", "inspect"};
        break;
      case 1:
        uav.capabilities = {"inspect", "monitor"};
        break;
      default:
        uav.capabilities = {"monitor", "inspect"};
        break;
    }
    if (type == 0 && rng.chance(0.5)) uav.capabilities.push_back("monitor");
    monitor_capable += uav.has_capability("monitor") ? 1 : 0;
    any_deliver = any_deliver || uav.has_capability("deliver");
    uav.speed = std::round(rng.uniform(4.0, 10.0) * 10.0) / 10.0;
    const auto& home = s.world.stations[static_cast<std::size_t>(i % stations)];
    uav.home_station = home.id;
    uav.start_position = home.position;
    const double capacity =
        options.tight_batteries ? std::round(rng.uniform(250.0, 500.0)) : 3000.0;
    uav.battery.capacity = capacity;
    uav.battery.reserve = std::round(capacity * 0.1);
    uav.battery.travel_rate = 1.0;
    uav.battery.hover_rate = 0.8;
    uav.battery.work_rate = 1.2;
    uav.battery.recharge_fixed_time = 30.0;
    uav.battery.recharge_rate = 2.0;
    s.uavs.push_back(std::move(uav));
  }

  int produced = 0;
  int action_number = 0;
  while (produced < options.tasks) {
    model::Action action;
    action.id = "A" + std::to_string(++action_number);
    action.priority = static_cast<double>(rng.integer(1, 3));
    action.arrival_time =
        options.arrival_spread > 0.0 ? std::round(rng.uniform(0.0, options.arrival_spread)) : 0.0;
    const double roll = rng.uniform();
    const int left = options.tasks - produced;
    if (options.tools && any_deliver && roll < 0.2) {
      model::DeliverRequest d;
      d.tool = tools[static_cast<std::size_t>(
          rng.integer(0, static_cast<std::int64_t>(tools.size()) - 1))];
      d.worker = s.world.workers[static_cast<std::size_t>(rng.integer(0, workers - 1))].id;
      d.handover_time = std::round(rng.uniform(5.0, 15.0));
      action.request = d;
      produced += 1;
    } else if (monitor_capable > 0 && roll < 0.45) {
      model::MonitorRequest m;
      m.worker = s.world.workers[static_cast<std::size_t>(rng.integer(0, workers - 1))].id;
      const int max_crew = options.coalitions ? std::min(3, monitor_capable) : 1;
      m.crew_size = static_cast<int>(rng.integer(1, std::max(1, max_crew)));
      m.standoff = std::round(rng.uniform(4.0, 10.0));
      m.height = 3.0;
      m.duration = std::round(rng.uniform(60.0, options.tight_batteries ? 400.0 : 200.0));
      action.request = m;
      produced += 1;
    } else {
      model::InspectRequest r;
      const int count = static_cast<int>(std::min<std::int64_t>(left, rng.integer(1, 4)));
      const model::Vec3 centre = random_point(rng, size, 10.0, 25.0);
      for (int k = 0; k < count; ++k) {
        r.waypoints.push_back(centre + model::Vec3(std::round(rng.uniform(-30.0, 30.0)),
                                                   std::round(rng.uniform(-30.0, 30.0)), 0.0));
      }
      r.time_per_waypoint = std::round(rng.uniform(5.0, 20.0));
      action.request = r;
      produced += count;
    }
    s.actions.push_back(std::move(action));
  }
  return s;
}

}  // namespace linecrew::planner
