#pragma once
/// \file The re-timing rule of timed work commands (a monitor given the seconds of work left),
/// shared by every executor: a new queue that keeps the running step may ask for more or less
/// work, and the command then runs again, timed to what is left.

#include <cmath>

#include "linecrew/check/tolerance.hpp"

namespace linecrew::agent {

/// Timed work seen from `now`: `length` seconds asked for, `done` of them done.
/// (The duration a command is given stays each executor's own: `left`, or `end - now`; they
/// differ in the last bit, and simulated traces depend on it.)
struct TimedWork {
  double left = 0.0;  ///< seconds of work left (negative once overdone)
  double end = 0.0;   ///< when, at the present pace, the work is done: now + left

  /// Whether a command issued to end at `issued_end` must be issued again: its end moved by
  /// more than check::kTolerance (a new queue changed the work; the tick grid alone never moves
  /// it).
  bool moved_from(double issued_end) const {
    return std::abs(end - issued_end) > check::kTolerance;
  }
};

/// The timed work of `length` seconds with `done` done, seen from `now`.
inline TimedWork timed_work(double now, double length, double done) {
  const double left = length - done;
  return TimedWork{left, now + left};
}

}  // namespace linecrew::agent
