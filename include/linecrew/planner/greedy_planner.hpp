#pragma once
/// \file The greedy heuristic planner (issue 3): priority queue, least-cost insertion with
/// recharges, coalitions, relays, waits, and a relocate local search. See docs/planner.md.

#include <string_view>

#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

/// Greedy insertion planner. Serves tasks by priority (higher first), then arrival time, then
/// declaration order; places each at the least-cost UAV(s) and position; then improves the
/// plan by relocating single-UAV tasks while the objective decreases. Deterministic.
class GreedyPlanner final : public Planner {
 public:
  std::string_view name() const override { return "greedy"; }
  PlanResult plan(const model::Problem& problem, const PlannerOptions& options) override;
};

}  // namespace linecrew::planner
