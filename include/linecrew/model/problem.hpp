#pragma once
/// \file A planning problem: a scenario, the tasks to plan and the fleet state to plan from.

#include <string>
#include <unordered_map>
#include <vector>

#include "linecrew/model/fleet_state.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/model/task.hpp"

namespace linecrew::model {

/// What every planner, the validator and the objective take. `tasks` are the open tasks
/// (finished ones may stay listed; `state.progress` says what is done).
struct Problem {
  Scenario scenario;
  std::vector<Task> tasks;
  FleetState state;
  bool operator==(const Problem&) const = default;

  const Task* find_task(const std::string& id) const;
};

/// The fleet state at the scenario's start: UAVs at their start positions, initial charge and
/// tool, landed when they start on their home station.
FleetState initial_state(const Scenario& scenario);

/// Lower every action of the scenario and append its bare tasks.
std::vector<Task> lower_tasks(const Scenario& scenario);

/// A problem at the scenario's start: lowered tasks and the initial state.
Problem make_problem(const Scenario& scenario);

}  // namespace linecrew::model
