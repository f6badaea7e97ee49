// Action → task lowering (design note, "Actions and how they become tasks").
#include "linecrew/model/lowering.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "linecrew/model/problem.hpp"

namespace linecrew::model {
namespace {

Task base_task(const Action& action, std::string id, TaskKind kind) {
  Task task;
  task.id = std::move(id);
  task.action_id = action.id;
  task.kind = kind;
  task.capability = std::string(to_string(kind));
  task.priority = action.priority;
  task.arrival_time = action.arrival_time;
  task.deadline = action.deadline;
  return task;
}

const Worker& require_worker(const World& world, const std::string& worker, const Action& action) {
  const Worker* found = world.find_worker(worker);
  if (!found)
    throw std::invalid_argument("action " + action.id + " names unknown worker " + worker);
  return *found;
}

}  // namespace

std::vector<Task> lower(const Action& action, const World& world) {
  std::vector<Task> tasks;
  if (const auto* inspect = std::get_if<InspectRequest>(&action.request)) {
    tasks.reserve(inspect->waypoints.size());
    for (std::size_t i = 0; i < inspect->waypoints.size(); ++i) {
      Task task = base_task(action, action.id + "/wp" + std::to_string(i), TaskKind::inspect);
      task.position = inspect->waypoints[i];
      task.duration = inspect->time_per_waypoint;
      task.waypoint_index = static_cast<int>(i);
      tasks.push_back(std::move(task));
    }
  } else if (const auto* monitor = std::get_if<MonitorRequest>(&action.request)) {
    const Worker& worker = require_worker(world, monitor->worker, action);
    Task task = base_task(action, action.id + "/monitor", TaskKind::monitor);
    task.position = worker.position;
    task.worker = worker.id;
    task.duration = monitor->duration;
    task.crew_size = monitor->crew_size;
    task.hard_crew = true;
    task.split = SplitPolicy::relay;
    // Viewpoints evenly spaced on a circle around the worker, starting due east.
    for (int k = 0; k < monitor->crew_size; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / monitor->crew_size;
      task.viewpoints.push_back(worker.position + Vec3(monitor->standoff * std::cos(angle),
                                                       monitor->standoff * std::sin(angle),
                                                       monitor->height));
    }
    tasks.push_back(std::move(task));
  } else if (const auto* deliver = std::get_if<DeliverRequest>(&action.request)) {
    const Worker& worker = require_worker(world, deliver->worker, action);
    Task task = base_task(action, action.id + "/deliver", TaskKind::deliver);
    task.position = worker.position;
    task.worker = worker.id;
    task.duration = deliver->handover_time;
    task.tool = deliver->tool;
    tasks.push_back(std::move(task));
  }
  return tasks;
}

std::vector<Task> lower_tasks(const Scenario& scenario) {
  std::vector<Task> tasks;
  for (const auto& action : scenario.actions) {
    auto lowered = lower(action, scenario.world);
    tasks.insert(tasks.end(), std::make_move_iterator(lowered.begin()),
                 std::make_move_iterator(lowered.end()));
  }
  tasks.insert(tasks.end(), scenario.tasks.begin(), scenario.tasks.end());
  return tasks;
}

FleetState initial_state(const Scenario& scenario) {
  FleetState state;
  state.time = scenario.start_time;
  for (const auto& uav : scenario.uavs) {
    UavState s;
    s.uav = uav.id;
    s.position = uav.start_position;
    s.charge = uav.start_charge();
    s.tool = uav.tool;
    s.ready_time = scenario.start_time;
    const Station* home = scenario.world.find_station(uav.home_station);
    s.landed =
        uav.start_landed.value_or(home && distance(home->position, uav.start_position) < 1e-9);
    state.uavs.push_back(std::move(s));
  }
  return state;
}

Problem make_problem(const Scenario& scenario) {
  Problem problem;
  problem.tasks = lower_tasks(scenario);
  problem.state = initial_state(scenario);
  problem.scenario = scenario;
  return problem;
}

}  // namespace linecrew::model
