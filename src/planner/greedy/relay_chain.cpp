// Relay chains inside a crew block (split relay): when a member's piece ends before the work
// does, the capable UAV that can be on station by the cut and work longest takes over exactly at
// the cut (offset and start continue, so start − offset is the block's origin for every piece)
// and the relieved member flies to recharge (the paper's Fig. 3). Cuts are taken in time order
// across slots. A cut is where the battery forces it, or — on a rotation — chosen earlier, so
// that members leave one at a time and are back, recharged, before they are needed again: with
// fewer than twice the crew's UAVs that is the only way to cover a long relay.
#include <algorithm>
#include <cmath>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

namespace {
/// Slack for bounds compared with values built from sums of legs (rounding, not modelling).
constexpr double kBoundSlack = 1e-6;
}  // namespace

bool Engine::run_relays(BlockBuild& b) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  Approach app;  // the relief's approach; its buffer reused from cut to cut
  for (int guard = 0; guard < 64 * b.slots; ++guard) {
    int k = -1;
    for (int j = 0; j < b.slots; ++j) {
      if (b.reached[static_cast<std::size_t>(j)] >= task.duration - kEps) continue;
      if (k < 0 || b.cut[static_cast<std::size_t>(j)] < b.cut[static_cast<std::size_t>(k)]) k = j;
    }
    if (k < 0) break;
    const double at = b.cut[static_cast<std::size_t>(k)];
    const double offset = b.reached[static_cast<std::size_t>(k)];
    const int leaving = b.member[static_cast<std::size_t>(k)];
    const int relief = best_relief(b, k, at, offset, leaving, app);
    if (relief < 0) {
      if (b.policy.delta > 0.0 && postpone_cut(b, k, leaving)) continue;
      for (const int ui : capable_uavs(b.task)) {
        if (ui == leaving) continue;
        const double a =
            earliest_arrival(uavs_[static_cast<std::size_t>(ui)], info, k, true, nullptr);
        if (std::isfinite(a) && a > at) b.lateness = std::min(b.lateness, a - at);
      }
      return false;
    }
    send_to_recharge(b, leaving, k);
    // The relief's approach does not depend on the leaving UAV's recharge.
    const double stint = b.policy.delta > 0.0 ? b.slots * b.policy.delta : 0.0;
    if (!place_piece(b, relief, k, at, offset, &app, stint)) return false;
    b.member[static_cast<std::size_t>(k)] = relief;
  }
  return true;
}

int Engine::best_relief(const BlockBuild& b, int k, double at, double offset, int leaving,
                        Approach& best_app) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  const double rem = task.duration - offset;
  int best = -1;
  double best_work = 0.0;
  for (const int ui : capable_uavs(b.task)) {
    if (ui == leaving) continue;
    // Busy past the cut (working another slot, or away recharging): it cannot be there.
    const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
    const Cursor c0 = cursor_before(u, u.items.size());
    if (c0.time > at + kEps) continue;
    // Bounds that cannot lose a winner: no approach beats the straight flight's distance and
    // arrival (a small slack covers rounding of sums of legs), nor the work of the most charge
    // it can bring (approach_charge_bound): a UAV that could not work a piece is not costed.
    const double direct = model::distance(c0.pos, task.slot_position(k));
    if (prune_insertions) {
      if (c0.time + direct / u.uav->speed > at + kEps + kBoundSlack) continue;
      const double most =
          std::min(rem, piece_capacity(u, info, k, approach_charge_bound(u, info, c0, direct, at)));
      if (!(most > kEps) || (most < task.min_fragment && most < rem)) continue;
      if (best >= 0 && most < best_work - 1e-9) continue;
      if (best >= 0 && most <= best_work + 1e-9 && direct - kBoundSlack >= best_app.distance)
        continue;
    }
    ++nodes;
    const Approach& app = best_approach(u, b.task, k, at, offset);
    if (app.items.empty()) continue;
    const double w = std::min(rem, piece_capacity(u, info, k, app.charge_start));
    if (!(w > kEps) || (w < task.min_fragment && w < rem)) continue;
    if (w > best_work + 1e-9 ||
        (std::abs(w - best_work) <= 1e-9 && best >= 0 && app.distance < best_app.distance)) {
      best = ui;
      best_work = w;
      best_app = app;
    }
  }
  return best;
}

double Engine::approach_charge_bound(const UavSched& u, const TaskInfo& info, const Cursor& c0,
                                     double direct, double at) const {
  const model::Uav& v = *u.uav;
  if (info.tool >= 0) return v.battery.capacity;  // (a tool detour is not bounded here)
  // A recharge on the way ends no sooner than the straight flight plus a recharge from the
  // charge held now (never shorter from a lower charge); without one, every approach flies at
  // least the straight distance (flight energy monotone and subadditive in distance).
  const double flight = direct / v.speed;
  if (c0.time + flight + battery_.recharge_duration(v, c0.charge) <= at + kEps + kBoundSlack)
    return v.battery.capacity;
  return std::min(v.battery.capacity, c0.charge - battery_.travel_energy(v, flight) + 1e-9);
}

