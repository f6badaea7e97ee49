#pragma once
/// \file A node's mission clock: mission time from a wall time the node injects (seconds of a
/// monotonic clock), running `time_scale` times faster than real time, synchronised to a
/// reference (the planner's beacon carries the mission clock). Pure arithmetic: the library
/// reads no clock itself.

namespace linecrew::dds {

/// Mission time = offset + wall × scale once running; `start_time` before. Never steps back:
/// when a reference says the clock is ahead, it holds until the reference catches up.
class MissionClock {
 public:
  MissionClock(double start_time, double time_scale);

  /// Run from `start_time` at wall time `wall` (the planner of a fresh mission).
  void start(double wall);
  /// `mission_time` is the time at wall time `wall` (a planner beacon just received, or the
  /// agents' reports to a restarted planner). Starts the clock when it was not running.
  void sync(double mission_time, double wall);
  bool running() const { return running_; }

  /// Mission time at wall time `wall` (non-decreasing across calls).
  double now(double wall);
  /// The wall time at which the clock reaches `mission_time` (for sleeping until a tick or an
  /// event); `wall` itself when not running.
  double wall_at(double mission_time, double wall) const;
  double time_scale() const { return scale_; }

 private:
  double start_;
  double scale_;
  double offset_ = 0.0;
  double last_;
  bool running_ = false;
};

}  // namespace linecrew::dds
