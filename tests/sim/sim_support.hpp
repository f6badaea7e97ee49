#pragma once
// Helpers shared by the simulator tests.

#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/simulator.hpp"

namespace linecrew::testing {

/// A generated mission of moderate size.
inline model::Scenario sim_scenario(std::uint64_t seed, int uavs = 3, int tasks = 6) {
  planner::GeneratorOptions options;
  options.seed = seed;
  options.uavs = uavs;
  options.tasks = tasks;
  return planner::generate_scenario(options);
}

/// Fast settings for tests: no improvement pass (replans are frequent).
inline sim::SimConfig fast_config() {
  sim::SimConfig config;
  config.planner_options.improve = false;
  config.max_time = 3.0 * 3600.0;
  return config;
}

}  // namespace linecrew::testing
