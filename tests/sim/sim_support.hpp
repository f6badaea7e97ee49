#pragma once
// Helpers shared by the simulator tests.

#include <gtest/gtest.h>

#include <string>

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
inline sim::SimConfig fast_config(sim::AgentKind agent = sim::AgentKind::behavior_tree) {
  sim::SimConfig config;
  config.agent = agent;
  config.mission.planner_options.improve = false;
  config.max_time = 3.0 * 3600.0;
  return config;
}

/// Simulator tests that run once per agent (behavior tree, plan follower).
class SimAgentTest : public ::testing::TestWithParam<sim::AgentKind> {
 protected:
  sim::SimConfig fast_config() const { return testing::fast_config(GetParam()); }
};

inline std::string agent_param_name(const ::testing::TestParamInfo<sim::AgentKind>& info) {
  return std::string(sim::to_string(info.param));
}

}  // namespace linecrew::testing

/// Runs every TEST_P of `suite` (derived from SimAgentTest) with both agents.
#define LINECREW_SIM_BOTH_AGENTS(suite)                                                  \
  INSTANTIATE_TEST_SUITE_P(Agents, suite,                                                \
                           ::testing::Values(::linecrew::sim::AgentKind::behavior_tree,  \
                                             ::linecrew::sim::AgentKind::plan_follower), \
                           ::linecrew::testing::agent_param_name)
