// Property test: every generated scenario gets a plan the validator accepts, and every open
// task is either planned or listed unassignable with a reason.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include "linecrew/check/validator.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"

namespace linecrew::planner {
namespace {

GeneratorOptions options_for(std::uint64_t i) {
  GeneratorOptions g;
  static const int kUavs[] = {1, 2, 3, 4, 6, 10};
  static const int kTasks[] = {1, 3, 6, 10, 20, 40};
  g.uavs = kUavs[i % 6];
  g.tasks = kTasks[(i / 6) % 6];
  g.seed = 1000 + i;
  g.tight_batteries = (i % 5) != 0;
  g.coalitions = (i % 7) != 0;
  g.tools = (i % 11) != 0;
  g.arrival_spread = (i % 3 == 0) ? 300.0 : 0.0;
  return g;
}

void check_scenario(std::uint64_t i) {
  const model::Scenario scenario = generate_scenario(options_for(i));
  const model::Problem problem = model::make_problem(scenario);
  GreedyPlanner planner;
  PlannerOptions options;
  options.improvement_iterations = 200;
  const PlanResult result = planner.plan(problem, options);
  const auto violations = check::validate(problem, result.plan);
  for (const auto& v : violations) ADD_FAILURE() << scenario.name << ": " << check::describe(v);
  std::set<std::string> planned;
  for (const auto& u : result.plan.uavs) {
    for (const auto& s : u.steps) {
      if (s.kind == model::StepKind::execute) planned.insert(s.task);
    }
  }
  for (const auto& u : result.plan.unassignable) {
    EXPECT_FALSE(u.detail.empty()) << scenario.name << ": " << u.task;
    planned.insert(u.task);
  }
  for (const auto& t : problem.tasks) EXPECT_TRUE(planned.count(t.id)) << scenario.name << ": " << t.id;
}

TEST(PlannerProperty, GeneratedScenariosAreFeasible) {
  for (std::uint64_t i = 0; i < 300; ++i) {
    check_scenario(i);
    if (HasFailure()) return;
  }
}

// The full run: `LINECREW_FULL_PROPERTY_TESTS=1 ctest -R PlannerPropertyFull`.
TEST(PlannerPropertyFull, TenThousandScenarios) {
  const char* full = std::getenv("LINECREW_FULL_PROPERTY_TESTS");
  if (!full || std::string(full) != "1") GTEST_SKIP() << "set LINECREW_FULL_PROPERTY_TESTS=1";
  for (std::uint64_t i = 0; i < 10000; ++i) {
    check_scenario(100000 + i);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace linecrew::planner
