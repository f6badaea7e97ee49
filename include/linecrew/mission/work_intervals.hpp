#pragma once
/// \file The work done on one crew slot of a task, as the intervals of its offsets that were
/// completed: pieces of one fragment task may be worked at the same time by several UAVs at
/// different offsets, and only the prefix covered from offset 0 is the task's progress.

#include <utility>
#include <vector>

#include "linecrew/check/tolerance.hpp"

namespace linecrew::mission {

/// Disjoint, sorted intervals [from, to] of work offsets (s) completed on one slot. Intervals
/// closer than `kJoin` are one. Value type: copy, compare.
class WorkIntervals {
 public:
  /// Gap (s) below which two pieces of work count as contiguous.
  static constexpr double kJoin = check::kTolerance;

  /// Adds [from, to] (ignored when empty or reversed), merging what it touches.
  void add(double from, double to);
  /// How far the work is covered without a gap from offset 0: the slot's progress.
  double covered_prefix() const;
  /// Drops everything beyond `limit` (the task was redefined shorter).
  void clip(double limit);
  const std::vector<std::pair<double, double>>& intervals() const { return intervals_; }
  bool operator==(const WorkIntervals&) const = default;

 private:
  std::vector<std::pair<double, double>> intervals_;
};

}  // namespace linecrew::mission
