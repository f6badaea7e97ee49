// Greedy planning time for UAVs × tasks, the large sizes with and without a time limit, and
// replan / repair time after one event at 10×50.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/replanning.hpp"

namespace {

using namespace linecrew;

model::Problem generated(int uavs, int tasks, std::uint64_t seed = 42) {
  planner::GeneratorOptions g;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  return model::make_problem(planner::generate_scenario(g));
}

void BM_GreedyPlan(benchmark::State& state) {
  const model::Problem problem =
      generated(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  planner::PlannerOptions options;
  options.improve = state.range(2) != 0;
  planner::GreedyPlanner planner;
  double objective = 0.0;
  for (auto _ : state) {
    auto result = planner.plan(problem, options);
    objective = result.stats.objective;
    benchmark::DoNotOptimize(result);
  }
  state.counters["objective"] = objective;
}
BENCHMARK(BM_GreedyPlan)
    ->ArgNames({"uavs", "tasks", "improve"})
    ->Args({3, 6, 1})
    ->Args({10, 50, 1})
    ->Args({30, 200, 1})
    ->Args({100, 1000, 1})
    ->Args({3, 6, 0})
    ->Args({10, 50, 0})
    ->Args({30, 200, 0})
    ->Args({100, 1000, 0})
    ->Unit(benchmark::kMillisecond);

// The long-work family (issue 12): tasks of 0.35 to 2.5 batteries, fragment rounds, parallel
// pieces, relay rotations, soft crews. Objective: 0 default weights, 1 makespan only.
void BM_GreedyLong(benchmark::State& state) {
  planner::GeneratorOptions g;
  g.family = planner::ScenarioFamily::long_work;
  g.uavs = static_cast<int>(state.range(0));
  g.tasks = static_cast<int>(state.range(1));
  g.seed = 42;
  const model::Problem problem = model::make_problem(planner::generate_scenario(g));
  planner::PlannerOptions options;
  options.improve = state.range(2) != 0;
  if (state.range(3) != 0) options.weights = model::ObjectiveWeights::makespan_only();
  planner::GreedyPlanner planner;
  double objective = 0.0;
  double unassignable = 0.0;
  for (auto _ : state) {
    auto result = planner.plan(problem, options);
    objective = result.stats.objective;
    unassignable = static_cast<double>(result.plan.unassignable.size());
    benchmark::DoNotOptimize(result);
  }
  state.counters["objective"] = objective;
  state.counters["unassignable"] = unassignable;
}
BENCHMARK(BM_GreedyLong)
    ->ArgNames({"uavs", "tasks", "improve", "makespan"})
    ->Args({3, 6, 1, 0})
    ->Args({10, 50, 1, 0})
    ->Args({10, 50, 1, 1})
    ->Args({100, 1000, 1, 0})
    ->Args({100, 1000, 1, 1})
    ->Args({10, 50, 0, 0})
    ->Args({100, 1000, 0, 0})
    ->Unit(benchmark::kMillisecond);

// Large default-family problems (issues 12 and 16): the whole run with improvement, and with a
// time limit in seconds (0: none) on an injected clock: the steady clock as the CLI uses
// (clock 0), or this process's CPU time (clock 1: the overshoot past the limit without the
// waits of a shared machine). Counters: tasks placed, tasks the limit stopped construction
// before (reason time_limit), the run's elapsed seconds by that clock. One iteration each.
void BM_GreedyLarge(benchmark::State& state) {
  const model::Problem problem =
      generated(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  planner::PlannerOptions options;
  options.time_limit_seconds = static_cast<double>(state.range(2));
  if (options.time_limit_seconds > 0.0 && state.range(3) == 0) {
    options.clock = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
    };
  } else if (options.time_limit_seconds > 0.0) {
    options.clock = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  }
  planner::GreedyPlanner planner;
  double untried = 0.0;
  double unassignable = 0.0;
  double elapsed = 0.0;
  for (auto _ : state) {
    auto result = planner.plan(problem, options);
    unassignable = static_cast<double>(result.plan.unassignable.size());
    untried = 0.0;
    for (const auto& u : result.plan.unassignable)
      untried += u.reason == model::UnassignableReason::time_limit ? 1.0 : 0.0;
    elapsed = result.stats.elapsed_seconds;
    benchmark::DoNotOptimize(result);
  }
  state.counters["placed"] = static_cast<double>(problem.tasks.size()) - unassignable;
  state.counters["time_limited"] = untried;
  state.counters["elapsed_s"] = elapsed;
}
BENCHMARK(BM_GreedyLarge)
    ->ArgNames({"uavs", "tasks", "limit_s", "clock"})
    ->Args({200, 5000, 0, 0})
    ->Args({500, 20000, 0, 0})
    ->Args({500, 20000, 2, 0})
    ->Args({500, 20000, 2, 1})
    ->Args({500, 20000, 10, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// One new inspect action at 10×50: repair against a full replan.
struct NewActionCase {
  model::Problem after;
  model::Plan previous;
};

NewActionCase new_action_case() {
  planner::GeneratorOptions g;
  g.uavs = 10;
  g.tasks = 50;
  g.seed = 42;
  model::Scenario s = planner::generate_scenario(g);
  const model::Problem before = model::make_problem(s);
  NewActionCase c;
  c.previous = planner::GreedyPlanner().plan(before, {}).plan;
  s.actions.push_back(
      {"NEW", 2.0, 0.0, std::nullopt,
       model::InspectRequest{{model::Vec3(100, 100, 15), model::Vec3(110, 100, 15)}, 5.0}});
  c.after = model::make_problem(s);
  return c;
}

void BM_RepairNewAction(benchmark::State& state) {
  const NewActionCase c = new_action_case();
  const planner::RepairEvent event = planner::NewAction{{"NEW/wp0", "NEW/wp1"}};
  bool repaired = false;
  for (auto _ : state) {
    auto result = planner::repair(c.after, c.previous, event, {});
    repaired = result.stats.repaired;
    benchmark::DoNotOptimize(result);
  }
  state.counters["repaired"] = repaired ? 1 : 0;
}
BENCHMARK(BM_RepairNewAction)->Unit(benchmark::kMicrosecond);

void BM_ReplanNewAction(benchmark::State& state) {
  const NewActionCase c = new_action_case();
  for (auto _ : state) benchmark::DoNotOptimize(planner::replan(c.after, {}));
}
BENCHMARK(BM_ReplanNewAction)->Unit(benchmark::kMicrosecond);

void BM_RepairUavLost(benchmark::State& state) {
  const model::Problem before = generated(10, 50);
  const model::Plan previous = planner::GreedyPlanner().plan(before, {}).plan;
  const std::string lost = previous.uavs.front().uav;
  model::Problem after = before;
  for (auto& u : after.state.uavs) u.available = u.uav != lost;
  const planner::RepairEvent event = planner::UavLost{lost};
  bool repaired = false;
  for (auto _ : state) {
    auto result = planner::repair(after, previous, event, {});
    repaired = result.stats.repaired;
    benchmark::DoNotOptimize(result);
  }
  state.counters["repaired"] = repaired ? 1 : 0;
}
BENCHMARK(BM_RepairUavLost)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
