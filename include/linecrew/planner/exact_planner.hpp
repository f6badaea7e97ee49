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

/// Where relay tasks may be cut. One rule exists today; it is an enum so that the space the
/// statements refer to is always named explicitly.
enum class RelayCuts {
  /// Relay chains (disjoint UAVs per slot): a member leaves its slot only when its battery
  /// forces it, at the latest instant from which it can still reach the station nearest the
  /// viewpoint above reserve. Relay tasks no such chains can hold are searched with members
  /// rotating across slots and cuts on a grid of `ExactOptions::relay_grid` points.
  battery,
};

/// Knobs of the exact search. Together with PlannerOptions they define the searched space.
struct ExactOptions {
  /// First incumbent, e.g. the greedy plan. Used only when the validator accepts it; returned
  /// when the search finds nothing strictly better.
  std::optional<model::Plan> incumbent;
  /// Without an `incumbent`, run the greedy planner first and start from its plan.
  bool seed_with_greedy = true;
  /// Take the incumbent's reasons that are claims about the model (out_of_range,
  /// no_capable_uav, tool_missing, crew_unavailable) as proofs: such tasks are left out before
  /// the search and count as proven impossible in the status. Set for the greedy seed, whose
  /// reasons are proofs by construction; leave it off for a plan of unknown origin.
  bool trust_incumbent_proofs = false;
  RelayCuts relay_cuts = RelayCuts::battery;
  /// Most fragments one crew slot of a relay task is cut into (members of its relay chain).
  int max_relay_fragments = 3;
  /// Rotation relay blocks cut at done + k · remaining / relay_grid, k = 1 .. relay_grid − 1.
  int relay_grid = 4;
  /// Most teams working one fragment task in parallel (each team: one UAV per filled slot).
  int max_fragment_teams = 3;
  /// Deterministic work budget: stop after this many candidate blocks simulated (0: none).
  /// Counted everywhere, child generation included; tests use it instead of wall time.
  std::uint64_t block_limit = 0;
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
  double root_bound = 0.0;             ///< lower bound at the root, over the searched space
  double model_bound = 0.0;            ///< lower bound at the root over every plan of the model
  double space_bound = 0.0;     ///< what the search proved over its space (= objective if complete)
  bool incumbent_used = false;  ///< the given incumbent was valid and seeded the search
  bool limit_hit = false;       ///< stopped by time or node limit
};

/// Branch and bound behind the Planner interface. Status (docs/exact.md): optimal (the objective
/// meets a lower bound of the model), optimal_in_space (search complete: no plan of the space is
/// better; the model may hold better ones), infeasible (complete, and some task no plan of the
/// model can hold), feasible_time_limit (a limit or the gap stopped it), no_solution_in_time (a
/// limit hit before a plan covering every coverable task was found). PlannerStats::lower_bound
/// is always a bound of the model. The time limit bounds the whole run, greedy seed included.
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
