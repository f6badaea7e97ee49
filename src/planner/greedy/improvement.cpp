// Improvement: relocate local search. Each movable single-UAV task (crew 1, split none, no
// tool, not pinned, not a continuation) is removed and re-inserted at the best position of any
// UAV if that strictly lowers the estimated cost.
#include <algorithm>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;
using model::StepKind;

double Engine::relocatable_cost(const UavSched& u) const {
  // The per-UAV part of the estimated cost that a relocation can change.
  double cost = u.items.empty() ? 0.0 : weights_.travel_distance * u.items.back().dist_cum;
  for (const auto& it : u.items) {
    if (it.kind == StepKind::execute && it.last_piece && !it.anchored) {
      cost += completion_cost(tasks_[static_cast<std::size_t>(it.task)], it.end);
    }
  }
  return cost;
}

void Engine::improve() {
  // The same deadline as construction: the whole run shares one time limit.
  auto time_up = [&] { return deadline.passed(); };
  std::uint64_t iterations = 0;
  const std::uint64_t budget = options_.improvement_iterations;
  failed_relocation_.assign(tasks_.size(), FailedRelocation{});
  changed_at_.assign(uavs_.size(), 0);
  move_count_ = 0;
  bool improved = true;
  while (improved && iterations < budget && !time_up()) {
    improved = false;
    for (std::size_t ui = 0; ui < uavs_.size() && iterations < budget; ++ui) {
      for (std::size_t i = 0; i < uavs_[ui].items.size() && iterations < budget; ++i) {
        const UavSched& u = uavs_[ui];
        const Item& item = u.items[i];
        if (item.kind != StepKind::execute || item.anchored || item.pinned || !item.last_piece)
          continue;
        const TaskInfo& info = tasks_[static_cast<std::size_t>(item.task)];
        if (info.tool >= 0 || info.task->split != SplitPolicy::none || info.task->crew_size != 1)
          continue;
        if (i == 0 && u.current_priority > 0.0) continue;
        ++iterations;
        if ((iterations & 63) == 0 && time_up()) return;
        improved = try_relocate(ui, i) || improved;
      }
    }
  }
}

bool Engine::try_relocate(std::size_t ui, std::size_t i) {
  UavSched& u = uavs_[ui];
  const Item item = u.items[i];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(item.task)];
  // Only the UAVs changed since this task last failed to move can offer something better (the
  // rest would give the same costs against the same bar), unless its own UAV or the makespan
  // changed. Exact: the same moves are found, only sooner.
  FailedRelocation& failed = failed_relocation_[static_cast<std::size_t>(item.task)];
  const bool same =
      failed.valid && changed_at_[ui] <= failed.moves_at && failed.makespan == makespan_;
  if (same) {
    bool any = false;
    for (std::size_t vi = 0; vi < uavs_.size() && !any; ++vi)
      any = changed_at_[vi] > failed.moves_at;
    if (!any) return false;
  }
  const std::uint64_t seen = failed.moves_at;
  failed = {move_count_, makespan_, true};
  const std::vector<Item> backup = u.items;
  const std::uint64_t backup_version = u.items.version();
  // (Undone with the saved copy: the schedule is then the one of that version again.)
  const auto undo = [&] {
    u.items.edit() = backup;
    u.items.restore(backup_version);
  };
  const double before = relocatable_cost(u) + weights_.makespan * makespan_;
  u.items.edit_from(i).erase(u.items.begin() + static_cast<std::ptrdiff_t>(i));
  if (!resimulate(u, i)) {
    undo();
    return false;
  }
  const double saved_makespan = makespan_;
  refresh_makespan();
  // Gain of removing it: its own completion and type cost, the shift of later work, travel.
  const double gain = before - (relocatable_cost(u) + weights_.makespan * makespan_) +
                      weights_.type_cost * type_cost_of(u, *info.task, item.length);
  // Only strict improvements count, so the bar starts at the gain: pruning does the rest.
  Candidate best;
  best.cost = gain - 1e-6;
  for (std::size_t vi = 0; vi < uavs_.size(); ++vi) {
    if (same && changed_at_[vi] <= seen) continue;
    eval_single(item.task, static_cast<int>(vi), best, true);
  }
  if (best.uav >= 0) {
    commit(best);
    ++moves;
    ++move_count_;
    changed_at_[ui] = move_count_;
    changed_at_[static_cast<std::size_t>(best.uav)] = move_count_;
    failed.valid = false;
    return true;
  }
  undo();
  makespan_ = saved_makespan;
  return false;
}

}  // namespace linecrew::planner::greedy
