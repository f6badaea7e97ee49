#pragma once
// An independent, deliberately naive enumerator of the exact planner's plan space (docs/exact.md)
// for tiny instances. It shares no code with the solver: times and charges come from
// check::derive_uav_timeline, feasibility from check::validate, cost from check::evaluate.

#include <cstdint>

#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::testing {

struct BruteForceResult {
  double objective = 0.0;
  model::Plan plan;
  std::uint64_t leaves = 0;  ///< complete candidate plans validated
};

/// Minimum of evaluate() over every plan of the space: every order of the tasks, every crew /
/// relay chain / recharge choice per task, or leaving the task out.
BruteForceResult brute_force(const model::Problem& problem, int max_relay_fragments = 3);

}  // namespace linecrew::testing
