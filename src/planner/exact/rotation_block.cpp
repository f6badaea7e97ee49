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
