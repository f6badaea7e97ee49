#pragma once
/// \file A scenario: world, fleet, requested actions, objective weights and settings.

#include <map>
#include <string>
#include <vector>

#include "linecrew/model/action.hpp"
#include "linecrew/model/task.hpp"
#include "linecrew/model/uav.hpp"
#include "linecrew/model/world.hpp"

namespace linecrew::model {

/// Weights of the objective's terms (see check/objective.hpp and docs/model.md for units).
struct ObjectiveWeights {
  double makespan = 1.0;  ///< per second of the time the last task ends (from plan start)
  double weighted_completion = 0.1;  ///< per priority-second of (completion - arrival)
  double travel_distance = 0.01;     ///< per metre flown
  double type_cost = 10.0;       ///< per unit of J1 table cost (table value × share of the task)
  double interruption = 50.0;    ///< per priority unit of work in progress displaced (J3)
  double deadline_excess = 1.0;  ///< per priority-second past a soft deadline
  double unassigned = 10000.0;   ///< per priority unit of a task left out
  double crew_shortfall = 1.0;   ///< per priority-second of an unfilled slot of a soft-crew task
  bool operator==(const ObjectiveWeights&) const = default;

  /// Makespan only (plus the unassigned penalty so leaving work out never pays).
  static ObjectiveWeights makespan_only();
};

/// The J1 table: cost of UAV type × task kind, in [0, 1] by convention (0 = ideal).
/// Types or kinds absent from the table cost `default_cost`.
struct TypeCostTable {
  std::map<std::string, std::map<TaskKind, double>> costs;
  double default_cost = 0.0;
  bool operator==(const TypeCostTable&) const = default;

  double cost(const std::string& type, TaskKind kind) const;
  /// The paper's three types: PhysicalACW delivers, InspectionACW prefers inspection,
  /// SafetyACW prefers monitoring.
  static TypeCostTable paper_defaults();
};

/// A whole planning scenario as loaded from JSON.
struct Scenario {
  std::string name;
  double start_time = 0.0;  ///< mission clock at the start, seconds
  World world;
  std::vector<Uav> uavs;
  std::vector<Action> actions;
  std::vector<Task>
      tasks;  ///< bare tasks (besides those lowered from actions), e.g. fragment-policy work
  ObjectiveWeights weights;
  TypeCostTable type_costs = TypeCostTable::paper_defaults();
  double tool_handling_time = 5.0;  ///< seconds to pick or drop a tool at a depot (hovering)
  bool operator==(const Scenario&) const = default;

  const Uav* find_uav(const std::string& id) const;
  const Action* find_action(const std::string& id) const;
};

}  // namespace linecrew::model
