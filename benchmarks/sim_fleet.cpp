// Simulator throughput: 20 UAVs, one hour of mission time at dt = 0.1 s, agents ticking at
// 10 Hz, no trace. Target: <= 1 s wall on one core (>= 3600x real time). BM_SimFleetHour* run
// the plan follower, BM_SimFleetHourBt* the behavior-tree agent; the Bt ones also at 50 and
// 100 UAVs (target: 100 UAVs x 1 h <= 2 s, the cost per step near linear in UAVs).
#include <benchmark/benchmark.h>

#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/simulator.hpp"

namespace {

linecrew::model::Scenario fleet_scenario(int uavs, int tasks) {
  linecrew::planner::GeneratorOptions options;
  options.uavs = uavs;
  options.tasks = tasks;
  options.seed = 42;
  options.site_size = 1500.0;
  options.arrival_spread = 3000.0;  // work keeps arriving through the hour
  return linecrew::planner::generate_scenario(options);
}

void run(benchmark::State& state, bool replan_on_finish,
         linecrew::sim::AgentKind agent = linecrew::sim::AgentKind::plan_follower,
         bool repair = false) {
  const auto scenario =
      fleet_scenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  linecrew::sim::SimConfig config;
  config.dt = 0.1;
  config.control_period = 0.1;
  config.max_time = 3600.0;
  config.mission.planner_options.improve = false;
  config.mission.replan_on_task_finished = replan_on_finish;
  config.mission.repair = repair;
  config.agent = agent;
  double simulated = 0.0;
  int replans = 0;
  int repaired = 0;
  int done = 0;
  for (auto _ : state) {
    linecrew::sim::Simulator simulator(scenario, {}, config);
    const auto& summary = simulator.run();
    simulated = summary.end_time - summary.start_time;
    replans = summary.replans;
    done = summary.tasks_done;
    repaired = 0;
    for (const auto& r : simulator.replans()) repaired += r.repaired ? 1 : 0;
    benchmark::DoNotOptimize(summary.tasks_done);
  }
  state.counters["sim_seconds"] = simulated;
  state.counters["replans"] = replans;
  state.counters["repaired"] = repaired;
  state.counters["tasks_done"] = done;
  state.counters["steps_per_s"] =
      benchmark::Counter(simulated / config.dt, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SimFleetHour(benchmark::State& state) {
  run(state, true);
}
void BM_SimFleetHourNoTaskReplan(benchmark::State& state) {
  run(state, false);
}
// The same hour with the behavior-tree Agent Behavior Manager on every UAV.
void BM_SimFleetHourBt(benchmark::State& state) {
  run(state, true, linecrew::sim::AgentKind::behavior_tree);
}
void BM_SimFleetHourBtNoTaskReplan(benchmark::State& state) {
  run(state, false, linecrew::sim::AgentKind::behavior_tree);
}
// Replan on every finished task, through planner::repair where the plan in force still fits.
void BM_SimFleetHourBtRepair(benchmark::State& state) {
  run(state, true, linecrew::sim::AgentKind::behavior_tree, true);
}

}  // namespace

BENCHMARK(BM_SimFleetHour)->Args({20, 200})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimFleetHourNoTaskReplan)
    ->Args({20, 200})
    ->Args({50, 500})
    ->Args({100, 1000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// Cost per step near linear in UAVs: 20, 50 and 100 UAVs (10 tasks each) for one hour.
BENCHMARK(BM_SimFleetHourBt)
    ->Args({20, 200})
    ->Args({50, 500})
    ->Args({100, 1000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_SimFleetHourBtNoTaskReplan)
    ->Args({20, 200})
    ->Args({50, 500})
    ->Args({100, 1000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_SimFleetHourBtRepair)
    ->Args({20, 200})
    ->Args({50, 500})
    ->Args({100, 1000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_MAIN();
