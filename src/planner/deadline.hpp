#pragma once
/// \file Deadline: a whole-run time limit read from the clock the caller injected through
/// PlannerOptions (the library keeps no wall clock; without a clock no limit is enforced).

#include <functional>

#include "linecrew/planner/planner.hpp"

namespace linecrew::planner {

/// The end of one run's time budget, measured from its start by the injected clock. Copies
/// share the clock of the options it was made from, which must outlive them. A default
/// Deadline, or one made without a clock or with a limit <= 0, never passes.
class Deadline {
 public:
  Deadline() = default;
  /// Starts now (one clock reading) with options.time_limit_seconds.
  explicit Deadline(const PlannerOptions& options)
      : clock_(options.clock ? &options.clock : nullptr),
        start_(clock_ ? (*clock_)() : 0.0),
        limit_(options.time_limit_seconds) {}

  /// Whether a limit is in force at all.
  bool limited() const { return clock_ != nullptr && limit_ > 0.0; }
  /// The limit in seconds (<= 0: none).
  double limit() const { return limit_; }
  /// Seconds since the start by the clock (0 without one). Reads the clock.
  double elapsed() const { return clock_ ? (*clock_)() - start_ : 0.0; }
  /// Seconds left (may be <= 0 once passed). Reads the clock; only meaningful when limited().
  double remaining() const { return limit_ - elapsed(); }
  /// Whether the limit has been reached. Reads the clock only when limited().
  bool passed() const { return limited() && elapsed() >= limit_; }

 private:
  const std::function<double()>* clock_ = nullptr;
  double start_ = 0.0;
  double limit_ = 0.0;
};

}  // namespace linecrew::planner
