// The single-insertion bounds (cost bounds, absorbable delay before a crew step, delay cost,
// charge margins, early suffix aborts, the stop once re-timing is back in the old state) only
// skip what cannot win: construction and improvement with them give the plan they give when
// every position and variant is costed in full, byte for byte.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "../../src/planner/greedy/engine.hpp"
#include "fixtures.hpp"
#include "linecrew/battery/battery_model.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"

namespace linecrew::planner {
namespace {

/// Construction then improvement on the engine (no time limit), serialised.
std::string plan_bytes(const model::Problem& problem, const PlannerOptions& options, bool prune) {
  greedy::Engine engine(problem, options);
  engine.prune_insertions = prune;
  engine.seed_state();
  engine.plan_queue();
  engine.improve();
  return io::to_json(engine.build_plan()).dump();
}

std::size_t first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return i;
}

/// A short window of `s` around byte `at`, for failure messages.
std::string excerpt(const std::string& s, std::size_t at) {
  const std::size_t from = at > 120 ? at - 120 : 0;
  return s.substr(from, 200);
}

struct Instance {
  ScenarioFamily family;
  int uavs;
  int tasks;
  std::uint64_t seed;
  bool makespan_only;
};

std::string describe(const Instance& in) {
  return std::string(in.family == ScenarioFamily::standard ? "standard " : "long ") +
         std::to_string(in.uavs) + "x" + std::to_string(in.tasks) + " seed " +
         std::to_string(in.seed) + (in.makespan_only ? " makespan" : " default");
}

/// Compares pruned and unpruned plans on every family × objective × size × seed; returns how
/// many instances were compared. `arrivals`: every other seed has tasks arriving over time.
int compare(const std::vector<std::pair<int, int>>& sizes, std::uint64_t seeds,
            const std::vector<ScenarioFamily>& families = {ScenarioFamily::standard,
                                                           ScenarioFamily::long_work},
            bool arrivals = true) {
  int compared = 0;
  for (const auto family : families) {
    for (const auto& [uavs, tasks] : sizes) {
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        // Every other seed: tasks arriving over time (waits, later insertions at the front).
        const auto problem = testing::generated_problem(family, uavs, tasks, seed,
                                                        arrivals && seed % 2 == 0 ? 600.0 : 0.0);
        for (const bool makespan_only : {false, true}) {
          PlannerOptions options;
          if (makespan_only) options.weights = model::ObjectiveWeights::makespan_only();
          const Instance in{family, uavs, tasks, seed, makespan_only};
          const std::string pruned = plan_bytes(problem, options, true);
          const std::string full = plan_bytes(problem, options, false);
          EXPECT_TRUE(pruned == full)
              << describe(in) << ": plans differ from byte " << first_difference(pruned, full)
              << ": " << excerpt(pruned, first_difference(pruned, full)) << " vs "
              << excerpt(full, first_difference(pruned, full));
          ++compared;
        }
      }
    }
  }
  return compared;
}

TEST(GreedyInsertionPruning, SamePlanAsCostingEveryPosition) {
  EXPECT_EQ(compare({{3, 6}, {5, 20}, {10, 50}, {20, 120}}, 6), 96);
}

// The bounds are kept per UAV while its schedule is unchanged (Schedule::edit bumps its
// version): a change that left them stale (e.g. a failed relocation restoring the items
// without a new version) shows here as a plan that differs, or worse.
TEST(GreedyInsertionPruning, SamePlanWithBoundsKeptAcrossChanges) {
  EXPECT_EQ(compare({{3, 6}, {10, 50}, {30, 200}}, 8, {ScenarioFamily::standard}, false), 48);
}

/// The constant-rate arithmetic without its bound on how fast a recharge shortens (the
/// interface's default, as a user's own model would have it).
class UnboundedRechargeBattery final : public battery::BatteryModel {
 public:
  double travel_energy(const model::Uav& uav, double seconds) const override {
    return rate_.travel_energy(uav, seconds);
  }
  double hover_energy(const model::Uav& uav, double seconds) const override {
    return rate_.hover_energy(uav, seconds);
  }
  double work_energy(const model::Uav& uav, double seconds) const override {
    return rate_.work_energy(uav, seconds);
  }
  double recharge_duration(const model::Uav& uav, double charge) const override {
    return rate_.recharge_duration(uav, charge);
  }
  double work_seconds_for(const model::Uav& uav, double energy) const override {
    return rate_.work_seconds_for(uav, energy);
  }
  double hover_seconds_for(const model::Uav& uav, double energy) const override {
    return rate_.hover_seconds_for(uav, energy);
  }

 private:
  battery::ConstantRateBattery rate_;
};

/// Construction only; the plan serialised and how many positions runs ruled out unvisited.
std::pair<std::string, std::uint64_t> construction(const model::Problem& problem,
                                                   const PlannerOptions& options) {
  greedy::Engine engine(problem, options);
  engine.seed_state();
  engine.plan_queue();
  return {io::to_json(engine.build_plan()).dump(), engine.positions_skipped};
}

// Runs of positions ruled out a run at a time (InsertionBounds::Run) skip a good share of a
// larger construction's positions, and only with a battery model that bounds how fast a
// recharge shortens; without that bound nothing is skipped and the plan is the same.
TEST(GreedyInsertionPruning, RunsSkipPositionsOnlyWithARechargeBound) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto problem = testing::generated_problem(ScenarioFamily::standard, 30, 400, seed, 0.0);
    PlannerOptions options;
    const auto [with_bound, skipped] = construction(problem, options);
    EXPECT_GT(skipped, 1000u) << "seed " << seed;
    const UnboundedRechargeBattery unbounded;
    options.battery = &unbounded;
    const auto [without_bound, none] = construction(problem, options);
    EXPECT_EQ(none, 0u) << "seed " << seed;
    EXPECT_TRUE(with_bound == without_bound) << "seed " << seed;
  }
}

// The full run: `LINECREW_FULL_PROPERTY_TESTS=1 ctest -R GreedyInsertionPruningFull`.
TEST(GreedyInsertionPruningFull, SamePlanOnMoreInstances) {
  const char* full = std::getenv("LINECREW_FULL_PROPERTY_TESTS");
  if (!full || std::string(full) != "1") GTEST_SKIP() << "set LINECREW_FULL_PROPERTY_TESTS=1";
  EXPECT_EQ(compare({{2, 4}, {3, 6}, {6, 24}, {10, 50}, {30, 200}}, 30), 600);
}

}  // namespace
}  // namespace linecrew::planner
