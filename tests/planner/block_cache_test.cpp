// The crew-block approaches remembered within one task's proposals (Engine::approach_cache_,
// keyed on the UAV's end cursor bit for bit) only spare recomputation: construction and
// improvement with the cache give the plan, and the node count, they give when every approach
// is computed afresh. The long family's relays ask for the same approaches again and again
// (every strategy, delay and rotation rebuilds the block after a rollback), so a key that
// missed something an approach depends on shows here as a plan that differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "../../src/planner/greedy/engine.hpp"
#include "fixtures.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"

namespace linecrew::planner {
namespace {

struct Outcome {
  std::string plan;
  std::uint64_t nodes = 0;
};

/// Construction then improvement on the engine (no time limit), serialised.
Outcome run(const model::Problem& problem, const PlannerOptions& options, bool cache,
            bool remember_blocks = true) {
  greedy::Engine engine(problem, options);
  engine.cache_approaches = cache;
  engine.remember_blocks = remember_blocks;
  engine.seed_state();
  engine.plan_queue();
  engine.improve();
  return {io::to_json(engine.build_plan()).dump(), engine.nodes};
}

std::size_t first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

/// Compares cached and uncached runs; returns how many instances were compared.
int compare(ScenarioFamily family, const std::vector<std::pair<int, int>>& sizes,
            std::uint64_t seeds) {
  int compared = 0;
  for (const auto& [uavs, tasks] : sizes) {
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      // Every other seed: tasks arriving over time.
      const auto problem =
          testing::generated_problem(family, uavs, tasks, seed, seed % 2 == 0 ? 600.0 : 0.0);
      for (const bool makespan_only : {false, true}) {
        PlannerOptions options;
        if (makespan_only) options.weights = model::ObjectiveWeights::makespan_only();
        const Outcome cached = run(problem, options, true);
        const Outcome fresh = run(problem, options, false);
        const std::string what = std::to_string(uavs) + "x" + std::to_string(tasks) + " seed " +
                                 std::to_string(seed) + (makespan_only ? " makespan" : " default");
        EXPECT_TRUE(cached.plan == fresh.plan)
            << what << ": plans differ from byte " << first_difference(cached.plan, fresh.plan);
        EXPECT_EQ(cached.nodes, fresh.nodes) << what;
        ++compared;
      }
    }
  }
  return compared;
}

TEST(GreedyBlockCache, SamePlanAsComputingEveryApproachOnTheLongFamily) {
  EXPECT_EQ(compare(ScenarioFamily::long_work, {{6, 24}, {10, 50}, {20, 100}}, 4), 24);
}

TEST(GreedyBlockCache, SamePlanAsComputingEveryApproachOnTheStandardFamily) {
  EXPECT_EQ(compare(ScenarioFamily::standard, {{10, 50}}, 4), 8);
}

// A block of the same members and start as one built before in the same search is not built
// again: the same plan, from fewer nodes (on the long family some blocks do repeat).
TEST(GreedyBlockCache, SamePlanAsBuildingEveryRepeatedBlock) {
  int compared = 0;
  std::uint64_t spared = 0;
  for (const auto family : {ScenarioFamily::long_work, ScenarioFamily::standard}) {
    for (const auto& [uavs, tasks] : std::vector<std::pair<int, int>>{{6, 24}, {10, 50}}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const auto problem =
            testing::generated_problem(family, uavs, tasks, seed, seed % 2 == 0 ? 600.0 : 0.0);
        for (const bool makespan_only : {false, true}) {
          PlannerOptions options;
          if (makespan_only) options.weights = model::ObjectiveWeights::makespan_only();
          const Outcome remembered = run(problem, options, true, true);
          const Outcome rebuilt = run(problem, options, true, false);
          const std::string what = std::to_string(uavs) + "x" + std::to_string(tasks) + " seed " +
                                   std::to_string(seed) +
                                   (makespan_only ? " makespan" : " default");
          EXPECT_TRUE(remembered.plan == rebuilt.plan)
              << what << ": plans differ from byte "
              << first_difference(remembered.plan, rebuilt.plan);
          EXPECT_LE(remembered.nodes, rebuilt.nodes) << what;
          spared += rebuilt.nodes - std::min(rebuilt.nodes, remembered.nodes);
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 32);
  EXPECT_GT(spared, 0U);  // the memo was used
}

}  // namespace
}  // namespace linecrew::planner
