#include "linecrew/mission/work_intervals.hpp"

#include <algorithm>

namespace linecrew::mission {

void WorkIntervals::add(double from, double to) {
  if (!(to > from)) return;
  // Intervals are few (one per piece of a slot): a linear merge keeps it simple.
  std::vector<std::pair<double, double>> merged;
  merged.reserve(intervals_.size() + 1);
  bool placed = false;
  for (const auto& [a, b] : intervals_) {
    if (b < from - kJoin) {
      merged.emplace_back(a, b);
    } else if (a > to + kJoin) {
      if (!placed) merged.emplace_back(from, to), placed = true;
      merged.emplace_back(a, b);
    } else {
      from = std::min(from, a);
      to = std::max(to, b);
    }
  }
  if (!placed) merged.emplace_back(from, to);
  intervals_ = std::move(merged);
}

double WorkIntervals::covered_prefix() const {
  if (intervals_.empty() || intervals_.front().first > kJoin) return 0.0;
  return intervals_.front().second;
}

void WorkIntervals::clip(double limit) {
  std::erase_if(intervals_, [&](const auto& i) { return i.first >= limit; });
  if (!intervals_.empty()) intervals_.back().second = std::min(intervals_.back().second, limit);
}

}  // namespace linecrew::mission
