// The landing-margin arithmetic shared by the executors.
#include "linecrew/agent/landing_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linecrew/check/timeline.hpp"

namespace linecrew::agent {

LandingMargin::LandingMargin(model::Uav uav, std::vector<StationPlace> stations,
                             double tool_handling_time, const battery::BatteryModel* battery)
    : uav_(std::move(uav)),
      stations_(std::move(stations)),
      tool_handling_time_(std::max(0.0, tool_handling_time)),
      battery_(battery ? battery : &battery::default_battery_model()) {
  positions_.reserve(stations_.size());
  for (const StationPlace& station : stations_) positions_.push_back(station.second);
}

const StationPlace* LandingMargin::nearest_station(const model::Vec3& at) const {
  if (stations_.empty()) return nullptr;
  // Agents ask every tick, mostly from where they asked last (hovering, working) or a few
  // metres from it (flying): the last scan's answer holds while the UAV is closer to where
  // that scan was made than half the gap between the nearest and the second nearest station
  // (less a rounding margin): every distance changes by at most that much, so the same
  // station stays the strict nearest. Remembered by index, so copies stay valid.
  if (nearest_memo_) {
    const NearestMemo& memo = *nearest_memo_;
    if (memo.at == at || (at - memo.at).squaredNorm() < memo.reuse_squared)
      return &stations_[memo.index];
  }
  // model::distance is the root of the squared norm and the root is monotone: a station is
  // nearer only if its square is smaller, and then only if the rounded roots differ too (strict:
  // ties go to the first listed). So the roots are taken only for a candidate, same answer.
  std::size_t best = 0;
  double best_squared = (at - positions_[0]).squaredNorm();
  double second_squared = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < positions_.size(); ++i) {
    const double squared = (at - positions_[i]).squaredNorm();
    if (squared < best_squared && std::sqrt(squared) < std::sqrt(best_squared)) {
      best = i;
      second_squared = best_squared;
      best_squared = squared;
    } else {
      second_squared = std::min(second_squared, squared);
    }
  }
  // Rounding of the distances is ~1e-16 of them; the margin is far above it. A tie, or a NaN,
  // leaves no reuse radius (only the same position reuses the answer); a single station is
  // the answer everywhere.
  const double second = std::sqrt(second_squared);
  const double radius = std::isfinite(second)
                            ? 0.5 * (second - std::sqrt(best_squared)) - 1e-9 * (1.0 + second)
                            : second;
  const double reuse_squared = radius > 0.0 ? radius * radius : 0.0;
  nearest_memo_ = NearestMemo{at, best, reuse_squared};
  return &stations_[best];
}

double LandingMargin::flight_energy(const model::Vec3& from, const model::Vec3& to) const {
  return check::flight_energy(uav_, model::distance(from, to), *battery_);
}

double LandingMargin::landing_energy(const model::Vec3& at) const {
  const StationPlace* station = nearest_station(at);
  return station ? flight_energy(at, station->second) : 0.0;
}

double LandingMargin::hover_energy(double seconds) const {
  return battery_->hover_energy(uav_, std::max(0.0, seconds));
}

double LandingMargin::work_energy(double seconds) const {
  return battery_->work_energy(uav_, std::max(0.0, seconds));
}

double LandingMargin::margin(const model::Vec3& at, double charge) const {
  return charge - reserve() - landing_energy(at);
}

bool LandingMargin::out_of_reach(const model::Vec3& at, double charge,
                                 const model::Vec3& target) const {
  return charge < flight_energy(at, target) + hover_energy(1.0);
}

MarginWalk LandingMargin::walk(const MarginState& state, std::span<const QueuedStep> steps) const {
  MarginWalk out;
  model::Vec3 at = state.position;
  double charge = state.charge;
  double time = state.time;
  bool landed = state.landed;
  double slack = std::numeric_limits<double>::infinity();
  auto floor_at = [&](double c) { slack = std::min(slack, c - reserve()); };
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const model::Step& step = steps[k].step;
    const check::Leg leg =
        check::leg_to(uav_, at, steps[k].place, time, charge, landed, step.start, *battery_);
    if (k == 0) out.lateness = std::max(0.0, leg.arrival - step.start);
    floor_at(leg.charge_at_arrival);
    if (step.kind == model::StepKind::recharge) {
      out.slack = slack;  // full again after it: the rest is the next plan's business
      return out;
    }
    charge = leg.charge_at_start;
    floor_at(charge);
    const double begin = std::max(step.start, leg.arrival);
    double duration = 0.0;
    switch (step.kind) {
      case model::StepKind::execute:
        duration = std::max(0.0, step.length - (k == 0 ? state.work_done : 0.0));
        charge -= work_energy(duration);
        break;
      case model::StepKind::pick_tool:
      case model::StepKind::drop_tool:
        duration = std::max(tool_handling_time_, step.end - step.start);
        charge -= hover_energy(duration);
        break;
      case model::StepKind::wait:
        duration = std::max(0.0, step.end - begin);
        if (step.station.empty()) charge -= hover_energy(duration);
        break;
      case model::StepKind::recharge:
        break;
    }
    floor_at(charge);
    time = begin + duration;
    at = steps[k].place;
    landed = step.kind == model::StepKind::wait && !step.station.empty();
  }
  // The queue ends here: an airborne UAV still has to reach a station above its reserve.
  out.slack = std::min(slack, landed ? charge - reserve() : margin(at, charge));
  return out;
}

MarginWalk LandingMargin::walk_after_detour(const MarginState& state, const model::Vec3& target,
                                            double hover_seconds,
                                            std::span<const QueuedStep> steps) const {
  MarginState there = state;
  there.position = target;
  there.landed = false;
  there.charge = state.charge - flight_energy(state.position, target);
  const double arrival_slack = there.charge - reserve();
  there.time =
      state.time + (uav_.speed > 0.0 ? model::distance(state.position, target) / uav_.speed : 0.0);
  there.charge -= hover_energy(hover_seconds);
  there.time += std::max(0.0, hover_seconds);
  MarginWalk out = walk(there, steps);
  out.slack = std::min({out.slack, arrival_slack, there.charge - reserve()});
  return out;
}

}  // namespace linecrew::agent
