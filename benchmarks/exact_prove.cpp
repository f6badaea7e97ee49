// Time for the exact planner to prove optimality on generated instances (2×4, 3×6, 4×8).
// Usage: exact_prove [instances_per_size=20] [time_limit_s=60] [max_uavs=4] [min_uavs=2]
//                    [verbose=0]  (verbose: one line per instance on stderr)
// Prints one table row per size: instances, search complete (status optimal, optimal_in_space or
// infeasible), of which model-optimal (status optimal), median / p90 / max seconds, median nodes.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace linecrew;
  const int count = argc > 1 ? std::atoi(argv[1]) : 20;
  const double limit = argc > 2 ? std::atof(argv[2]) : 60.0;
  const int max_uavs = argc > 3 ? std::atoi(argv[3]) : 4;
  const int min_uavs = argc > 4 ? std::atoi(argv[4]) : 2;
  const bool verbose = argc > 5 && std::atoi(argv[5]) != 0;
  std::printf(
      "| size | instances | search complete | model-optimal | median s | p90 s | max s | median "
      "nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int uavs = min_uavs; uavs <= max_uavs; ++uavs) {
    const int tasks = 2 * uavs;
    std::vector<double> seconds;
    std::vector<double> nodes;
    int proven = 0;
    int model_optimal = 0;
    for (int i = 0; i < count; ++i) {
      const auto problem = model::make_problem(planner::generate_scenario(
          {.uavs = uavs, .tasks = tasks, .seed = static_cast<std::uint64_t>(i + 1)}));
      planner::PlannerOptions options;
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
      options.time_limit_seconds = limit;
      planner::ExactPlanner exact;
      const auto result = exact.plan(problem, options);
      if (!check::is_feasible(problem, result.plan))
        std::printf("INVALID plan at seed %d\n", i + 1);
      const bool done = result.stats.status == planner::PlanStatus::optimal ||
                        result.stats.status == planner::PlanStatus::optimal_in_space ||
                        result.stats.status == planner::PlanStatus::infeasible;
      proven += done ? 1 : 0;
      model_optimal += result.stats.status == planner::PlanStatus::optimal ? 1 : 0;
      if (verbose) {
        const auto& st = exact.last_stats();
        std::fprintf(stderr,
                     "%dx%d seed %d: %s %.3f s nodes %llu objective %.2f root bound %.2f "
                     "blocks %llu leaves %llu/%llu table %llu\n",
                     uavs, tasks, i + 1, done ? "proven" : "open", result.stats.elapsed_seconds,
                     static_cast<unsigned long long>(result.stats.nodes), result.stats.objective,
                     st.root_bound, static_cast<unsigned long long>(st.blocks_simulated),
                     static_cast<unsigned long long>(st.leaves_evaluated),
                     static_cast<unsigned long long>(st.leaves),
                     static_cast<unsigned long long>(st.pruned_table));
      }
      seconds.push_back(result.stats.elapsed_seconds);
      nodes.push_back(static_cast<double>(result.stats.nodes));
    }
    std::printf("| %dx%d | %d | %d | %d | %.3f | %.3f | %.3f | %.0f |\n", uavs, tasks, count,
                proven, model_optimal, percentile(seconds, 0.5), percentile(seconds, 0.9),
                percentile(seconds, 1.0), percentile(nodes, 0.5));
    std::fflush(stdout);
  }
  return 0;
}
