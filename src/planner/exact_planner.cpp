// The exact planner's public face: seeding with the greedy plan within the time limit, and the
// progress line. The search itself lives in src/planner/exact/ (docs/exact.md).
#include "linecrew/planner/exact_planner.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "deadline.hpp"
#include "exact/search.hpp"
#include "linecrew/planner/execution_allowance.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {

double relative_gap(double incumbent, double lower_bound) {
  if (!std::isfinite(incumbent)) return std::numeric_limits<double>::infinity();
  if (lower_bound >= incumbent) return 0.0;
  return (incumbent - lower_bound) / std::max(std::abs(incumbent), 1e-9);
}

std::string format_progress(const Progress& p) {
  char buffer[160];
  const double gap = relative_gap(p.incumbent, p.lower_bound);
  if (std::isfinite(p.incumbent)) {
    std::snprintf(buffer, sizeof buffer,
                  "nodes %llu  incumbent %.4g  bound %.4g  gap %.2f%%  %.1f s",
                  static_cast<unsigned long long>(p.nodes), p.incumbent, p.lower_bound, 100.0 * gap,
                  p.elapsed_seconds);
  } else {
    std::snprintf(buffer, sizeof buffer, "nodes %llu  incumbent none  bound %.4g  %.1f s",
                  static_cast<unsigned long long>(p.nodes), p.lower_bound, p.elapsed_seconds);
  }
  return buffer;
}

PlanResult ExactPlanner::plan(const model::Problem& problem, const PlannerOptions& options) {
  if (options.control_period > 0.0) {
    // The search, its bounds and its seed are all over plans keeping the execution allowance.
    PlannerOptions rest = options;
    rest.control_period = 0.0;
    return plan(with_execution_allowance(problem, options), rest);
  }
  stats_ = {};
  // The time limit bounds the whole run, the greedy seed included.
  const Deadline deadline(options);
  if (!options_.incumbent && options_.seed_with_greedy) {
    // The greedy plan is the first incumbent: the search then only has to beat it. It gets a
    // quarter of the time limit (its construction is fast on the sizes this planner takes).
    ExactOptions seeded = options_;
    PlannerOptions greedy_options = options;
    greedy_options.progress = nullptr;
    if (deadline.limited()) greedy_options.time_limit_seconds = 0.25 * deadline.limit();
    seeded.incumbent = GreedyPlanner().plan(problem, greedy_options).plan;
    seeded.trust_incumbent_proofs = true;  // one source of truth for what no plan can hold
    exact::Search search(problem, options, seeded, stats_, deadline);
    return search.run();
  }
  exact::Search search(problem, options, options_, stats_, deadline);
  return search.run();
}

}  // namespace linecrew::planner
