// The children of a node, per construction: relay chains (one per slot, disjoint UAVs), rotation
// chains (grid cuts, UAVs shared across slots at different times), fragment teams.
#include <algorithm>

#include "search.hpp"

namespace linecrew::planner::exact {

void Search::member_options(int t, int u, bool again, std::array<int, 34>& options, int& n) const {
  (void)t;
  n = 0;
  if (again) {
    options[static_cast<std::size_t>(n++)] = -2;  // forced recharge, nearest station
    return;
  }
  const Cursor& c = cursors_[static_cast<std::size_t>(u)];
  if (!c.emergency) options[static_cast<std::size_t>(n++)] = -1;
  const bool full = c.charge >= uavs_[u].uav->battery.capacity - check::kTolerance;
  if (!full || exact_.recharge_when_full || c.emergency) {
    for (std::size_t s = 0; s < stations_.size() && n < 34; ++s)
      options[static_cast<std::size_t>(n++)] = static_cast<int>(s);
  }
}

void Search::enumerate_chain_rec(int t, std::array<Member, 16>& chain, int size, int cap,
                                 Level& level) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  if (size >= cap) return;
  const bool rotation = info.kind == BlockKind::rotation;
  const int grid = std::max(2, exact_.relay_grid);
  const int prev_cut = size > 0 ? chain[static_cast<std::size_t>(size - 1)].cut : 0;
  for (int u : info.capable) {
    if (size > 0 && chain[static_cast<std::size_t>(size - 1)].uav == u) continue;
    bool again = false;
    for (int i = 0; i < size; ++i) again = again || chain[static_cast<std::size_t>(i)].uav == u;
    std::array<int, 34> options{};
    int n_options = 0;
    member_options(t, u, again, options, n_options);
    for (int o = 0; o < n_options; ++o) {
      Member& m = chain[static_cast<std::size_t>(size)];
      m = {u, options[static_cast<std::size_t>(o)], rotation ? grid : -1};
      if (rotation && !rotation_member_ok(info, chain, size, prev_cut, grid)) {
        // Cannot end the work here; it may still hand over at an earlier grid point.
        for (int cut = prev_cut + 1; cut < grid; ++cut) {
          chain[static_cast<std::size_t>(size)].cut = cut;
          if (rotation_member_ok(info, chain, size, prev_cut, cut))
            enumerate_chain_rec(t, chain, size + 1, cap, level);
        }
        continue;
      }
      ChainRef ref;
      ref.first = static_cast<std::uint32_t>(level.members.size());
      ref.count = static_cast<std::uint32_t>(size + 1);
      for (int i = 0; i <= size; ++i) {
        level.members.push_back(chain[static_cast<std::size_t>(i)]);
        ref.mask |= 1u << chain[static_cast<std::size_t>(i)].uav;
      }
      level.chains.push_back(ref);
      if (!rotation) {
        enumerate_chain_rec(t, chain, size + 1, cap, level);
        continue;
      }
      // Rotation chains: this member ends at a later grid point, the next one takes over.
      for (int cut = prev_cut + 1; cut < grid; ++cut) {
        chain[static_cast<std::size_t>(size)].cut = cut;
        if (rotation_member_ok(info, chain, size, prev_cut, cut))
          enumerate_chain_rec(t, chain, size + 1, cap, level);
      }
    }
  }
}

void Search::enumerate_chains(int t, Level& level) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const int cap = info.kind == BlockKind::fragment ? 1 : fragment_cap(info);
  std::array<Member, 16> chain{};
  enumerate_chain_rec(t, chain, 0, cap, level);
}

bool Search::symmetric_duplicate(std::uint32_t used) const {
  // Among interchangeable UAVs, use the earlier one first.
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    const int twin = uavs_[u].twin;
    if (twin < 0) continue;
    const bool u_used = cursors_[u].used || (used & (1u << u));
    const bool twin_used = cursors_[static_cast<std::size_t>(twin)].used || (used & (1u << twin));
    if (u_used && !twin_used) return true;
  }
  return false;
}

void Search::emit_block(int t, const Pick* picks, int count, int team_size, std::uint32_t used,
                        Level& level) {
  if (abort_) return;
  if (last_task_ > t && (used & last_mask_) == 0) return;  // partial-order reduction
  if (symmetric_duplicate(used)) return;
  ++stats_.blocks_simulated;
  if ((stats_.blocks_simulated & 63) == 0 && work_limit_hit()) return;
  const BlockSpec block{t, picks, count, team_size};
  if (!simulate(block, level, sim_, false)) return;
  if (level.children.size() >= kMaxChildren) {
    abort_ = true;  // too many children to expand this node completely
    stats_.limit_hit = true;
    return;
  }
  Child child;
  child.task = t;
  child.team_size = team_size;
  child.mask = sim_.mask;
  child.cost = sim_.cost;
  child.end = sim_.end;
  child.pick_first = static_cast<std::uint32_t>(level.picks.size());
  child.pick_count = static_cast<std::uint32_t>(count);
  level.picks.insert(level.picks.end(), picks, picks + count);
  child.cursor_first = static_cast<std::uint32_t>(level.cursors.size());
  child.cursor_count = static_cast<std::uint32_t>(sim_.count);
  for (int i = 0; i < sim_.count; ++i)
    level.cursors.emplace_back(sim_.uav[static_cast<std::size_t>(i)],
                               sim_.cursor[static_cast<std::size_t>(i)]);
  level.children.push_back(child);
}

