// Relay blocks with early cuts and member rotation (BlockKind::rotation): every slot is a chain
// whose members end on a grid of cut points (done + k · remaining / G); a UAV may serve several
// slots at different times, recharging at the station nearest the viewpoint it leaves.
#include <algorithm>
#include <cmath>

#include "search.hpp"

namespace linecrew::planner::exact {
namespace {

struct Stint {
  int uav = -1;
  int slot = 0;
  int station = -1;
  int begin = 0;  ///< grid index
  int end = 0;
};

int stints_of(const BlockSpec& block, const Level& level, int grid, std::array<Stint, 64>& out) {
  int n = 0;
  for (int p = 0; p < block.count; ++p) {
    const ChainRef& chain = level.chains[block.picks[p].chain];
    int begin = 0;
    for (std::uint32_t i = 0; i < chain.count && n < 64; ++i) {
      const Member& m = level.members[chain.first + i];
      const int end = i + 1 == chain.count ? grid : m.cut;
      out[static_cast<std::size_t>(n++)] = {m.uav, block.picks[p].slot, m.station, begin, end};
      begin = end;
    }
  }
  // Time order (grid offsets do not depend on the origin), then slot.
  std::sort(out.begin(), out.begin() + n, [](const Stint& a, const Stint& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.slot < b.slot;
  });
  return n;
}

}  // namespace

double Search::grid_offset(const TaskInfo& info, int cut) const {
  const int grid = std::max(2, exact_.relay_grid);
  if (cut >= grid) return info.task->duration;
  return info.done + info.remaining * static_cast<double>(cut) / static_cast<double>(grid);
}

void Search::setup_rotation(TaskInfo& info) const {
  const std::size_t n = uavs_.size();
  const std::size_t slots = info.slots.size();
  info.sortie.assign(n, std::vector<double>(slots, 0.0));
  info.away.assign(n, std::vector<double>(slots, kInf));
  for (int u : info.capable) {
    const model::Uav& uav = *uavs_[u].uav;
    const double least_recharge =
        constant_rate_ ? battery_.recharge_duration(uav, uav.battery.capacity) : 0.0;
    for (std::size_t k = 0; k < slots; ++k) {
      info.sortie[static_cast<std::size_t>(u)][k] = longest_sortie(u, info.slots[k]);
      const int station = info.slot_station[k];
      if (station < 0) continue;
      const Vec3& st = stations_[static_cast<std::size_t>(station)];
      // Least time away from slot k before a piece at any slot (back at the nearest one).
      double back = kInf;
      for (const auto& vp : info.slots) back = std::min(back, tt(u, st, vp));
      info.away[static_cast<std::size_t>(u)][k] = tt(u, info.slots[k], st) + least_recharge + back;
    }
  }
}

bool Search::rotation_member_ok(const TaskInfo& info, const std::array<Member, 16>& chain, int size,
                                int from, int to) const {
  const int u = chain[static_cast<std::size_t>(size)].uav;
  const double length = grid_offset(info, to) - grid_offset(info, from);
  double best_sortie = 0.0;
  double least_away = kInf;
  for (std::size_t k = 0; k < info.slots.size(); ++k) {
    best_sortie = std::max(best_sortie, info.sortie[static_cast<std::size_t>(u)][k]);
    least_away = std::min(least_away, info.away[static_cast<std::size_t>(u)][k]);
  }
  if (length > best_sortie + kEps) return false;
  for (int i = size - 1; i >= 0; --i) {
    if (chain[static_cast<std::size_t>(i)].uav != u) continue;
    return grid_offset(info, from) - grid_offset(info, chain[static_cast<std::size_t>(i)].cut) >=
           least_away - kEps;
  }
  return true;
}

bool Search::rotation_compatible(const TaskInfo& info, const Level& level, const Pick& a,
                                 const Pick& b) const {
  const ChainRef& ca = level.chains[a.chain];
  const ChainRef& cb = level.chains[b.chain];
  if (!(ca.mask & cb.mask)) return true;
  const int grid = std::max(2, exact_.relay_grid);
  int begin_a = 0;
  for (std::uint32_t i = 0; i < ca.count; ++i) {
    const Member& ma = level.members[ca.first + i];
    const int end_a = i + 1 == ca.count ? grid : ma.cut;
    int begin_b = 0;
    for (std::uint32_t j = 0; j < cb.count; ++j) {
      const Member& mb = level.members[cb.first + j];
      const int end_b = j + 1 == cb.count ? grid : mb.cut;
      if (ma.uav == mb.uav) {
        const auto u = static_cast<std::size_t>(ma.uav);
        const bool a_first = begin_a < begin_b;
        const double gap = a_first ? grid_offset(info, begin_b) - grid_offset(info, end_a)
                                   : grid_offset(info, begin_a) - grid_offset(info, end_b);
        const double away = info.away[u][static_cast<std::size_t>(a_first ? a.slot : b.slot)];
        if (gap < away - kEps) return false;
      }
      begin_b = end_b;
    }
    begin_a = end_a;
  }
  return true;
}

bool Search::rotation_possible(int t) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  Level level;
  enumerate_chains(t, level);
  const int needed = info.task->hard_crew ? info.task->crew_size : 1;
  std::array<Pick, 32> picks{};
  long budget = 2'000'000;  // past it, assume some block exists
  auto rec = [&](auto& self, int slot, int count) -> bool {
    if (--budget < 0) return true;
    if (count == needed) {
      const BlockSpec block{t, picks.data(), count, 0};
      return rotation_static_ok(block, level);
    }
    if (slot >= info.task->crew_size) return false;
    for (std::uint32_t ch = 0; ch < level.chains.size(); ++ch) {
      const Pick pick{slot, ch};
      bool fits = true;
      for (int p = 0; p < count && fits; ++p)
        fits = rotation_compatible(info, level, picks[static_cast<std::size_t>(p)], pick);
      if (!fits) continue;
      picks[static_cast<std::size_t>(count)] = pick;
      if (self(self, slot + 1, count + 1)) return true;
    }
    return !info.task->hard_crew && self(self, slot + 1, count);  // soft: this slot unfilled
  };
  return rec(rec, 0, 0);
}

