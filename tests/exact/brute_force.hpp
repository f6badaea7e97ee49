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
/// relay chain / recharge choice per task, every list of fragment teams (any slot set, any team
/// order; rounds through the timeline, water level by bisection), or leaving the task out.
/// Not enumerated: rotation blocks (relay tasks the chains cannot hold; such a task is only
/// tried with chains here, so the enumerator is no oracle for problems that have one).
BruteForceResult brute_force(const model::Problem& problem, int max_relay_fragments = 3,
                             int max_fragment_teams = 3);

}  // namespace linecrew::testing
