// Scenario defaults: objective weights and the paper's J1 type table.
#include "linecrew/model/scenario.hpp"

namespace linecrew::model {

ObjectiveWeights ObjectiveWeights::makespan_only() {
  ObjectiveWeights w;
  w.makespan = 1.0;
  w.weighted_completion = 0.0;
  w.travel_distance = 0.0;
  w.type_cost = 0.0;
  w.interruption = 0.0;
  w.deadline_excess = 0.0;
  w.crew_shortfall = 0.0;
  return w;  // `unassigned` stays: leaving work out must never pay
}

double TypeCostTable::cost(const std::string& type, TaskKind kind) const {
  const auto by_type = costs.find(type);
  if (by_type == costs.end()) return default_cost;
  const auto by_kind = by_type->second.find(kind);
  return by_kind == by_type->second.end() ? default_cost : by_kind->second;
}

TypeCostTable TypeCostTable::paper_defaults() {
  TypeCostTable table;
  // 0 = the type's purpose; 1 = it can, but it is the wrong tool for the job.
  table.costs["PhysicalACW"] = {
      {TaskKind::deliver, 0.0}, {TaskKind::inspect, 1.0}, {TaskKind::monitor, 1.0}};
  table.costs["InspectionACW"] = {
      {TaskKind::inspect, 0.0}, {TaskKind::monitor, 0.5}, {TaskKind::deliver, 1.0}};
  table.costs["SafetyACW"] = {
      {TaskKind::monitor, 0.0}, {TaskKind::inspect, 0.5}, {TaskKind::deliver, 1.0}};
  table.default_cost = 0.0;
  return table;
}

}  // namespace linecrew::model
