// Planning from the fleet's actual state: stranded UAVs recharge first, work in progress
// continues; and, for repair, loading the part of a previous plan that is still ahead.
#include <algorithm>
#include <unordered_map>

#include "engine.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;
using model::StepKind;

void Engine::seed_state() {
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    UavSched& u = uavs_[ui];
    if (!u.usable) continue;
    if (seed_emergency(u)) continue;
    seed_continuation(u);
  }
  refresh_makespan();
  seed_held_work();
}

bool Engine::seed_emergency(UavSched& u) {
  const model::Uav& v = *u.uav;
  int station = -1;
  const double home = nearest_station_dist(u.initial.pos, &station);
  const bool low = u.initial.charge < v.battery.reserve + home_energy(u, home) + kEps;
  if (!low) return false;
  // Battery fault or low charge: recharge first; work in progress is interrupted (J3).
  // Airborne and unable to land above reserve, it may use the reserve on the way (as the
  // validator allows for a first step).
  if (!u.initial.landed) u.initial.emergency = true;
  if (station < 0) {
    u.usable = false;
    return true;
  }
  Item rc;
  rc.kind = StepKind::recharge;
  rc.station = station;
  rc.pinned = true;
  u.items.edit().push_back(rc);
  if (!resimulate(u, 0)) {
    u.items.edit().clear();
    u.usable = false;
  }
  return true;
}

void Engine::seed_continuation(UavSched& u) {
  const model::UavState* state = u.state;
  if (!state || !state->current_task) return;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    TaskInfo& info = tasks_[t];
    if (!info.open || info.covered || info.task->id != *state->current_task) continue;
    const auto& task = *info.task;
    // Crew, relay and fragment work in progress is seed_held_work's (blocks, rounds, pieces).
    if (task.crew_size != 1 || task.split != SplitPolicy::none || state->current_slot != 0) return;
    Item ex;
    ex.kind = StepKind::execute;
    ex.task = static_cast<int>(t);
    ex.offset = info.done;
    ex.length = task.duration - info.done;
    ex.last_piece = true;
    u.items.edit().push_back(ex);
    if (resimulate(u, 0)) {
      u.current_priority = task.priority;
      info.covered = true;
    } else {
      u.items.edit().clear();
    }
    return;
  }
}

void Engine::seed_held_work() {
  // Tasks some UAV is working on now are placed first, so that the holders can continue them
  // (a block from now when every slot is held, a round in place, a piece in place), before
  // other work is given to the holders.
  for (const int t : queue_) {
    const auto& info = tasks_[static_cast<std::size_t>(t)];
    if (info.covered || banned.count(info.task->id)) continue;
    bool held = false;
    for (const auto& u : uavs_) {
      const model::UavState* s = u.state;
      held = held || (s && holds(u, info, s->current_slot));
    }
    if (!held) continue;
    const Proposal p = propose(t);
    if (p.valid()) apply(p, t);
  }
}

// ---------------------------------------------------------------------------------------------
// Repair: load a previous plan.

bool Engine::parallel_work_in_progress(const model::Plan& previous) const {
  for (const auto& plan : previous.uavs) {
    for (const auto& step : plan.steps) {
      if (step.kind != StepKind::execute || !(step.start < now_ - kEps) || step.end <= now_)
        continue;
      const model::Task* task = problem_.find_task(step.task);
      if (task && task->split == SplitPolicy::fragment &&
          step.offset > problem_.state.done(task->id) + check::kTolerance)
        return true;
    }
  }
  return false;
}

