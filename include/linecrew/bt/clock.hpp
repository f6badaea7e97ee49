#pragma once
/// \file Injected time source for Timeout, Delay and Sleep. The engine never reads the wall clock.

#include <functional>
#include <utility>

namespace linecrew::bt {

/// Time in seconds as seen by a tree. By default a manual value set by the caller (set_time,
/// advance) before each tick; alternatively a user callable (set_source), e.g. simulation time.
class Clock {
 public:
  /// A callable returning the current time in seconds.
  using Source = std::function<double()>;

  /// The current time in seconds.
  double now() const { return source_ ? source_() : manual_; }
  /// Sets the manual time (ignored while a source is installed).
  void set_time(double seconds) noexcept { manual_ = seconds; }
  /// Advances the manual time by `seconds`.
  void advance(double seconds) noexcept { manual_ += seconds; }
  /// Installs a time source; an empty function returns to manual time.
  void set_source(Source source) { source_ = std::move(source); }

 private:
  double manual_ = 0.0;
  Source source_;
};

}  // namespace linecrew::bt
