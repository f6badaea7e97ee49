#pragma once
/// \file The exact planner: depth-first branch and bound over a documented plan space
/// (docs/exact.md), minimising check::evaluate. For small fleets (≈ 4 UAVs × 8 tasks).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

/// Where relay tasks may be cut. Only one rule exists today; it is an enum so that the space
/// the "optimal" claim refers to is always named explicitly.
enum class RelayCuts {
  /// A member leaves its slot only when its battery forces it: at the latest instant from which
  /// it can still reach the station nearest the viewpoint above reserve. (Plans may not strand a
  /// UAV, so there is no "work down to the reserve" cut.)
  battery,
};

/// Knobs of the exact search. Together with PlannerOptions they define the searched space.
struct ExactOptions {
  /// First incumbent, e.g. the greedy plan. Used only when the validator accepts it; returned
  /// when the search finds nothing strictly better.
  std::optional<model::Plan> incumbent;
  /// Without an `incumbent`, run the greedy planner first and start from its plan.
  bool seed_with_greedy = true;
  RelayCuts relay_cuts = RelayCuts::battery;
  /// Most fragments one crew slot of a relay task is cut into (members of its relay chain).
  int max_relay_fragments = 3;
  /// Allow a recharge before a piece when the battery is already full (never useful for the
  /// objective except to wait landed; off by default to keep the space small).
  bool recharge_when_full = false;
  /// Prune partial schedules that reach an identical state with a worse cost.
  bool transposition_table = true;
  /// Evaluate every complete schedule with check::evaluate (tests: checks the solver's own cost
  /// at every leaf). Off: a leaf is evaluated only when its own cost beats the incumbent.
  bool evaluate_every_leaf = false;
};

/// Counters beyond PlannerStats, for tests and benchmarks.
struct ExactStats {
  std::uint64_t leaves = 0;            ///< complete schedules reached
  std::uint64_t leaves_evaluated = 0;  ///< leaves rebuilt as plans and evaluated
  std::uint64_t blocks_simulated = 0;  ///< candidate blocks simulated (children generated)
  std::uint64_t pruned_bound = 0;      ///< children cut by the lower bound
  std::uint64_t pruned_table = 0;      ///< children cut by the transposition table
  std::uint64_t invalid_leaves = 0;    ///< leaves the validator rejected (a solver bug if > 0)
  std::uint64_t bound_violations = 0;  ///< leaves whose own cost exceeded evaluate() (a bug if > 0)
  double root_bound = 0.0;             ///< lower bound at the root
  bool incumbent_used = false;         ///< the given incumbent was valid and seeded the search
  bool limit_hit = false;              ///< stopped by time or node limit
};

/// Branch and bound behind the Planner interface. Status: optimal (proven over the space),
/// feasible_time_limit (a limit or the gap stopped it; see lower_bound), infeasible (proven:
/// no plan in the space covers every task; the best partial plan is returned),
/// no_solution_in_time (a limit hit before any plan covering every coverable task was found).
/// Small instances only: plan() throws std::invalid_argument for more than 64 tasks or 32 UAVs.
class ExactPlanner final : public Planner {
 public:
  explicit ExactPlanner(ExactOptions options = {}) : options_(std::move(options)) {}
  std::string_view name() const override { return "exact"; }
  PlanResult plan(const model::Problem& problem, const PlannerOptions& options) override;

  ExactOptions& exact_options() { return options_; }
  const ExactStats& last_stats() const { return stats_; }

 private:
  ExactOptions options_;
  ExactStats stats_;
};

/// Relative gap (incumbent − bound) / max(|incumbent|, 1e-9); 0 when bound ≥ incumbent,
/// infinity without an incumbent.
double relative_gap(double incumbent, double lower_bound);

/// One-line progress text, e.g. "nodes 12345  incumbent 812.4  bound 790.1  gap 2.74%  3.2 s".
std::string format_progress(const Progress& progress);

}  // namespace linecrew::planner
