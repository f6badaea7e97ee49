#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/generator.hpp"

using namespace linecrew;

TEST(ExactSmoke, Generated) {
  for (auto [u, t] : {std::pair{2, 3}, {2, 4}, {3, 6}}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto scenario = planner::generate_scenario({.uavs = u, .tasks = t, .seed = seed});
      const auto problem = model::make_problem(scenario);
      planner::ExactPlanner exact;
      planner::PlannerOptions options;
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
      options.time_limit_seconds = 20;
      const auto result = exact.plan(problem, options);
      const auto violations = check::validate(problem, result.plan);
      for (const auto& v : violations) std::printf("  %s\n", check::describe(v).c_str());
      const auto& s = exact.last_stats();
      std::printf(
          "%dx%d seed %llu: %s obj %.3f lb %.3f root %.3f nodes %llu leaves %llu unas %zu t %.3f "
          "inv %llu bv %llu\n",
          u, t, (unsigned long long)seed,
          std::string(planner::to_string(result.stats.status)).c_str(), result.stats.objective,
          result.stats.lower_bound, s.root_bound, (unsigned long long)result.stats.nodes,
          (unsigned long long)s.leaves, result.plan.unassignable.size(),
          result.stats.elapsed_seconds, (unsigned long long)s.invalid_leaves,
          (unsigned long long)s.bound_violations);
      EXPECT_TRUE(violations.empty());
    }
  }
}
