// Runs of single-insertion positions ruled out together: the extremes of a few consecutive
// positions' bounds (InsertionBounds::Run), tested once per run against a task before any of
// its positions is visited. Exact: a run is skipped only where eval_single_at's own tests would
// rule out every variant at every one of its positions, so plans are the same byte for byte.
#include <algorithm>
#include <cmath>

#include "engine.hpp"

namespace linecrew::planner::greedy {

void Engine::position_runs(UavSched& u, std::size_t first) {
  u.bounds.runs.clear();
  if (!prune_insertions || !(battery_.recharge_seconds_per_charge(*u.uav) < kInf)) return;
  InsertionBounds::Run run;
  for (std::size_t j = first; j < u.items.size(); ++j) {
    if (u.bounds.at[j].in_place) continue;  // (scanned one by one: see bounded_at)
    extend_run(u, j, cursor_before(u, j), run);
  }
  if (run.end > run.begin) u.bounds.runs.push_back(run);
}

void Engine::extend_run(UavSched& u, std::size_t j, const Cursor& before, InsertionBounds::Run& r) {
  const std::size_t n = u.items.size();
  const std::vector<PositionBound>& at = u.bounds.at;
  const PositionBound& x = at[j];
  if (r.end == r.begin || r.end != j || r.next_recharge != x.next_recharge ||
      r.end - r.begin == InsertionBounds::kRunLength) {
    if (r.end > r.begin) u.bounds.runs.push_back(r);
    r = InsertionBounds::Run{};
    r.begin = j;
    r.next_recharge = x.next_recharge;
    r.first_time = before.time;
    const std::size_t k = x.next_recharge;
    r.clean_recharge = k < n && at[k].clean_recharge;
    if (r.clean_recharge) {
      r.recharge_span = u.items[k].end - u.items[k].start;
      r.slope_after = at[k + 1].slope_sum;
      r.weight_after = at[k + 1].delay_weight_plain;
      r.tolerance_after = at[k + 1].delay_tolerance_plain;
    }
    r.low = r.high = r.leg_low = r.leg_high = before.pos;
  }
  // The first recharge ahead shortened by what a full battery at j leaves (the flight into
  // the insertion taken as 0: run_loses adds what that may give). Only a clean one shortens.
  const double unshortened =
      x.recharge_before -
      (r.clean_recharge ? first_recharge_shortening(u, j, u.uav->battery.capacity - before.charge)
                        : 0.0);
  r.end = j + 1;
  r.last_time = before.time;
  r.least_recharge = std::min(r.least_recharge, x.recharge_before);
  r.least_weight_plain = std::min(r.least_weight_plain, x.delay_weight_plain);
  r.least_weight_any = std::min(r.least_weight_any, x.delay_weight_any);
  r.least_recharge_unshortened = std::min(r.least_recharge_unshortened, unshortened);
  r.least_recharge_past_slack =
      std::min(r.least_recharge_past_slack, unshortened - x.slack_to_recharge);
  r.most_recharge = std::max(r.most_recharge, x.recharge_before);
  r.most_gain_plain = std::max(r.most_gain_plain, x.gain_plain);
  r.most_energy_margin = std::max(r.most_energy_margin, x.energy_margin);
  r.most_tolerance_plain = std::max(r.most_tolerance_plain, x.delay_tolerance_plain);
  r.most_tolerance_any = std::max(r.most_tolerance_any, x.delay_tolerance_any);
  r.every_reaches_recharge = r.every_reaches_recharge && x.reaches_recharge;
  r.low = r.low.cwiseMin(before.pos);
  r.high = r.high.cwiseMax(before.pos);
  const model::Vec3& to = u.items[j].place;
  r.leg_low = r.leg_low.cwiseMin(before.pos).cwiseMin(to);
  r.leg_high = r.leg_high.cwiseMax(before.pos).cwiseMax(to);
  r.longest_leg = std::max(r.longest_leg, u.bounds.old_leg[j]);
}

namespace {
/// How far `p` lies from the box [low, high] (0 inside).
double box_distance(const model::Vec3& p, const model::Vec3& low, const model::Vec3& high) {
  return (low - p).cwiseMax(p - high).cwiseMax(0.0).norm();
}
}  // namespace

bool Engine::run_loses(const UavSched& u, const RunScan& scan, const InsertionBounds::Run& r,
                       double bar) const {
  if (!(bar < kInf)) return false;
  const model::Vec3& place = scan.info->task->slot_position(0);
  double credit = -1.0;  // (run_loses_by's, worked out once when first needed)
  if (run_loses_by(u, scan, r, bar, credit, 0.0, 0.0)) return true;
  // Again with the least detour of any of the run's legs (a leg no longer than the longest,
  // its ends in the box: a point h from the box adds at least sqrt(L^2 + 4h^2) - L to it) and
  // the least flight into the insertion.
  const double off_legs = box_distance(place, r.leg_low, r.leg_high);
  if (!(off_legs > 0.0)) return false;
  const double longest = r.longest_leg;
  const double detour = 4.0 * off_legs * off_legs /
                            (std::sqrt(longest * longest + 4.0 * off_legs * off_legs) + longest) *
                            (1.0 - 1e-9) -
                        1e-9 * (1.0 + longest + off_legs);
  if (!(detour > 0.0)) return false;
  return run_loses_by(u, scan, r, bar, credit, detour, box_distance(place, r.low, r.high));
}

bool Engine::run_loses_by(const UavSched& u, const RunScan& scan, const InsertionBounds::Run& r,
                          double bar, double& credit, double detour, double flight_in) const {
  // Each test below is one of plain_bound's or recharged_loses' with every quantity replaced
  // by its extreme over the run, on the side that weakens it, the distances by what they are
  // at least and twice their rounding margins: what it rules out, they rule out at every
  // position of the run.
  const TaskInfo& info = *scan.info;
  const double work = scan.work;
  const double arrival = info.task->arrival_time;
  const double margin = 2e-9 * std::max(1.0, std::abs(bar));
  const double detour_time = detour / u.uav->speed;
  const double flown = r.first_time + flight_in / u.uav->speed;
  const double travel = weights_.travel_distance * detour;
  // (Their slack grows with the UAV's time and the delay, here at their least: a test of a
  // delay less something passes the delay for the slack.)
  const auto beyond = [&](double excess, double tolerance, double delay) {
    return excess > tolerance + 2e-9 * std::max(1.0, r.last_time + delay);
  };
  const auto own = [&](double end) {
    return completion_cost(info, end) + weights_.makespan * std::max(0.0, end - makespan_);
  };
  // No variant delays the items there by less than the work and the detour.
  const double plain_delay = detour_time + work;
  if (beyond(plain_delay, r.most_tolerance_any, plain_delay)) return true;
  // The plain variant: its energy, its tolerance, its cost.
  const bool short_of_energy =
      scan.work_energy > r.most_energy_margin + 2e-9 * std::max(1.0, u.uav->battery.capacity);
  if (!short_of_energy && !beyond(plain_delay, r.most_tolerance_plain, plain_delay)) {
    const double plain = scan.type_cost + own(std::max(flown, arrival) + work) + travel +
                         plain_delay * r.least_weight_plain - margin;
    if (!(plain >= bar && loses(plain, r.most_gain_plain, bar))) return false;
  }
  // Every variant holding a recharge.
  const double delay = plain_delay + r.least_recharge;
  if (beyond(delay, r.most_tolerance_any, delay)) return true;
  double bound = scan.type_cost + own(std::max(flown + r.least_recharge, arrival) + work) + travel +
                 delay * r.least_weight_any - margin;
  double gain = r.most_gain_plain;
  if (r.clean_recharge && !r.every_reaches_recharge) {
    gain += r.recharge_span * r.slope_after;  // (shortened by at most its length)
  } else if (r.clean_recharge) {
    if (credit < 0.0) {
      // What the flight into the insertion may leave for the next recharge past the work's
      // energy (recharged_shortening), that flight at most the farthest from the task to the
      // run's box.
      const model::Vec3& place = info.task->slot_position(0);
      const model::Vec3 far = (place - r.low).cwiseAbs().cwiseMax((place - r.high).cwiseAbs());
      const double flight_left = std::max(0.0, home_energy(u, far.norm()) - scan.work_energy);
      credit = scan.seconds_per_charge * flight_left * (1 + 1e-9) +
               1e-9 * std::max(1.0, r.recharge_span);
    }
    // The delay reaches the recharge; what its shortening does not make up for goes on past
    // it (recharged_loses, past_recharge_missed).
    if (r.most_tolerance_any == kInf &&
        beyond(detour_time + work + r.least_recharge_past_slack - credit, r.tolerance_after,
               delay - r.least_recharge + r.most_recharge))
      return true;
    const double residual = detour_time + work + r.least_recharge_unshortened - credit;
    gain += std::max(0.0, -residual) * r.slope_after;
    if (residual > 0.0) bound += residual * r.weight_after;
  }
  return bound >= bar && loses(bound, gain, bar);
}

}  // namespace linecrew::planner::greedy
