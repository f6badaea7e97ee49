// The execution allowance above every reserve (docs/planner.md, "Execution allowance").
#include "linecrew/planner/execution_allowance.hpp"

#include <algorithm>

namespace linecrew::planner {

double execution_allowance(const model::Uav& uav, const PlannerOptions& options) {
  if (!(options.control_period > 0.0)) return 0.0;
  // Through the battery model, so a model other than constant rates is held to its own figures.
  const auto& battery = options.battery_model();
  const double t = options.control_period;
  return std::max(
      {battery.travel_energy(uav, t), battery.hover_energy(uav, t), battery.work_energy(uav, t)});
}

model::Problem with_execution_allowance(model::Problem problem, const PlannerOptions& options) {
  for (auto& uav : problem.scenario.uavs)
    uav.battery.reserve =
        std::min(uav.battery.capacity, uav.battery.reserve + execution_allowance(uav, options));
  return problem;
}

}  // namespace linecrew::planner
