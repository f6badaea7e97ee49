// GreedyPlanner: construction, optional improvement, and the final check through the shared
// validator and objective (never re-derived here). Small problems get a few extra passes with
// other deterministic queue orders, then passes that each take one task away from one UAV the
// best plan gave it to; the best valid plan is kept (docs/planner.md).
#include "linecrew/planner/greedy_planner.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "deadline.hpp"
#include "greedy/engine.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/execution_allowance.hpp"
#include "linecrew/util/rng.hpp"

namespace linecrew::planner {
namespace {

/// Extra passes run only up to this many open tasks; larger problems take the single pass.
constexpr std::size_t kMultiPassMaxTasks = 24;
/// Seeded perturbations of the queue order tried after the structured orders.
constexpr int kPerturbations = 8;
/// Up to this many open tasks every queue order is tried instead (3! = 6 passes at most).
constexpr std::size_t kAllOrdersMaxTasks = 3;
constexpr std::uint64_t kPassSeed = 0x6c696e6563726577ULL;  // "linecrew"
/// Passes that forbid (task, UAV) pairs of the best plan: at most this many, and only up to
/// kExclusionMaxTasks open tasks (each is a whole construction and improvement).
constexpr std::size_t kExclusionPasses = 12;
constexpr std::size_t kExclusionMaxTasks = 8;

/// Larger problems get one more pass, with the tasks left out for want of a construction
/// queued first, up to this many open tasks (the pass is a whole construction and improvement).
constexpr std::size_t kLeftOutFirstMaxTasks = 2000;

using TaskUav = std::pair<std::string, std::string>;

/// What a pass changes in the construction: (task, UAV) pairs treated as incapable, and
/// whether fragment work begins with the charge each UAV has (greedy::Engine).
struct PassRules {
  std::set<TaskUav> excluded;
  bool leftover_first = false;
};

/// One construction (+ improvement) run, checked by the shared validator and objective.
struct Pass {
  model::Plan plan;
  double objective = 0.0;
  std::vector<check::Violation> violations;
  std::vector<int> queue;         // the queue order used (open task indices)
  std::vector<int> left_out;      // open tasks the pass did not cover
  std::vector<int> blocks;        // open tasks that need a block (crew or relay)
  bool stopped_for_time = false;  // the deadline cut construction short
};

Pass run_pass(const model::Problem& problem, const PlannerOptions& options,
              const Deadline& deadline, const model::ObjectiveWeights& weights,
              const battery::BatteryModel& battery, const std::set<std::string>& banned,
              const std::vector<int>* order, const PassRules& rules, PlannerStats& stats) {
  greedy::Engine engine(problem, options);
  engine.banned = banned;
  engine.exclude(rules.excluded);
  engine.leftover_first = rules.leftover_first;
  engine.deadline = deadline;
  if (order) engine.set_queue(*order);
  engine.seed_state();
  engine.plan_queue();
  Pass pass;
  pass.plan = engine.build_plan();
  pass.objective = check::evaluate(problem, pass.plan, weights, battery).total;
  bool checked = false;
  pass.stopped_for_time = engine.stopped_for_time();
  if (options.improve && options.improvement_iterations > 0 && !pass.stopped_for_time) {
    engine.improve();
    model::Plan improved = engine.build_plan();
    const double value = check::evaluate(problem, improved, weights, battery).total;
    // Keep the improved plan only if the shared objective and the validator agree.
    if (value < pass.objective) {
      pass.violations = check::validate(problem, improved, battery);
      checked = true;
      if (pass.violations.empty()) {
        pass.plan = std::move(improved);
        pass.objective = value;
      } else {
        checked = false;
      }
    }
  }
  stats.nodes += engine.nodes;
  stats.improvement_moves += engine.moves;
  if (!checked) pass.violations = check::validate(problem, pass.plan, battery);
  pass.queue = engine.queue();
  for (const int t : pass.queue) {
    if (!engine.covered(t)) pass.left_out.push_back(t);
    if (engine.block_task(t)) pass.blocks.push_back(t);
  }
  return pass;
}

/// `first` (in its order) moved to the front of `base`, the rest keeping their order.
std::vector<int> front(const std::vector<int>& base, const std::vector<int>& first) {
  std::vector<int> order = first;
  for (const int t : base)
    if (std::find(first.begin(), first.end(), t) == first.end()) order.push_back(t);
  return order;
}

/// The extra queue orders for a small problem, deterministic and without repeats.
std::vector<std::vector<int>> alternative_orders(const Pass& base) {
  std::vector<std::vector<int>> orders;
  std::set<std::vector<int>> seen{base.queue};
  const auto add = [&](std::vector<int> order) {
    if (seen.insert(order).second) orders.push_back(std::move(order));
  };
  if (!base.left_out.empty()) add(front(base.queue, base.left_out));
  if (!base.blocks.empty()) {
    add(front(base.queue, base.blocks));
    if (!base.left_out.empty()) {
      // Left-out tasks first, crew/relay tasks next.
      add(front(front(base.queue, base.blocks), base.left_out));
    }
  }
  add(std::vector<int>(base.queue.rbegin(), base.queue.rend()));
  if (base.queue.size() <= kAllOrdersMaxTasks) {
    std::vector<int> order = base.queue;
    std::sort(order.begin(), order.end());
    do {
      add(order);
    } while (std::next_permutation(order.begin(), order.end()));
    return orders;
  }
  util::Rng rng(kPassSeed);
  const auto n = static_cast<std::int64_t>(base.queue.size());
  for (int k = 0; k < kPerturbations && n > 1; ++k) {
    std::vector<int> order = base.queue;
    if (k % 2 == 0) {
      // A few random transpositions of the priority order.
      const std::int64_t swaps = 1 + n / 4;
      for (std::int64_t s = 0; s < swaps; ++s) {
        const auto i = static_cast<std::size_t>(rng.integer(0, n - 1));
        const auto j = static_cast<std::size_t>(rng.integer(0, n - 1));
        std::swap(order[i], order[j]);
      }
    } else {
      // A full shuffle (Fisher-Yates).
      for (std::int64_t i = n - 1; i > 0; --i)
        std::swap(order[static_cast<std::size_t>(i)],
                  order[static_cast<std::size_t>(rng.integer(0, i))]);
    }
    add(std::move(order));
  }
  return orders;
}

/// The (task, UAV) pairs of `plan` to take away, one per pass: the UAVs that finish last first
/// (they set the makespan and carry the most delay), each UAV's tasks in route order.
std::vector<TaskUav> exclusions(const model::Plan& plan) {
  std::vector<const model::UavPlan*> routes;
  for (const auto& route : plan.uavs)
    if (!route.steps.empty()) routes.push_back(&route);
  std::stable_sort(routes.begin(), routes.end(), [](const auto* a, const auto* b) {
    return a->steps.back().end > b->steps.back().end;
  });
  std::vector<TaskUav> pairs;
  std::set<TaskUav> seen;
  for (const auto* route : routes) {
    for (const auto& step : route->steps) {
      if (step.kind != model::StepKind::execute) continue;
      if (seen.insert({step.task, route->uav}).second) pairs.emplace_back(step.task, route->uav);
    }
  }
  if (pairs.size() > kExclusionPasses) pairs.resize(kExclusionPasses);
  return pairs;
}

/// Whether `other` replaces `best`: valid, complete, and a lower objective (ties keep `best`).
bool better(const Pass& other, const Pass& best) {
  // A pass the deadline cut short never replaces a complete one.
  if (!other.violations.empty() || other.stopped_for_time) return false;
  return !best.violations.empty() || other.objective < best.objective;
}

/// Whether every task `plan` leaves out is also left out by `reference`.
bool leaves_out_no_other(const model::Plan& plan, const model::Plan& reference) {
  std::set<std::string> before;
  for (const auto& u : reference.unassignable) before.insert(u.task);
  return std::all_of(plan.unassignable.begin(), plan.unassignable.end(),
                     [&](const model::Unassignable& u) { return before.count(u.task) > 0; });
}

/// The open tasks `pass` left out with reason `other`: no construction placed them, and no
/// bound of the model rules them out (those proven out of reach stay out in any order).
std::vector<int> left_out_unproven(const model::Problem& problem, const Pass& pass) {
  std::set<std::string> unproven;
  for (const auto& u : pass.plan.unassignable)
    if (u.reason == model::UnassignableReason::other) unproven.insert(u.task);
  std::vector<int> tasks;
  for (const int t : pass.left_out)
    if (unproven.count(problem.tasks[static_cast<std::size_t>(t)].id) > 0) tasks.push_back(t);
  return tasks;
}

/// The extra passes of a small problem: other queue orders, then one task taken away from one
/// UAV at a time. Each runs the whole construction and improvement; the best pass is kept.
void improve_small(const model::Problem& problem, const PlannerOptions& options,
                   const Deadline& deadline, const model::ObjectiveWeights& weights,
                   const battery::BatteryModel& battery, const std::set<std::string>& banned,
                   Pass& pass, PlannerStats& stats) {
  for (const auto& order : alternative_orders(pass)) {
    if (deadline.passed()) return;
    Pass other = run_pass(problem, options, deadline, weights, battery, banned, &order, {}, stats);
    if (better(other, pass)) pass = std::move(other);
  }
  // Fragment work begun with the charge each UAV has, on the best order so far: the exclusion
  // passes below keep this rule if it won.
  PassRules rules;
  const bool fragments = std::any_of(pass.queue.begin(), pass.queue.end(), [&](int t) {
    return problem.tasks[static_cast<std::size_t>(t)].split == model::SplitPolicy::fragment;
  });
  if (fragments && !deadline.passed()) {
    const PassRules leftover{{}, true};
    Pass other = run_pass(problem, options, deadline, weights, battery, banned, &pass.queue,
                          leftover, stats);
    if (better(other, pass)) {
      pass = std::move(other);
      rules = leftover;
    }
  }
  // A best-improvement descent over exclusion sets: each round tries every pair of the best
  // plan on top of the exclusions kept so far and keeps the best pass, if any beat it. At most
  // kExclusionPasses passes in all.
  if (pass.queue.size() > kExclusionMaxTasks) return;
  const std::vector<int> order = pass.queue;
  std::set<TaskUav>& kept = rules.excluded;
  std::size_t passes = 0;
  for (bool improved = true; improved;) {
    improved = false;
    const Pass round_start = pass;
    std::set<TaskUav> round_best;
    for (const TaskUav& pair : exclusions(round_start.plan)) {
      if (deadline.passed() || passes == kExclusionPasses) break;
      if (kept.count(pair) > 0) continue;
      PassRules trial = rules;
      trial.excluded.insert(pair);
      ++passes;
      Pass other =
          run_pass(problem, options, deadline, weights, battery, banned, &order, trial, stats);
      // A task the exclusions made impossible would be reported with a reason that is not true
      // of the problem: a pass counts only if it leaves out no task the round's plan placed.
      if (leaves_out_no_other(other.plan, round_start.plan) && better(other, pass)) {
        pass = std::move(other);
        round_best = std::move(trial.excluded);
        improved = true;
      }
    }
    if (improved) kept = std::move(round_best);
  }
}

}  // namespace

PlanResult GreedyPlanner::plan(const model::Problem& problem, const PlannerOptions& options) {
  if (options.control_period > 0.0) {
    // Planned with the execution allowance above every reserve, once.
    PlannerOptions rest = options;
    rest.control_period = 0.0;
    return plan(with_execution_allowance(problem, options), rest);
  }
  // One deadline for the whole run: construction, improvement, the safety net, extra passes.
  const Deadline deadline(options);
  const model::ObjectiveWeights weights = options.weights.value_or(problem.scenario.weights);
  const auto& battery = options.battery_model();
  PlanResult result;
  std::set<std::string> banned;
  Pass pass;
  // Safety net: should the validator ever reject a plan, the offending tasks are left out
  // (reported unassignable, reason other) and the plan is rebuilt. Bounded: a few rounds.
  for (int round = 0; round < 4; ++round) {
    pass =
        run_pass(problem, options, deadline, weights, battery, banned, nullptr, {}, result.stats);
    if (pass.violations.empty()) break;
    const std::size_t before = banned.size();
    for (const auto& v : pass.violations) {
      if (!v.task.empty()) banned.insert(v.task);
    }
    if (banned.size() == before) break;  // nothing left to remove: report as is
  }
  // Small problems: more passes with other queue orders (left-out tasks first, crew and relay
  // tasks first, reversed, seeded perturbations), then with one task taken from one UAV. The
  // lowest objective among the plans the validator accepts wins; ties keep the earlier one.
  if (pass.queue.size() > 1 && pass.queue.size() <= kMultiPassMaxTasks) {
    improve_small(problem, options, deadline, weights, battery, banned, pass, result.stats);
  } else if (pass.queue.size() <= kLeftOutFirstMaxTasks) {
    // Larger ones: the tasks no construction placed, queued first, meet emptier schedules
    // (a long relay that needs a rested spare, say). One pass, kept only if it is better.
    const std::vector<int> unproven = left_out_unproven(problem, pass);
    if (!unproven.empty() && !deadline.passed()) {
      const std::vector<int> order = front(pass.queue, unproven);
      Pass other =
          run_pass(problem, options, deadline, weights, battery, banned, &order, {}, result.stats);
      if (better(other, pass)) pass = std::move(other);
    }
  }
  result.plan = std::move(pass.plan);
  result.stats.objective = pass.objective;
  // A plan whose construction the limit cut short says so (its unassignable list names every
  // task not tried, reason time_limit).
  result.stats.status =
      pass.stopped_for_time ? PlanStatus::feasible_time_limit : PlanStatus::heuristic;
  result.stats.elapsed_seconds = deadline.elapsed();
  return result;
}

}  // namespace linecrew::planner