bool Search::rotation_static_ok(const BlockSpec& block, const Level& level) const {
  // Necessary conditions checked before any simulation: a UAV's stints do not overlap and leave
  // room for the flight to the station, a recharge and the flight back; only a UAV's first
  // stint of the block may carry a chosen recharge (the others recharge at the nearest station).
  const TaskInfo& info = tasks_[static_cast<std::size_t>(block.task)];
  std::array<Stint, 64> stints;
  const int n = stints_of(block, level, std::max(2, exact_.relay_grid), stints);
  std::uint32_t seen = 0;
  for (int i = 0; i < n; ++i) {
    const Stint& s = stints[static_cast<std::size_t>(i)];
    const std::uint32_t bit = 1u << s.uav;
    if (!(seen & bit)) {
      seen |= bit;
      continue;
    }
    if (s.station >= 0) return false;  // the canonical form has no choice here
    const Stint* prev = nullptr;
    for (int j = 0; j < i; ++j) {
      if (stints[static_cast<std::size_t>(j)].uav == s.uav)
        prev = &stints[static_cast<std::size_t>(j)];
    }
    const Vec3& from = info.slots[static_cast<std::size_t>(prev->slot)];
    const int station = info.slot_station[static_cast<std::size_t>(prev->slot)];
    if (station < 0) return false;
    const Vec3& st = stations_[static_cast<std::size_t>(station)];
    const model::Uav& uav = *uavs_[s.uav].uav;
    const double least_recharge =
        constant_rate_ ? battery_.recharge_duration(uav, uav.battery.capacity) : 0.0;
    const double gap = grid_offset(info, s.begin) - grid_offset(info, prev->end);
    const double away = tt(s.uav, from, st) + least_recharge +
                        tt(s.uav, st, info.slots[static_cast<std::size_t>(s.slot)]);
    if (gap < away - kEps) return false;
  }
  return true;
}

double Search::run_rotation(const BlockSpec& block, const Level& level, double x, SimResult& out,
                            bool record) {
  const int t = block.task;
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const model::Task& task = *info.task;
  const int grid = std::max(2, exact_.relay_grid);
  std::array<Stint, 64> stints;
  const int n = stints_of(block, level, grid, stints);
  std::array<int, 32> local_of;
  local_of.fill(-1);
  out.reset();
  double need = x;
  for (int i = 0; i < n; ++i) {
    const Stint& s = stints[static_cast<std::size_t>(i)];
    const int u = s.uav;
    const model::Uav& uav = *uavs_[u].uav;
    const bool again = local_of[static_cast<std::size_t>(u)] >= 0;
    const auto li = static_cast<std::size_t>(local_slot(out, local_of, u));
    Cursor& c = out.cursor[li];
    std::vector<model::Step>* steps = record ? &steps_[static_cast<std::size_t>(u)] : nullptr;
    const int station = again ? nearest_station(c.pos) : s.station;
    bool any = false;
    if (!prefix(u, c, station, info.tool, steps, out.dist, any, !again)) return std::nan("");
    auto& first = out.first_state[li];
    if (first == 0) {
      first = !any && current_task_[static_cast<std::size_t>(u)] == t &&
                      uavs_[u].state->current_slot == s.slot
                  ? 1
                  : 2;
    }
    const double off = grid_offset(info, s.begin);
    const double length = grid_offset(info, s.end) - off;
    const Vec3& vp = info.slots[static_cast<std::size_t>(s.slot)];
    const double start = x + off;
    double charge = 0.0;
    double arrival = 0.0;
    if (!go(u, c, vp, start, uav.battery.reserve, out.dist, charge, arrival)) return std::nan("");
    // Back from its recharge too late: the gap to its previous stint does not grow with x.
    if (again && arrival > start + kEps) return std::nan("");
    need = std::max(need, arrival - off);
    if (length <= check::kTolerance) return std::nan("");
    if (s.end < grid && length < task.min_fragment - kEps) return std::nan("");
    const double end_charge = charge - battery_.work_energy(uav, length);
    if (end_charge < uav.battery.reserve + home_energy(u, vp) - kEps) return std::nan("");
    work_piece(u, c, info, t, s.slot, off, length, start, end_charge, out, steps);
  }
  return need;
}

}  // namespace linecrew::planner::exact
