// The greedy planner's gap to the exact optimum: mean and 90th percentile over generated
// instances per size. Prints "greedy unavailable" when no greedy planner is registered.
// Usage: exact_gap_report [instances_per_size=100] [time_limit_s=10] [instances_4x8=same]
// Only instances the exact planner proves (optimal / infeasible) enter the statistics.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"

int main(int argc, char** argv) {
  using namespace linecrew;
  const int count = argc > 1 ? std::atoi(argv[1]) : 100;
  const double limit = argc > 2 ? std::atof(argv[2]) : 10.0;
  const int count_4x8 = argc > 3 ? std::atoi(argv[3]) : count;
  auto greedy = planner::make_planner("greedy");
  if (!greedy) {
    std::printf("greedy unavailable\n");
    return 0;
  }
  std::printf(
      "| size | instances proven | mean gap | p90 gap | max gap | greedy invalid | greedy leaves "
      "out more | same coverage: n, mean gap, p90 gap |\n|---|---|---|---|---|---|---|---|\n");
  for (auto [uavs, tasks] : {std::pair{2, 4}, std::pair{3, 6}, std::pair{4, 8}}) {
    std::vector<double> gaps;
    std::vector<double> same;  // instances where greedy leaves out no more tasks than exact
    int invalid = 0;
    int coverage = 0;
    const int n = uavs == 4 ? count_4x8 : count;
    for (int i = 0; i < n; ++i) {
      const auto problem = model::make_problem(planner::generate_scenario(
          {.uavs = uavs, .tasks = tasks, .seed = static_cast<std::uint64_t>(i + 1)}));
      planner::PlannerOptions options;
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
      options.time_limit_seconds = limit;
      const auto g = greedy->plan(problem, options);
      if (!check::is_feasible(problem, g.plan)) {
        ++invalid;
        continue;
      }
      const double greedy_value = check::evaluate(problem, g.plan).total;
      planner::ExactOptions exact_options;
      exact_options.incumbent = g.plan;
      planner::ExactPlanner exact(exact_options);
      const auto e = exact.plan(problem, options);
      if (e.stats.status != planner::PlanStatus::optimal &&
          e.stats.status != planner::PlanStatus::infeasible)
        continue;
      const double gap =
          (greedy_value - e.stats.objective) / std::max(1e-9, std::abs(e.stats.objective));
      gaps.push_back(gap);
      if (g.plan.unassignable.size() > e.plan.unassignable.size()) {
        ++coverage;
      } else {
        same.push_back(gap);
      }
    }
    auto mean_of = [](const std::vector<double>& v) {
      double m = 0.0;
      for (double x : v) m += x;
      return v.empty() ? 0.0 : m / static_cast<double>(v.size());
    };
    auto p90_of = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0
                       : v[static_cast<std::size_t>(0.9 * static_cast<double>(v.size() - 1) + 0.5)];
    };
    std::sort(gaps.begin(), gaps.end());
    const double mean = mean_of(gaps);
    const double p90 = p90_of(gaps);
    std::printf("| %dx%d | %zu / %d | %.2f%% | %.2f%% | %.2f%% | %d | %d | %zu, %.2f%%, %.2f%% |\n",
                uavs, tasks, gaps.size(), n, 100 * mean, 100 * p90,
                gaps.empty() ? 0.0 : 100 * gaps.back(), invalid, coverage, same.size(),
                100 * mean_of(same), 100 * p90_of(same));
    std::fflush(stdout);
  }
  return 0;
}
