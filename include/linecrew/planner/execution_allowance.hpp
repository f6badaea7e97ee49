#pragma once
/// \file The execution allowance: the energy plans keep above every reserve so that an executor
/// on a discrete control tick, which spends up to one tick more than planned, still never goes
/// below the reserve (docs/planner.md, "Execution allowance").

#include "linecrew/model/problem.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

/// Energy a plan keeps above `uav`'s reserve for an executor on `options.control_period`: one
/// period at the UAV's highest rate (travel, hover or work). 0 without a control period.
double execution_allowance(const model::Uav& uav, const PlannerOptions& options);

/// `problem` as the planners plan it: every UAV's reserve raised by its execution allowance.
/// Each planner entry point calls it once and plans on with `control_period` 0; the validator
/// checks the plan against the true reserve.
model::Problem with_execution_allowance(model::Problem problem, const PlannerOptions& options);

}  // namespace linecrew::planner