namespace {

/// Slot sets a block may fill: every slot (hard crew) or every non-empty subset (soft); with
/// interchangeable slots, only the first k slots for each size k.
std::vector<std::uint32_t> slot_sets(const model::Task& task, bool symmetric) {
  std::vector<std::uint32_t> sets;
  const int crew = task.crew_size;
  if (crew <= 0 || crew > 31) return sets;
  const std::uint32_t all = (1u << crew) - 1;
  if (task.hard_crew) return {all};
  for (std::uint32_t m = 1; m <= all; ++m) {
    if (symmetric && (m & (m + 1)) != 0) continue;  // not of the form 0..k-1
    sets.push_back(m);
  }
  return sets;
}

}  // namespace

void Search::enumerate_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                              Level& level) {
  switch (tasks_[static_cast<std::size_t>(t)].kind) {
    case BlockKind::chains:
      enumerate_chain_blocks(t, chain_begin, chain_end, level, true);
      break;
    case BlockKind::rotation:
      enumerate_chain_blocks(t, chain_begin, chain_end, level, false);
      break;
    case BlockKind::fragment:
      enumerate_fragment_blocks(t, chain_begin, chain_end, level);
      break;
  }
}

void Search::enumerate_chain_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                                    Level& level, bool disjoint) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const bool symmetric = info.same_viewpoints && !info.in_progress;
  // Chains grouped by their UAV set, so each slot only visits groups disjoint from the UAVs
  // already chosen (the order of chains within a group is kept).
  std::stable_sort(level.chains.begin() + chain_begin, level.chains.begin() + chain_end,
                   [](const ChainRef& a, const ChainRef& b) { return a.mask < b.mask; });
  groups_.clear();
  for (std::uint32_t ch = chain_begin; ch < chain_end; ++ch) {
    if (groups_.empty() || groups_.back().mask != level.chains[ch].mask)
      groups_.push_back({level.chains[ch].mask, ch, ch});
    groups_.back().end = ch + 1;
  }
  std::array<Pick, 32> picks{};
  const int crew = info.task->crew_size;
  auto assign = [&](auto& self, std::uint32_t slots, int next, int count, std::uint32_t used,
                    std::uint32_t min_chain) -> void {
    while (next < crew && !(slots & (1u << next))) ++next;
    if (abort_) return;
    if (next >= crew) {
      emit_block(t, picks.data(), count, 0, used, level);
      return;
    }
    for (const Group& group : groups_) {
      if (disjoint && (used & group.mask)) continue;
      for (std::uint32_t ch = std::max(group.begin, min_chain); ch < group.end; ++ch) {
        const Pick pick{next, ch};
        bool fits = true;
        for (int p = 0; p < count && fits && !disjoint; ++p)
          fits = rotation_compatible(info, level, picks[static_cast<std::size_t>(p)], pick);
        if (!fits) continue;
        picks[static_cast<std::size_t>(count)] = pick;
        self(self, slots, next + 1, count + 1, used | group.mask, symmetric ? ch + 1 : 0);
      }
    }
  };
  for (std::uint32_t slots : slot_sets(*info.task, symmetric)) assign(assign, slots, 0, 0, 0u, 0);
}

void Search::enumerate_fragment_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                                       Level& level) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const bool symmetric = info.same_viewpoints && !info.in_progress;
  const int max_teams = std::max(1, exact_.max_fragment_teams);
  std::array<Pick, 32> picks{};
  std::array<int, 32> slot_list{};
  for (std::uint32_t slots : slot_sets(*info.task, symmetric)) {
    int k = 0;
    for (int s = 0; s < info.task->crew_size; ++s) {
      if (slots & (1u << s)) slot_list[static_cast<std::size_t>(k++)] = s;
    }
    // Members of team j fill picks [j·k, (j+1)·k); teams ordered by their first member's chain.
    auto fill = [&](auto& self, int count, std::uint32_t used, std::uint32_t team_min,
                    std::uint32_t member_min) -> void {
      if (abort_) return;
      const int m = count % k;
      if (m == 0 && count > 0) {
        emit_block(t, picks.data(), count, k, used, level);
        if (count / k >= max_teams || count + k > 32) return;
      }
      const std::uint32_t from = m == 0 ? team_min : (symmetric ? member_min : chain_begin);
      for (std::uint32_t ch = std::max(from, chain_begin); ch < chain_end; ++ch) {
        const std::uint32_t mask = level.chains[ch].mask;
        if (used & mask) continue;
        picks[static_cast<std::size_t>(count)] = {slot_list[static_cast<std::size_t>(m)], ch};
        self(self, count + 1, used | mask, m == 0 ? ch + 1 : team_min, ch + 1);
      }
    };
    fill(fill, 0, 0u, chain_begin, chain_begin);
  }
}

}  // namespace linecrew::planner::exact
