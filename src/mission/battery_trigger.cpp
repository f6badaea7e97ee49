// Mission control: the paper's battery trigger — the reported charge against the charge the
// plan in force expects.
#include <algorithm>
#include <cmath>

#include "mission_state.hpp"

namespace linecrew::mission {

double MissionControl::Impl::planned_charge(const UavTrack& track, double t) const {
  const auto& p = track.profile;
  if (p.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t <= p.front().first) return p.front().second;
  if (t >= p.back().first) return p.back().second;
  auto it =
      std::upper_bound(p.begin(), p.end(), t, [](double v, const auto& e) { return v < e.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  if (b.first - a.first <= kTol) return b.second;
  return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

/// The point of the plan the UAV's report corresponds to: the same charge is expected at the
/// same point of the plan, not at the same time. An agent continuing work in progress while the
/// plan has it wait for its crew, or leaving a step's place early, is ahead of the clock, not
/// short of energy. Working on step k: where the plan has that much of k's work done; flying
/// to k: where the plan has that much of the leg left; at k's place: now, within k's arrival and
/// end. Otherwise (idle, or a report of another queue): now.
double MissionControl::Impl::plan_time_of(std::size_t i, const agent::Beacon& beacon,
                                          double now) const {
  const UavTrack& track = uavs[i];
  const agent::TaskQueue* q = queue_of_report(i);
  if (!q || q->plan_version != track.issued.back().plan_version || beacon.current_step < 0 ||
      static_cast<std::size_t>(beacon.current_step) >= q->steps.size() ||
      q->steps.size() != track.legs.size())
    return now;
  const auto k = static_cast<std::size_t>(beacon.current_step);
  const UavTrack::Leg& leg = track.legs[k];
  const agent::QueuedStep& step = q->steps[k];
  if (beacon.current_kind == "execute" && beacon.progress > 0.0)
    return leg.start + std::clamp(beacon.progress, 0.0, std::max(0.0, leg.end - leg.start));
  const double speed = scenario.uavs[i].speed;
  const double left = model::distance(beacon.position, step.place);
  if (speed > 0.0 && left > 1.0)
    return std::clamp(leg.arrival - left / speed, leg.departure, leg.arrival);
  return std::clamp(now, leg.arrival, std::max(leg.arrival, leg.end));
}

/// The charge reported is short of the plan by more than the noise margin, and what the plan
/// still needs before its next recharge would cross the reserve.
void MissionControl::Impl::check_battery(std::size_t i, const agent::Beacon& beacon, double now) {
  UavTrack& track = uavs[i];
  const double at = plan_time_of(i, beacon, now);
  // Only airborne, within the plan's span: landed UAVs use nothing, and after its last step a
  // UAV flies to a station, which the plan does not describe.
  if (!have_plan || track.battery_checked_version == plan.version || track.profile.empty() ||
      beacon.landed || at > track.profile.back().first)
    return;
  const model::Uav& uav = scenario.uavs[i];
  const double expected = planned_charge(track, at);
  const double shortfall = expected - beacon.charge;
  if (!(shortfall > config.battery_margin * uav.battery.capacity)) return;
  const double factor = beacon.drain_factor / track.known_factor;
  double next_recharge = std::numeric_limits<double>::infinity();
  for (double e : track.recharge_ends)
    if (e > at) {
      next_recharge = e;
      break;
    }
  double lowest = beacon.charge;
  for (const auto& [t, c] : track.profile) {
    if (t < at || t > next_recharge) continue;
    lowest = std::min(lowest, beacon.charge - factor * (expected - c));
  }
  if (lowest >= uav.battery.reserve - kTol) return;
  track.battery_checked_version = plan.version;
  track.known_factor = beacon.drain_factor;  // the BMS reports its measured drain
  say(BatteryFault{now, uav.id, beacon.charge, expected});
  trigger(Trigger::battery_fault);
}

}  // namespace linecrew::mission