void Engine::send_to_recharge(BlockBuild& b, int leaving, int k) {
  const auto& task = *tasks_[static_cast<std::size_t>(b.task)].task;
  UavSched& old = uavs_[static_cast<std::size_t>(leaving)];
  int station = -1;
  nearest_station_dist(task.slot_position(k), &station);
  if (station < 0) return;
  Item rc;
  rc.kind = StepKind::recharge;
  rc.station = station;
  Cursor c = cursor_before(old, old.items.size());
  if (advance(old, c, rc)) {
    old.items.edit_from(old.items.size()).push_back(rc);
    b.extra_dist +=
        model::distance(task.slot_position(k), stations_[static_cast<std::size_t>(station)]);
  }
}

bool Engine::postpone_cut(BlockBuild& b, int k, int leaving) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto ks = static_cast<std::size_t>(k);
  const double at = b.cut[ks];
  const double rest = info.task->duration - b.reached[ks];
  const double limit = std::min(b.forced[ks], at + rest);
  if (!(limit > at + kEps)) return false;
  double next = kInf;  // the earliest a relief can be at the viewpoint after `at`
  for (const int ui : capable_uavs(b.task)) {
    if (ui == leaving) continue;
    for (const bool recharge_first : {false, true}) {
      const double a =
          earliest_arrival(uavs_[static_cast<std::size_t>(ui)], info, k, recharge_first, nullptr);
      if (a > at + 1e-6 && a < next) next = a;
    }
  }
  const double until = std::min(limit, next);
  if (!(until < kInf) || !(until > at)) return false;
  // The member's current piece is the last item of its schedule: work on until then.
  UavSched& u = uavs_[static_cast<std::size_t>(leaving)];
  const Item& piece = u.items.back();
  if (piece.kind != StepKind::execute || piece.task != b.task || piece.slot != k) return false;
  const double extra = until - at;
  const std::size_t last = u.items.size() - 1;
  u.items.edit_from(last).back().length += extra;
  if (!resimulate(u, last)) {
    u.items.edit_from(last).back().length -= extra;
    resimulate(u, last);
    return false;
  }
  b.type_cost += type_cost_of(u, *info.task, extra);
  b.cut[ks] = until;
  b.reached[ks] += extra;
  return true;
}

namespace {
/// Slot k's place in the order the first members leave: least endurance first.
int leaving_rank(int slots, int k, const std::vector<double>& limits) {
  int rank = 0;
  const auto ks = static_cast<std::size_t>(k);
  for (int j = 0; j < slots; ++j) {
    const auto js = static_cast<std::size_t>(j);
    if (limits[js] < limits[ks] || (limits[js] == limits[ks] && j < k)) ++rank;
  }
  return rank;
}
}  // namespace

double Engine::first_stint(const BlockBuild& b, int k, const std::vector<double>& limits) const {
  if (!(b.policy.delta > 0.0)) return 0.0;
  // The member with the least endurance leaves first, then the next: cuts delta apart.
  const int rank = leaving_rank(b.slots, k, limits);
  if (b.policy.fitted) return b.phase + rank * b.policy.delta;
  return (rank + 1) * b.policy.delta;
}

bool Engine::fit_phase(BlockBuild& b, const std::vector<double>& limits) const {
  // With s spares, the member of rank r >= s is relieved by the one cut s ranks before it,
  // back from its recharge s * spacing later at the soonest: its first stint is at least
  // phase + r * spacing. The latest phase that every first member's charge allows leaves the
  // spares the longest rest before their turn.
  const double spacing = std::max(b.policy.delta, b.policy.spacing);
  b.phase = b.policy.delta;
  for (int k = 0; k < b.slots; ++k) {
    const int rank = leaving_rank(b.slots, k, limits);
    b.phase = std::min(b.phase, limits[static_cast<std::size_t>(k)] - rank * spacing);
  }
  const double shortest =
      std::max(tasks_[static_cast<std::size_t>(b.task)].task->min_fragment, 1.0);
  return b.phase >= shortest;
}

double Engine::rotation_away(int t) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  double away = 0.0;
  for (const auto& u : uavs_) {
    if (!capable(u, info)) continue;
    const model::Uav& v = *u.uav;
    const double home = info.home_dist[0];
    const double low = v.battery.reserve + home_energy(u, home);
    away = std::max(away, 2.0 * home / v.speed + battery_.recharge_duration(v, low));
  }
  return away;
}

std::vector<double> Engine::rotation_deltas(int t, int slots, double away) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  int capable_count = 0;
  double work = kInf;  // the shortest stint any capable UAV can do on a full battery
  for (const auto& u : uavs_) {
    if (!capable(u, info)) continue;
    ++capable_count;
    work = std::min(work, piece_capacity(u, info, 0, u.uav->battery.capacity));
  }
  std::vector<double> deltas;
  if (capable_count <= slots || !(work < kInf) || !(work > 0.0)) return deltas;
  // Steady rotation: one cut every delta, each UAV's turn every `capable` cuts, so a relieved
  // member is back in time when capable · delta >= slots · delta + away.
  const double steady = away / (capable_count - slots);
  const double hi = work / slots;
  // (A hair above steady, for rounding: 1 % above it missed relays whose visits allow barely
  // more than the steady turn.)
  const double lo = std::max({steady * 1.0001, info.task->min_fragment, 1.0});
  const int steps = 6;
  for (int i = 0; i <= steps; ++i) {
    const double d =
        lo < hi ? hi * std::pow(lo / hi, static_cast<double>(i) / steps) : hi * (1.0 - 0.15 * i);
    if (d >= std::max(info.task->min_fragment, 1.0)) deltas.push_back(d);
  }
  return deltas;
}

}  // namespace linecrew::planner::greedy
