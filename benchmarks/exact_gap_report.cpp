// The greedy planner's gap to the exact planner's result: mean and 90th percentile over
// generated instances per size. Prints "greedy unavailable" when no greedy planner is registered.
// Usage: exact_gap_report [instances_per_size=100] [time_limit_s=10] [instances_4x8=same]
//                         [family=standard|long] [objective=default|makespan] [worst=5]
// standard: sizes 2x4, 3x6, 4x8; long: 2x3, 3x3, 3x6. Only instances whose exact search
// completes within the limit (status optimal, optimal_in_space or infeasible) enter the
// statistics; "model-optimal" counts those whose objective meets the model's lower bound.
// The `worst` instances by gap are listed after the table (seed, greedy, exact, gap).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"

namespace {

using namespace linecrew;

struct Row {
  std::vector<double> gaps;
  std::vector<double> same;  // instances where greedy leaves out no more tasks than exact
  std::vector<std::pair<double, int>> by_seed;
  int proven = 0;
  int model_optimal = 0;
  int invalid = 0;
  int coverage = 0;
};

double mean_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

double p90_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0
                   : v[static_cast<std::size_t>(0.9 * static_cast<double>(v.size() - 1) + 0.5)];
}

bool complete(planner::PlanStatus s) {
  return s == planner::PlanStatus::optimal || s == planner::PlanStatus::optimal_in_space ||
         s == planner::PlanStatus::infeasible;
}

void measure(planner::Planner& greedy, const model::Problem& problem,
             const planner::PlannerOptions& options, int seed, Row& row) {
  const auto g = greedy.plan(problem, options);
  const auto weights = *options.weights;
  if (!check::is_feasible(problem, g.plan)) {
    ++row.invalid;
    return;
  }
  const double greedy_value = check::evaluate(problem, g.plan, weights).total;
  planner::ExactOptions exact_options;
  exact_options.incumbent = g.plan;
  planner::ExactPlanner exact(exact_options);
  const auto e = exact.plan(problem, options);
  if (!complete(e.stats.status)) return;
  ++row.proven;
  row.model_optimal += e.stats.status == planner::PlanStatus::optimal ? 1 : 0;
  const double gap =
      (greedy_value - e.stats.objective) / std::max(1e-9, std::abs(e.stats.objective));
  row.gaps.push_back(gap);
  row.by_seed.push_back({gap, seed});
  if (g.plan.unassignable.size() > e.plan.unassignable.size()) {
    ++row.coverage;
  } else {
    row.same.push_back(gap);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 100;
  const double limit = argc > 2 ? std::atof(argv[2]) : 10.0;
  const int count_large = argc > 3 ? std::atoi(argv[3]) : count;
  const std::string family_name = argc > 4 ? argv[4] : "standard";
  const std::string objective = argc > 5 ? argv[5] : "default";
  const int worst = argc > 6 ? std::atoi(argv[6]) : 5;
  auto greedy = planner::make_planner("greedy");
  if (!greedy) {
    std::printf("greedy unavailable\n");
    return 0;
  }
  const auto family = planner::scenario_family_from_string(family_name);
  if (!family) {
    std::fprintf(stderr, "unknown family %s (standard, long)\n", family_name.c_str());
    return 2;
  }
  const bool long_work = *family == planner::ScenarioFamily::long_work;
  std::vector<std::pair<int, int>> sizes =
      long_work ? std::vector<std::pair<int, int>>{{2, 3}, {3, 3}, {3, 6}}
                : std::vector<std::pair<int, int>>{{2, 4}, {3, 6}, {4, 8}};
  std::printf("family %s, objective %s, %.0f s limit per exact run\n\n", family_name.c_str(),
              objective.c_str(), limit);
  std::printf(
      "| size | search complete | model-optimal | mean gap | p90 gap | max gap | greedy invalid "
      "| greedy leaves out more | same coverage: n, mean gap, p90 gap |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  std::string worst_lines;
  for (auto [uavs, tasks] : sizes) {
    Row row;
    const int n = std::pair{uavs, tasks} == sizes.back() ? count_large : count;
    for (int i = 0; i < n; ++i) {
      planner::GeneratorOptions g{
          .uavs = uavs, .tasks = tasks, .seed = static_cast<std::uint64_t>(i + 1)};
      g.family = *family;
      const auto problem = model::make_problem(planner::generate_scenario(g));
      planner::PlannerOptions options;
      options.weights = objective == "makespan" ? model::ObjectiveWeights::makespan_only()
                                                : problem.scenario.weights;
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
      options.time_limit_seconds = limit;
      measure(*greedy, problem, options, i + 1, row);
    }
    std::sort(row.gaps.begin(), row.gaps.end());
    std::printf(
        "| %dx%d | %d / %d | %d | %.2f%% | %.2f%% | %.2f%% | %d | %d | %zu, %.2f%%, %.2f%% |\n",
        uavs, tasks, row.proven, n, row.model_optimal, 100 * mean_of(row.gaps),
        100 * p90_of(row.gaps), row.gaps.empty() ? 0.0 : 100 * row.gaps.back(), row.invalid,
        row.coverage, row.same.size(), 100 * mean_of(row.same), 100 * p90_of(row.same));
    std::fflush(stdout);
    std::sort(row.by_seed.rbegin(), row.by_seed.rend());
    for (int k = 0; k < worst && k < static_cast<int>(row.by_seed.size()); ++k) {
      worst_lines += "  " + std::to_string(uavs) + "x" + std::to_string(tasks) + " seed " +
                     std::to_string(row.by_seed[static_cast<std::size_t>(k)].second) + ": gap " +
                     std::to_string(100 * row.by_seed[static_cast<std::size_t>(k)].first) + " %\n";
    }
  }
  if (!worst_lines.empty()) std::printf("\nlargest gaps:\n%s", worst_lines.c_str());
  return 0;
}
