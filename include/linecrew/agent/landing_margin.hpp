#pragma once
/// \file The landing margin of an executor: how much a UAV may still spend and land above its
/// reserve, along the rest of its queue. An executor checks every movement the plan did not
/// give it (a detour, a chase, a late fragment, a flight home) against it; both executors (the
/// mission tree and the simulator's plan follower) use this one arithmetic, which goes through
/// the plan's own rules (check::leg_over, check::flight_energy, battery::BatteryModel).

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/geometry.hpp"
#include "linecrew/model/uav.hpp"

namespace linecrew::agent {

/// A station an executor may land at: (id, position).
using StationPlace = std::pair<std::string, model::Vec3>;

/// Where the UAV is, and how far its current step got, as the margin check sees it.
struct MarginState {
  model::Vec3 position = model::Vec3::Zero();
  double charge = 0.0;
  bool landed = false;
  double time = 0.0;
  double work_done = 0.0;  ///< seconds of work already done on the first step walked
};

/// The rest of a queue followed from a state (see LandingMargin::walk).
struct MarginWalk {
  /// Lowest charge above the floor over the rest of the queue up to and including the arrival
  /// at its next recharge: charge − reserve at every planned point, and charge − reserve − the
  /// flight to the nearest station where the queue ends airborne. Negative: following the
  /// queue from this state crosses the reserve (or strands the UAV).
  double slack = 0.0;
  /// Seconds the first step would begin after its planned start (0 when on time).
  double lateness = 0.0;
};

/// The landing-margin arithmetic of one UAV. A plain value: copy it freely.
class LandingMargin {
 public:
  /// `uav` gives the speed and the battery as planned (reserve, rates); `stations` where it may
  /// land; `tool_handling_time` how long a pick / drop hovers at a depot. `battery` nullptr: the
  /// constant-rate default; else it must outlive this object.
  LandingMargin(model::Uav uav, std::vector<StationPlace> stations, double tool_handling_time,
                const battery::BatteryModel* battery = nullptr);

  const model::Uav& uav() const { return uav_; }
  double reserve() const { return uav_.battery.reserve; }
  /// The station nearest to `at`; nullptr without stations. Ties go to the first listed.
  /// Remembers its last scan (reused near where it was made, same answer), so concurrent
  /// calls on one object are not allowed.
  const StationPlace* nearest_station(const model::Vec3& at) const;
  /// Energy to fly from `from` to `to` at cruise speed.
  double flight_energy(const model::Vec3& from, const model::Vec3& to) const;
  /// Energy to fly from `at` to the nearest station (0 without stations: nowhere to land).
  double landing_energy(const model::Vec3& at) const;
  double hover_energy(double seconds) const;
  double work_energy(double seconds) const;
  /// charge − reserve − landing_energy(at): what a UAV at `at` may still spend and land above
  /// its reserve (negative: it cannot any more).
  double margin(const model::Vec3& at, double charge) const;
  /// True when flying straight from `at` to `target` would use more than `charge`, with one
  /// second of hover to spare for the control tick: it would fall out of the sky on the way.
  bool out_of_reach(const model::Vec3& at, double charge, const model::Vec3& target) const;

  /// Follows `steps` (the first one is the current step, `state.work_done` of its work done) from
  /// `state` as plans are timed (model::Step, check::leg_over): landed UAVs leave just in time,
  /// airborne ones hover until a step's start, a late one starts on arrival and shifts the rest.
  /// The walk stops at the arrival at the first recharge. No steps: the margin where it is.
  MarginWalk walk(const MarginState& state, std::span<const QueuedStep> steps) const;
  /// walk() after a detour the plan does not contain: fly to `target`, hover there for
  /// `hover_seconds` (a tool pick or drop), then follow `steps`.
  MarginWalk walk_after_detour(const MarginState& state, const model::Vec3& target,
                               double hover_seconds, std::span<const QueuedStep> steps) const;

 private:
  model::Uav uav_;
  std::vector<StationPlace> stations_;
  /// stations_' positions, contiguous: the nearest-station scan (every tick of every agent)
  /// reads 24 bytes per station instead of striding over the ids.
  std::vector<model::Vec3> positions_;
  double tool_handling_time_ = 0.0;
  const battery::BatteryModel* battery_;
  /// The last nearest_station() scan (a cache: not for concurrent calls): where it was made,
  /// its answer, and the squared distance from there within which that answer still holds.
  struct NearestMemo {
    model::Vec3 at;
    std::size_t index = 0;
    double reuse_squared = 0.0;
  };
  mutable std::optional<NearestMemo> nearest_memo_;
};

}  // namespace linecrew::agent
