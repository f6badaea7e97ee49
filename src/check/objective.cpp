// The objective function: one implementation for every planner, the CLI and the tests.
#include "linecrew/check/objective.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::check {

double weighted_total(const ObjectiveBreakdown& t, const model::ObjectiveWeights& w) {
  return w.makespan * t.makespan + w.weighted_completion * t.weighted_completion +
         w.travel_distance * t.travel_distance + w.type_cost * t.type_cost +
         w.interruption * t.interruption + w.deadline_excess * t.deadline_excess +
         w.unassigned * t.unassigned + w.crew_shortfall * t.crew_shortfall;
}

double fragment_type_cost(const model::Problem& problem, const model::Uav& uav,
                          const model::Task& task, double length) {
  return fragment_type_cost(problem.scenario.type_costs.cost(uav.type, task.kind), task, length);
}

double fragment_type_cost(double table_cost, const model::Task& task, double length) {
  if (task.duration <= 0.0) return 0.0;
  return table_cost * std::min(1.0, length / task.duration);
}

ObjectiveBreakdown evaluate(const model::Problem& problem, const model::Plan& plan,
                            const model::ObjectiveWeights& weights,
                            const battery::BatteryModel& battery) {
  const ProblemIndex index(problem);
  ObjectiveBreakdown terms;
  const double origin = problem.state.time;

  struct TaskSummary {
    double completion = 0.0;
    std::set<int> slots;
  };
  std::unordered_map<std::string, TaskSummary> planned;

  for (const auto& uav_plan : plan.uavs) {
    const model::Uav* uav = index.uav(uav_plan.uav);
    const model::UavState* state = index.state(uav_plan.uav);
    if (!uav || !state) continue;
    const UavTimeline timeline = derive_uav_timeline(index, *uav, *state, uav_plan.steps, battery);
    terms.travel_distance += timeline.distance;
    for (const auto& step : uav_plan.steps) {
      if (step.kind != model::StepKind::execute) continue;
      const model::Task* task = index.task(step.task);
      if (!task) continue;
      terms.makespan = std::max(terms.makespan, step.end - origin);
      terms.type_cost += fragment_type_cost(problem, *uav, *task, step.length);
      auto& summary = planned[task->id];
      summary.completion = std::max(summary.completion, step.end);
      summary.slots.insert(step.slot);
    }
    // J3: work in progress that this UAV does not simply continue.
    if (state->available && state->current_task && !index.finished(*state->current_task)) {
      const model::Task* current = index.task(*state->current_task);
      const bool continued = !uav_plan.steps.empty() &&
                             uav_plan.steps.front().kind == model::StepKind::execute &&
                             uav_plan.steps.front().task == *state->current_task &&
                             uav_plan.steps.front().slot == state->current_slot;
      if (current && !continued) terms.interruption += current->priority;
    }
  }
  // UAVs with work in progress but no plan entry at all are interrupted too.
  for (const auto& state : problem.state.uavs) {
    if (!state.available || !state.current_task || index.finished(*state.current_task)) continue;
    if (plan.find(state.uav)) continue;
    if (const model::Task* current = index.task(*state.current_task))
      terms.interruption += current->priority;
  }

  std::set<std::string> counted;
  for (const auto& task : problem.tasks) {
    if (!counted.insert(task.id).second || index.finished(task.id)) continue;
    const auto it = planned.find(task.id);
    if (it == planned.end()) {
      terms.unassigned += task.priority;
      continue;
    }
    const double completion = it->second.completion;
    terms.weighted_completion += task.priority * std::max(0.0, completion - task.arrival_time);
    if (task.deadline)
      terms.deadline_excess += task.priority * std::max(0.0, completion - *task.deadline);
    if (!task.hard_crew) {
      const int unfilled = std::max(0, task.crew_size - static_cast<int>(it->second.slots.size()));
      terms.crew_shortfall += task.priority * unfilled * (task.duration - index.done(task.id));
    }
  }
  terms.total = weighted_total(terms, weights);
  return terms;
}

ObjectiveBreakdown evaluate(const model::Problem& problem, const model::Plan& plan,
                            const battery::BatteryModel& battery) {
  return evaluate(problem, plan, problem.scenario.weights, battery);
}

}  // namespace linecrew::check
