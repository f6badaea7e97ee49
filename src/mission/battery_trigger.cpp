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

/// The point of the plan the UAV's report corresponds to. Working on a step, it is where the
/// plan has that much of the step's work done: an agent that continues work in progress while
/// the plan has it wait for its crew (or that starts a step a tick late) is ahead of (behind)
/// the clock, not short of energy. Otherwise it is now.
double MissionControl::Impl::plan_time_of(std::size_t i, const agent::Beacon& beacon,
                                          double now) const {
  const agent::TaskQueue* q = queue_of_report(i);
  if (!q || q->plan_version != uavs[i].issued.back().plan_version ||
      beacon.current_kind != "execute" || beacon.current_step < 0 ||
      static_cast<std::size_t>(beacon.current_step) >= q->steps.size())
    return now;
  const model::Step& step = q->steps[static_cast<std::size_t>(beacon.current_step)].step;
  if (step.kind != model::StepKind::execute) return now;
  return step.start + std::clamp(beacon.progress, 0.0, std::max(0.0, step.end - step.start));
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
