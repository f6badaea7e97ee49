// Seeded random fault timelines.
#include "linecrew/sim/fault_generator.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "linecrew/util/rng.hpp"

namespace linecrew::sim {

namespace {

/// Updates of scenario actions (an inspection loses its last waypoint and changes its time per
/// waypoint; a monitor changes its duration) and workers walking off.
template <typename When>
void add_crew_changes(const model::Scenario& scenario, const FaultOptions& options, util::Rng& rng,
                      When& when, EventTimeline& timeline) {
  std::vector<const model::Action*> changeable;
  for (const auto& a : scenario.actions)
    if (!std::holds_alternative<model::DeliverRequest>(a.request)) changeable.push_back(&a);
  for (int k = 0; k < options.updates && !changeable.empty(); ++k) {
    model::Action action = *changeable[static_cast<std::size_t>(
        rng.integer(0, static_cast<std::int64_t>(changeable.size()) - 1))];
    if (auto* inspect = std::get_if<model::InspectRequest>(&action.request)) {
      if (inspect->waypoints.size() > 1) inspect->waypoints.pop_back();
      inspect->time_per_waypoint = std::round(rng.uniform(3.0, 8.0));
    } else if (auto* monitor = std::get_if<model::MonitorRequest>(&action.request)) {
      monitor->duration = std::max(1.0, std::round(monitor->duration * rng.uniform(0.5, 1.5)));
    }
    timeline.events.push_back({when(), UpdateAction{action}});
  }
  for (int k = 0; k < options.worker_moves && !scenario.world.workers.empty(); ++k) {
    const auto& worker = scenario.world.workers[static_cast<std::size_t>(
        rng.integer(0, static_cast<std::int64_t>(scenario.world.workers.size()) - 1))];
    // One draw per statement: a call's arguments are evaluated in an unspecified order (GCC
    // and clang differ); y before x is the order of the published outputs.
    const double dy = std::round(rng.uniform(-40, 40));
    const double dx = std::round(rng.uniform(-40, 40));
    const model::Vec3 to = worker.position + model::Vec3(dx, dy, 0.0);
    const double speed = std::round(rng.uniform(0.5, 1.5) * 10.0) / 10.0;
    timeline.events.push_back({when(), WorkerMove{worker.id, {to}, speed}});
  }
}

}  // namespace

EventTimeline generate_faults(const model::Scenario& scenario, const FaultOptions& options) {
  util::Rng rng(options.seed ^ 0x5eedfa017ULL);
  EventTimeline timeline;
  const std::size_t n = scenario.uavs.size();
  if (n == 0) return timeline;
  const double t0 = scenario.start_time + 1.0;
  const double t1 = scenario.start_time + std::max(2.0, options.horizon);
  auto when = [&] { return std::round(rng.uniform(t0, t1) * 10.0) / 10.0; };
  auto pick = [&] {
    return static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(n) - 1));
  };
  // UAVs given a drop-out or a failure, so effects never overlap.
  std::vector<bool> taken(n, false);
  auto free_uav = [&]() -> int {
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::size_t u = pick();
      if (!taken[u]) {
        taken[u] = true;
        return static_cast<int>(u);
      }
    }
    return -1;
  };

  for (int k = 0; k < options.battery_drops; ++k) {
    const model::Uav& uav = scenario.uavs[pick()];
    timeline.events.push_back(
        {when(), BatteryDrop{uav.id, std::round(rng.uniform(0.1, 0.4) * uav.battery.capacity)}});
  }
  for (int k = 0; k < options.drain_faults; ++k) {
    const model::Uav& uav = scenario.uavs[pick()];
    timeline.events.push_back(
        {when(), DrainFactor{uav.id, std::round(rng.uniform(1.2, 2.0) * 10.0) / 10.0}});
  }
  for (int k = 0; k < options.short_dropouts; ++k) {
    const int u = free_uav();
    if (u < 0) break;
    const double t = when();
    const double length = std::round(rng.uniform(0.5, options.short_limit) * 10.0) / 10.0;
    timeline.events.push_back(
        {t, CommDropout{scenario.uavs[static_cast<std::size_t>(u)].id, t + length}});
  }
  for (int k = 0; k < options.long_dropouts; ++k) {
    const int u = free_uav();
    if (u < 0) break;
    const double t = when();
    const double length =
        std::round(rng.uniform(options.long_limit, options.long_max) * 10.0) / 10.0;
    timeline.events.push_back(
        {t, CommDropout{scenario.uavs[static_cast<std::size_t>(u)].id, t + length}});
  }
  for (int k = 0; k < std::min<int>(options.uav_failures, static_cast<int>(n) - 1); ++k) {
    const int u = free_uav();
    if (u < 0) break;
    timeline.events.push_back({when(), UavFailure{scenario.uavs[static_cast<std::size_t>(u)].id}});
  }
  for (int k = 0; k < options.task_failures; ++k) {
    timeline.events.push_back(
        {when(), TaskFailure{scenario.uavs[pick()].id, "", "injected controller failure"}});
  }
  // New inspect actions near existing stations.
  for (int k = 0; k < options.new_actions; ++k) {
    model::Action action;
    action.id = "EV" + std::to_string(k);
    action.priority = std::round(rng.uniform(1.0, 3.0));
    model::InspectRequest request;
    const model::Vec3 base =
        scenario.world.stations.empty()
            ? model::Vec3::Zero()
            : scenario.world.stations[pick() % scenario.world.stations.size()].position;
    const int points = static_cast<int>(rng.integer(1, 3));
    for (int p = 0; p < points; ++p) {
      const double dz = std::round(rng.uniform(5, 20));  // z, y, x: see the walk above
      const double dy = std::round(rng.uniform(-60, 60));
      const double dx = std::round(rng.uniform(-60, 60));
      request.waypoints.push_back(base + model::Vec3(dx, dy, dz));
    }
    request.time_per_waypoint = 5.0;
    action.request = request;
    const double t = when();
    action.arrival_time = t;
    timeline.events.push_back({t, NewAction{action}});
  }
  for (int k = 0; k < options.cancellations && !scenario.actions.empty(); ++k) {
    const auto& action = scenario.actions[static_cast<std::size_t>(
        rng.integer(0, static_cast<std::int64_t>(scenario.actions.size()) - 1))];
    timeline.events.push_back({when(), CancelAction{action.id}});
  }
  add_crew_changes(scenario, options, rng, when, timeline);
  for (int k = 0; k < options.failures_in_dropout; ++k) {
    const int u = free_uav();
    if (u < 0 || static_cast<int>(n) < 2) break;
    const std::string& id = scenario.uavs[static_cast<std::size_t>(u)].id;
    const double t = when();
    const double length =
        std::round(rng.uniform(options.long_limit, options.long_max) * 10.0) / 10.0;
    timeline.events.push_back({t, CommDropout{id, t + length}});
    timeline.events.push_back(
        {std::round((t + rng.uniform(0.2, 0.8) * length) * 10.0) / 10.0, UavFailure{id}});
  }
  timeline.sort();
  return timeline;
}

}  // namespace linecrew::sim
