// Loading cost of a scenario whose UAV lists N free capability tags (case capabilities-quadratic:
// the duplicate check used to be a linear search per tag, 9 s at N = 100 000). Expected: time
// roughly proportional to N (hashing), i.e. each doubling of N about doubles the time.
#include <benchmark/benchmark.h>

#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"

namespace {

void BM_LoadScenarioCapabilities(benchmark::State& state) {
  nlohmann::json doc =
      linecrew::io::to_json(linecrew::planner::generate_scenario({.uavs = 2, .tasks = 3}));
  nlohmann::json caps = {"inspect", "monitor", "deliver"};
  for (int i = 0; i < state.range(0); ++i) {
    std::string tag(1, 't');  // appended: g++ 12 warns falsely (-Wrestrict) on "t" + std::string
    tag += std::to_string(i);
    caps.push_back(tag);
  }
  doc["uavs"][0]["capabilities"] = caps;
  for (auto _ : state) {
    const auto scenario = linecrew::io::scenario_from_json(doc);
    benchmark::DoNotOptimize(scenario.uavs.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LoadScenarioCapabilities)
    ->Arg(25000)
    ->Arg(50000)
    ->Arg(100000)
    ->Arg(200000)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