bool Engine::load(const model::Plan& previous, const std::set<std::string>& drop) {
  if (parallel_work_in_progress(previous)) return false;
  // A UAV off its plan (late for a crew or relay step the others keep, not yet at a step the
  // plan has begun, shorter of charge than planned) may no longer fit one of its tasks: that
  // task is then dropped from every UAV and inserted again like new work, unless a UAV
  // reports working on it (a full replan continues that). One more task per round; a plan
  // this far off track is left to the full replan.
  std::unordered_map<std::string, int> task_index;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (tasks_[t].open) task_index.emplace(tasks_[t].task->id, static_cast<int>(t));
  }
  std::set<std::string> dropped = drop;
  for (int round = 0; round <= kMostUnfitTasks; ++round) {
    std::string unfit;
    if (load_kept(previous, task_index, dropped, unfit)) {
      refresh_makespan();
      return true;
    }
    if (unfit.empty() || in_progress(unfit)) return false;
    dropped.insert(unfit);
    for (auto& u : uavs_) u.items.edit().clear();
    for (auto& info : tasks_) info.covered = false;
  }
  return false;
}

bool Engine::load_kept(const model::Plan& previous,
                       const std::unordered_map<std::string, int>& task_index,
                       const std::set<std::string>& drop, std::string& unfit) {
  for (auto& u : uavs_) {
    if (!u.usable) continue;
    const model::UavPlan* plan = previous.find(u.uav->id);
    if (!plan) continue;
    for (const auto& step : plan->steps) {
      if (step.end <= now_ + kEps && !(step.kind == StepKind::execute && step.start >= now_))
        continue;
      Item it;
      it.kind = step.kind;
      const Loaded loaded = load_step(step, task_index, drop, it);
      if (loaded == Loaded::broken) return false;
      if (loaded == Loaded::kept) u.items.edit().push_back(it);
    }
    const std::size_t i = first_unfit(u, 0);
    if (i == u.items.size()) continue;
    // Only a task's own step is mended: a recharge or tool step that no longer fits is the
    // state's, for a full replan.
    const Item& it = u.items[i];
    if (it.kind == StepKind::execute) unfit = tasks_[static_cast<std::size_t>(it.task)].task->id;
    return false;
  }
  return true;
}

bool Engine::in_progress(const std::string& task) const {
  for (const auto& u : uavs_)
    if (u.usable && u.state && u.state->current_task == task) return true;
  return false;
}

Engine::Loaded Engine::load_step(const model::Step& step,
                                 const std::unordered_map<std::string, int>& task_index,
                                 const std::set<std::string>& drop, Item& it) {
  auto find_index = [](const std::vector<std::string>& ids, const std::string& id) {
    const auto found = std::find(ids.begin(), ids.end(), id);
    return found == ids.end() ? -1 : static_cast<int>(found - ids.begin());
  };
  switch (step.kind) {
    case StepKind::execute: {
      const auto found = task_index.find(step.task);
      if (found == task_index.end() || drop.count(step.task)) return Loaded::skipped;
      TaskInfo& info = tasks_[static_cast<std::size_t>(found->second)];
      const auto& task = *info.task;
      it.task = found->second;
      it.slot = step.slot;
      it.offset = step.offset;
      it.length = step.length;
      it.anchored = task.crew_size > 1 || task.split == SplitPolicy::relay;
      it.anchor = step.start;
      if (step.start < now_ - kEps) {
        // In progress: continue from the work actually done, starting now.
        it.length = step.offset + step.length - info.done;
        it.offset = info.done;
        it.anchor = now_;
        it.pinned = true;
        if (!(it.length > kEps)) return Loaded::skipped;
      }
      it.last_piece = it.offset + it.length >= task.duration - check::kTolerance;
      info.covered = true;
      return Loaded::kept;
    }
    case StepKind::recharge:
      it.station = find_index(station_ids_, step.station);
      return it.station < 0 ? Loaded::broken : Loaded::kept;
    case StepKind::wait:
      it.station = step.station.empty() ? -1 : find_index(station_ids_, step.station);
      if (!step.station.empty() && it.station < 0) return Loaded::broken;
      it.wait_end = step.end;
      return Loaded::kept;
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      it.tool = find_index(tool_ids_, step.tool);
      return it.tool < 0 ? Loaded::broken : Loaded::kept;
  }
  return Loaded::broken;
}

}  // namespace linecrew::planner::greedy
