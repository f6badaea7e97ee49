#pragma once
// Helpers shared by the simulator tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

/// The seeds first..last a seeded campaign runs: all of them, or, with LINECREW_CAMPAIGN_LIMIT=N
/// set (CI's sanitized stage, where a mission costs ~20 times as much), every k-th seed from
/// `first` so that at most N run, spread over the same range (the range's shapes stay in).
inline std::vector<std::uint64_t> campaign_seeds(std::uint64_t first, std::uint64_t last) {
  std::uint64_t stride = 1;
  const std::uint64_t count = last >= first ? last - first + 1 : 0;
  if (const char* limit = std::getenv("LINECREW_CAMPAIGN_LIMIT")) {
    const std::uint64_t n = std::strtoull(limit, nullptr, 10);
    if (n > 0 && count > n) stride = (count + n - 1) / n;
  }
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed = first; seed <= last; seed += stride) seeds.push_back(seed);
  if (stride > 1) {
    ::testing::Test::RecordProperty("campaign_seeds", static_cast<int>(seeds.size()));
    std::printf("LINECREW_CAMPAIGN_LIMIT: %zu of %llu seeds (one in %llu)\n", seeds.size(),
                static_cast<unsigned long long>(count), static_cast<unsigned long long>(stride));
  }
  return seeds;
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
