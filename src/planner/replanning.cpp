// Replanning from the actual fleet state, and the incremental repair path.
#include "linecrew/planner/replanning.hpp"

#include <algorithm>
#include <set>

#include "deadline.hpp"
#include "greedy/engine.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/execution_allowance.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

/// How much later than the plan in force a repaired plan may end (repair_keeps_pace): a share
/// of the time the plan in force had left, and a few minutes. Past that, a full replan (free to
/// move what the repair keeps) is preferred: blocks kept behind a late one can push a long
/// mission back by hours.
constexpr double kRepairLaterShare = 0.10;
constexpr double kRepairLaterSeconds = 300.0;

/// When the last step of `plan` ends (`now` when it has none).
double plan_end(const model::Plan& plan, double now) {
  double end = now;
  for (const auto& u : plan.uavs)
    if (!u.steps.empty()) end = std::max(end, u.steps.back().end);
  return end;
}

/// Whether `repaired` ends no later than the allowance after `previous` does.
bool repair_keeps_pace(const model::Plan& repaired, const model::Plan& previous, double now) {
  const double before = plan_end(previous, now);
  return plan_end(repaired, now) <=
         before + kRepairLaterShare * (before - now) + kRepairLaterSeconds;
}

}  // namespace

PlanResult replan(const model::Problem& problem_at_now, const PlannerOptions& options) {
  GreedyPlanner planner;
  return planner.plan(problem_at_now, options);
}

PlanResult repair(const model::Problem& new_problem, const model::Plan& previous_plan,
                  const RepairEvent& event, const PlannerOptions& options) {
  if (options.control_period > 0.0) {
    // Repaired (or replanned) with the execution allowance above every reserve, once.
    PlannerOptions rest = options;
    rest.control_period = 0.0;
    return repair(with_execution_allowance(new_problem, options), previous_plan, event, rest);
  }
  PlannerOptions opts = options;
  opts.plan_version = std::max(options.plan_version, previous_plan.version + 1);
  const Deadline deadline(opts);  // repair and any full replan share one time limit

  // What the event invalidates: every piece of a task the lost UAV had a share in (its
  // partners' pieces of a crew or relay block cannot stand alone).
  std::set<std::string> drop;
  if (const auto* lost = std::get_if<UavLost>(&event)) {
    if (const model::UavPlan* p = previous_plan.find(lost->uav)) {
      for (const auto& s : p->steps) {
        if (s.kind == model::StepKind::execute) drop.insert(s.task);
      }
    }
  }
  std::set<std::string> known_unassignable;
  for (const auto& u : previous_plan.unassignable) known_unassignable.insert(u.task);

  greedy::Engine engine(new_problem, opts);
  engine.deadline = deadline;
  bool ok = engine.load(previous_plan, drop);
  if (ok) {
    engine.plan_queue();
    model::Plan plan = engine.build_plan();
    // Repair fails when it leaves out a task the previous plan had placed (a full replan
    // might place it) -- unless the time limit stopped it: no time is left for a replan.
    if (!engine.stopped_for_time()) {
      for (const auto& u : plan.unassignable) ok = ok && known_unassignable.count(u.task) > 0;
    }
    // ... and when it ends much later than the plan in force.
    const double now = new_problem.state.time;
    ok = ok && repair_keeps_pace(plan, previous_plan, now);
    if (ok && check::is_feasible(new_problem, plan, opts.battery_model())) {
      PlanResult result;
      result.plan = std::move(plan);
      result.stats.status =
          engine.stopped_for_time() ? PlanStatus::feasible_time_limit : PlanStatus::heuristic;
      result.stats.nodes = engine.nodes;
      result.stats.repaired = true;
      const auto weights = opts.weights.value_or(new_problem.scenario.weights);
      result.stats.objective =
          check::evaluate(new_problem, result.plan, weights, opts.battery_model()).total;
      result.stats.elapsed_seconds = deadline.elapsed();
      return result;
    }
  }
  // The full replan gets what is left of the limit (a positive sliver once it is spent, since
  // a limit <= 0 would mean none: the replan then lists every open task as time_limit).
  if (deadline.limited()) opts.time_limit_seconds = std::max(deadline.remaining(), 1e-9);
  PlanResult result = replan(new_problem, opts);
  result.stats.repaired = false;
  result.stats.elapsed_seconds = deadline.elapsed();
  return result;
}

}  // namespace linecrew::planner
