#pragma once
/// \file Replanning from the fleet's actual state, and incremental repair for common events.

#include <string>
#include <variant>
#include <vector>

#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

/// New tasks arrived (ids of tasks in the new problem, e.g. the lowering of one new action).
struct NewAction {
  std::vector<std::string> tasks;
};

/// A UAV was lost (its state in the new problem should be `available = false`).
struct UavLost {
  std::string uav;
};

/// The events the repair path handles; anything else calls replan().
using RepairEvent = std::variant<NewAction, UavLost>;

/// Full replan from `problem_at_now`: `state.time` is now, `state.uavs` the actual fleet (work in
/// progress is continued first where feasible), `tasks` the open tasks. The plan is stamped
/// with `options.plan_version`.
PlanResult replan(const model::Problem& problem_at_now, const PlannerOptions& options);

/// Incremental repair: keeps `previous_plan` (steps ending after now, re-timed from the new
/// state), removes what the event invalidates, inserts the uncovered tasks. Falls back to
/// replan() when the kept part no longer fits or a task cannot be inserted; `stats.repaired`
/// tells which happened. Version: max(options.plan_version, previous_plan.version + 1).
PlanResult repair(const model::Problem& new_problem, const model::Plan& previous_plan,
                  const RepairEvent& event, const PlannerOptions& options);

}  // namespace linecrew::planner
