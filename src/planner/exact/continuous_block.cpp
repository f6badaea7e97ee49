// None / relay blocks built from relay chains with battery cuts (BlockKind::chains), the
// origin fixed point shared with rotation blocks, and the block's cost increment.
#include <algorithm>
#include <cmath>

#include "search.hpp"

namespace linecrew::planner::exact {

bool Search::simulate(const BlockSpec& block, const Level& level, SimResult& out, bool record) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(block.task)];
  if (info.kind == BlockKind::fragment) return simulate_fragment(block, level, out, record);
  const bool rotation = info.kind == BlockKind::rotation;
  if (rotation && !rotation_static_ok(block, level)) return false;
  // The least origin x ≥ arrival − done at which every member arrives in time: a fixed point.
  double x = info.task->arrival_time - info.done;
  bool converged = false;
  bool shape_bad = false;
  for (int iter = 0; iter < 400; ++iter) {
    const double need = rotation ? run_rotation(block, level, x, out, false)
                                 : run_chains(block, level, x, out, false, shape_bad);
    if (std::isnan(need)) return false;
    if (need <= x + 1e-9) {
      converged = true;
      break;
    }
    x = need;
  }
  if (!converged || shape_bad) return false;
  if (record) {
    if (rotation) {
      run_rotation(block, level, x, out, true);
    } else {
      run_chains(block, level, x, out, true, shape_bad);
    }
  }
  out.filled = block.count;
  finish_cost(block, out);
  return true;
}

double Search::run_chains(const BlockSpec& block, const Level& level, double x, SimResult& out,
                          bool record, bool& shape_bad) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(block.task)];
  std::array<int, 32> local_of;
  local_of.fill(-1);
  out.reset();
  shape_bad = false;
  double need = x;
  for (int p = 0; p < block.count; ++p) {
    const ChainRef& chain = level.chains[block.picks[p].chain];
    double off = info.done;
    for (std::uint32_t i = 0; i < chain.count; ++i) {
      const Member& member = level.members[chain.first + i];
      if (!chain_member(block, member, block.picks[p].slot, i + 1 == chain.count, x, off, need, out,
                        local_of, record, shape_bad))
        return std::nan("");
      if (shape_bad) break;
    }
  }
  return need;
}

bool Search::chain_member(const BlockSpec& block, const Member& member, int slot, bool last,
                          double x, double& off, double& need, SimResult& out,
                          std::array<int, 32>& local_of, bool record, bool& shape_bad) {
  const int t = block.task;
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const model::Task& task = *info.task;
  const int u = member.uav;
  const model::Uav& uav = *uavs_[u].uav;
  const bool again = local_of[static_cast<std::size_t>(u)] >= 0;
  const auto li = static_cast<std::size_t>(local_slot(out, local_of, u));
  Cursor& c = out.cursor[li];
  std::vector<model::Step>* steps = record ? &steps_[static_cast<std::size_t>(u)] : nullptr;
  // A reappearing member recharges at the station nearest the viewpoint it left.
  const int station = again ? info.slot_station[static_cast<std::size_t>(slot)] : member.station;
  bool any = false;
  if (!prefix(u, c, station, info.tool, steps, out.dist, any, !again)) return false;
  auto& first = out.first_state[li];
  if (any && first == 0) first = 2;
  if (first == 0) {
    first = current_task_[static_cast<std::size_t>(u)] == t && uavs_[u].state->current_slot == slot
                ? 1
                : 2;
  }
  const Vec3& vp = info.slots[static_cast<std::size_t>(slot)];
  const double start = x + off;
  double charge = 0.0;
  double arrival = 0.0;
  if (!go(u, c, vp, start, uav.battery.reserve, out.dist, charge, arrival)) return false;
  need = std::max(need, arrival - off);
  const double rest = task.duration - off;
  double length = rest;
  if (!last) {
    // Battery cut: work until just the charge to land at the nearest station above reserve.
    if (info.slot_station[static_cast<std::size_t>(slot)] < 0) return false;
    const double spare = charge - uav.battery.reserve - home_energy(u, vp);
    length = spare > 0.0 ? battery_.work_seconds_for(uav, spare) : 0.0;
    if (length <= check::kTolerance || length < task.min_fragment - kEps) return false;
    if (length >= rest - kEps) {
      shape_bad = true;  // this member could finish alone: no cut at the converged origin
      length = rest;
    }
  }
  const double end_charge = charge - battery_.work_energy(uav, length);
  if (end_charge < uav.battery.reserve + home_energy(u, vp) - kEps) return false;
  work_piece(u, c, info, t, slot, off, length, start, end_charge, out, steps);
  off += length;
  return true;
}

void Search::finish_cost(const BlockSpec& block, SimResult& out) const {
  // Cost increments, mirroring check::evaluate term by term.
  const model::Task& task = *tasks_[static_cast<std::size_t>(block.task)].task;
  const double remaining = tasks_[static_cast<std::size_t>(block.task)].remaining;
  const double completion = out.end;
  double cost = weights_.travel_distance * out.dist + weights_.type_cost * out.type_cost;
  cost +=
      weights_.weighted_completion * task.priority * std::max(0.0, completion - task.arrival_time);
  if (task.deadline)
    cost += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
  if (!task.hard_crew) {
    const int unfilled = std::max(0, task.crew_size - out.filled);
    cost += weights_.crew_shortfall * task.priority * unfilled * remaining;
  }
  out.mask = 0;
  for (int i = 0; i < out.count; ++i) {
    const auto u = static_cast<std::size_t>(out.uav[static_cast<std::size_t>(i)]);
    if (!cursors_[u].used && interruption_[u] && out.first_state[static_cast<std::size_t>(i)] != 1)
      cost += *interruption_[u];
    out.mask |= 1u << u;
  }
  out.cost = cost;
}

}  // namespace linecrew::planner::exact
