// Seeded random scenarios. Only util::Rng is used, so output is identical across platforms.
#include "linecrew/planner/generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "linecrew/util/rng.hpp"

namespace linecrew::planner {
namespace {

model::Vec3 random_point(util::Rng& rng, double size, double z_lo, double z_hi) {
  return {std::round(rng.uniform(0.0, size)), std::round(rng.uniform(0.0, size)),
          std::round(rng.uniform(z_lo, z_hi))};
}

const char* const kTypes[] = {"PhysicalACW", "InspectionACW", "SafetyACW"};

/// `prefix` followed by `n` ("U3"). Appending, rather than `"U" + std::to_string(n)`, also
/// avoids a false -Wrestrict of GCC 12 once inlined.
std::string numbered(const char* prefix, int n) {
  std::string id(prefix);
  id += std::to_string(n);
  return id;
}

// ---- standard family ------------------------------------------------------------------------

struct StandardFleet {
  int monitor_capable = 0;
  bool any_deliver = false;
};

StandardFleet add_standard_uavs(const GeneratorOptions& options, util::Rng& rng,
                                model::Scenario& s) {
  StandardFleet fleet;
  const int stations = static_cast<int>(s.world.stations.size());
  for (int i = 0; i < options.uavs; ++i) {
    model::Uav uav;
    uav.id = numbered("U", i + 1);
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
    fleet.monitor_capable += uav.has_capability("monitor") ? 1 : 0;
    fleet.any_deliver = fleet.any_deliver || uav.has_capability("deliver");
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
  return fleet;
}

model::Action standard_action(const GeneratorOptions& options, util::Rng& rng,
                              const model::Scenario& s, const std::vector<std::string>& tools,
                              const StandardFleet& fleet, int left, int& produced) {
  const double size = options.site_size;
  const int workers = static_cast<int>(s.world.workers.size());
  model::Action action;
  action.priority = static_cast<double>(rng.integer(1, 3));
  action.arrival_time =
      options.arrival_spread > 0.0 ? std::round(rng.uniform(0.0, options.arrival_spread)) : 0.0;
  const double roll = rng.uniform();
  if (options.tools && fleet.any_deliver && roll < 0.2) {
    model::DeliverRequest d;
    d.tool = tools[static_cast<std::size_t>(
        rng.integer(0, static_cast<std::int64_t>(tools.size()) - 1))];
    d.worker = s.world.workers[static_cast<std::size_t>(rng.integer(0, workers - 1))].id;
    d.handover_time = std::round(rng.uniform(5.0, 15.0));
    action.request = d;
    produced += 1;
  } else if (fleet.monitor_capable > 0 && roll < 0.45) {
    model::MonitorRequest m;
    m.worker = s.world.workers[static_cast<std::size_t>(rng.integer(0, workers - 1))].id;
    const int max_crew = options.coalitions ? std::min(3, fleet.monitor_capable) : 1;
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
      // One draw per statement: the order in which a call's arguments are evaluated is
      // unspecified (GCC and clang differ). y before x is the order of the published outputs.
      const double dy = std::round(rng.uniform(-30.0, 30.0));
      const double dx = std::round(rng.uniform(-30.0, 30.0));
      r.waypoints.push_back(centre + model::Vec3(dx, dy, 0.0));
    }
    r.time_per_waypoint = std::round(rng.uniform(5.0, 20.0));
    action.request = r;
    produced += count;
  }
  return action;
}

model::Scenario generate_standard(const GeneratorOptions& options) {
  util::Rng rng(options.seed);
  model::Scenario s;
  s.name = "generated-u" + std::to_string(options.uavs) + "-t" + std::to_string(options.tasks) +
           "-s" + std::to_string(options.seed);
  const double size = options.site_size;

  const int stations = std::max(1, (options.uavs + 3) / 4);
  for (int i = 0; i < stations; ++i) {
    s.world.stations.push_back({numbered("S", i + 1), random_point(rng, size, 0.0, 0.0)});
  }
  s.world.depots.push_back({"D1", random_point(rng, size, 0.0, 0.0), {"wrench", "insulator"}});
  if (options.uavs > 4)
    s.world.depots.push_back({"D2", random_point(rng, size, 0.0, 0.0), {"clamp"}});
  const int workers = std::clamp(options.tasks / 8 + 1, 1, 12);
  for (int i = 0; i < workers; ++i) {
    s.world.workers.push_back({numbered("W", i + 1), random_point(rng, size, 0.0, 20.0)});
  }
  std::vector<std::string> tools;
  for (const auto& depot : s.world.depots)
    tools.insert(tools.end(), depot.tools.begin(), depot.tools.end());

  const StandardFleet fleet = add_standard_uavs(options, rng, s);
  int produced = 0;
  int action_number = 0;
  while (produced < options.tasks) {
    const int left = options.tasks - produced;
    // The id is assigned after the draws so the draw order is the one of earlier releases.
    model::Action action = standard_action(options, rng, s, tools, fleet, left, produced);
    action.id = numbered("A", ++action_number);
    s.actions.push_back(std::move(action));
  }
  return s;
}

// ---- long_work family -----------------------------------------------------------------------

constexpr double kLongCapacity = 1200.0;   // flight-seconds at full charge
constexpr double kLongRecharge = 300.0;    // fixed recharge time, seconds
constexpr double kLongSpeed = 5.0;         // m/s
constexpr double kLongMinStartGap = 10.0;  // starts at least this far from the station, metres
constexpr std::array<double, 3> kLongDurations = {420.0, 1500.0, 3000.0};
constexpr std::array<double, 3> kLongUsedAtStart = {0.0, 300.0, 600.0};
const char kTypeLetters[] = {'P', 'I', 'S'};

model::Vec3 long_site_point(util::Rng& rng, double z_hi) {
  return {std::round(rng.uniform(-100.0, 100.0)), std::round(rng.uniform(-150.0, 150.0)),
          std::round(rng.uniform(0.0, z_hi))};
}

/// Capability tag of a set of types (bit t = type t): "fits:" and the letters, e.g. "fits:PS".
std::string fits_tag(unsigned set) {
  char tag[] = "fits:...";
  std::size_t n = 5;
  for (int t = 0; t < 3; ++t)
    if (set & (1u << t)) tag[n++] = kTypeLetters[t];
  return std::string(tag, n);
}

/// UAVs of uniformly drawn types; returns the number of UAVs of each type.
std::array<int, 3> add_long_uavs(const GeneratorOptions& options, util::Rng& rng,
                                 model::Scenario& s) {
  std::array<int, 3> per_type{};
  const model::Station& station = s.world.stations.front();
  for (int i = 0; i < options.uavs; ++i) {
    model::Uav uav;
    uav.id = numbered("U", i + 1);
    const int type = static_cast<int>(rng.integer(0, 2));
    ++per_type[static_cast<std::size_t>(type)];
    uav.type = kTypes[type];
    uav.capabilities = {"inspect", "monitor"};
    for (unsigned set = 1; set < 8; ++set)
      if (set & (1u << type)) uav.capabilities.push_back(fits_tag(set));
    uav.speed = kLongSpeed;
    uav.home_station = station.id;
    model::Vec3 start = long_site_point(rng, 0.0);
    for (int tries = 0; tries < 16 && model::distance(start, station.position) < kLongMinStartGap;
         ++tries)
      start = long_site_point(rng, 0.0);
    if (model::distance(start, station.position) < kLongMinStartGap)
      start = station.position + model::Vec3(kLongMinStartGap, 0.0, 0.0);
    uav.start_position = start;
    uav.start_landed = true;  // on the ground away from the station (issue 12's generator)
    uav.battery.capacity = kLongCapacity;
    uav.battery.travel_rate = uav.battery.hover_rate = uav.battery.work_rate = 1.0;
    uav.battery.recharge_fixed_time = kLongRecharge;
    uav.battery.recharge_rate = 1e9;  // the recharge is its fixed time (the literature's model)
    uav.initial_charge =
        kLongCapacity - kLongUsedAtStart[static_cast<std::size_t>(rng.integer(0, 2))];
    s.uavs.push_back(std::move(uav));
  }
  return per_type;
}

/// A random non-empty set of types, each present with probability 1/2, with at least one UAV
/// (with no UAVs at all: just non-empty).
unsigned random_type_set(util::Rng& rng, const std::array<int, 3>& per_type) {
  const bool fleet = per_type[0] + per_type[1] + per_type[2] > 0;
  for (;;) {
    unsigned set = 0;
    int capable = 0;
    for (int t = 0; t < 3; ++t) {
      if (rng.chance(0.5)) {
        set |= 1u << t;
        capable += per_type[static_cast<std::size_t>(t)];
      }
    }
    if (capable > 0 || (!fleet && set != 0)) return set;
  }
}

model::Task long_task(const GeneratorOptions& options, util::Rng& rng,
                      const std::array<int, 3>& per_type, int number) {
  model::Task task;
  task.id = numbered("T", number);
  task.action_id = task.id;
  const unsigned set = random_type_set(rng, per_type);
  int capable = 0;
  for (int t = 0; t < 3; ++t)
    if (set & (1u << t)) capable += per_type[static_cast<std::size_t>(t)];
  task.capability = fits_tag(set);
  task.position = long_site_point(rng, 5.0);
  const int split_class = static_cast<int>(rng.integer(0, 2));
  task.split = split_class == 0   ? model::SplitPolicy::none
               : split_class == 1 ? model::SplitPolicy::relay
                                  : model::SplitPolicy::fragment;
  task.duration = task.split == model::SplitPolicy::none
                      ? kLongDurations[0]
                      : kLongDurations[static_cast<std::size_t>(rng.integer(0, 2))];
  const int crew_mode = static_cast<int>(rng.integer(0, 2));  // hard, soft, unspecified
  if (crew_mode == 2) {
    task.crew_size = 1;
    task.split = model::SplitPolicy::fragment;
  } else {
    const bool needs_spare =
        task.split == model::SplitPolicy::relay && task.duration > kLongCapacity;
    const int most = std::max(1, capable - (needs_spare ? 1 : 0));
    task.crew_size = static_cast<int>(rng.integer(1, most));
    task.hard_crew = crew_mode == 0;
  }
  task.kind =
      task.split == model::SplitPolicy::relay ? model::TaskKind::monitor : model::TaskKind::inspect;
  if (task.split == model::SplitPolicy::fragment) {
    task.fragment_overhead = options.fragment_overhead;
    task.min_fragment = options.min_fragment;
  }
  task.arrival_time =
      options.arrival_spread > 0.0 ? std::round(rng.uniform(0.0, options.arrival_spread)) : 0.0;
  return task;
}

model::Scenario generate_long(const GeneratorOptions& options) {
  util::Rng rng(options.seed);
  model::Scenario s;
  s.name = "long-u" + std::to_string(options.uavs) + "-t" + std::to_string(options.tasks) + "-s" +
           std::to_string(options.seed);
  s.world.stations.push_back(
      {"S1", {std::round(rng.uniform(-10.0, 10.0)), std::round(rng.uniform(-10.0, 10.0)), 0.0}});
  const std::array<int, 3> per_type = add_long_uavs(options, rng, s);
  double longest_flight = 0.0;
  for (int i = 0; i < options.tasks; ++i) {
    s.tasks.push_back(long_task(options, rng, per_type, i + 1));
    longest_flight = std::max(
        longest_flight,
        model::distance(s.world.stations.front().position, s.tasks.back().position) / kLongSpeed);
  }
  // The reserve lets any UAV reach any task from the station (and back) on what it keeps.
  const double reserve = std::ceil(longest_flight);
  for (auto& uav : s.uavs) uav.battery.reserve = reserve;
  return s;
}

}  // namespace

std::string_view to_string(ScenarioFamily family) {
  return family == ScenarioFamily::long_work ? "long" : "standard";
}

std::optional<ScenarioFamily> scenario_family_from_string(std::string_view name) {
  if (name == "standard") return ScenarioFamily::standard;
  if (name == "long") return ScenarioFamily::long_work;
  return std::nullopt;
}

model::Scenario generate_scenario(const GeneratorOptions& options) {
  return options.family == ScenarioFamily::long_work ? generate_long(options)
                                                     : generate_standard(options);
}

}  // namespace linecrew::planner
