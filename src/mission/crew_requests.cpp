// Mission control: the crew's requests (new / updated / cancelled actions) and the task
// records they create or close.
#include <algorithm>

#include "linecrew/model/lowering.hpp"
#include "mission_state.hpp"

namespace linecrew::mission {
namespace {

bool same_request(model::Action a, const model::Action& b) {
  a.arrival_time = b.arrival_time;  // set from the time it was received
  return a == b;
}

}  // namespace

model::World MissionControl::Impl::current_world() const {
  model::World world = scenario.world;
  for (auto& worker : world.workers)
    for (const auto& [id, position] : workers)
      if (id == worker.id) worker.position = position;
  return world;
}

void MissionControl::Impl::add_task(model::Task task) {
  TaskStatus status;
  status.slot_done.assign(static_cast<std::size_t>(std::max(1, task.crew_size)), 0.0);
  TaskExtra x;
  if (!task.worker.empty())
    for (const auto& [id, position] : workers)
      if (id == task.worker) x.worker_at_lowering = position;
  status.task = std::move(task);
  task_index[status.task.id] = tasks.size();
  tasks.push_back(std::move(status));
  extra.push_back(x);
  // Outcomes that arrived before the task was known (a restarted planner hearing replayed
  // outcomes before the request that created the task) count now.
  const std::string& id = tasks.back().task.id;
  if (std::none_of(orphans.begin(), orphans.end(),
                   [&](const agent::TaskOutcome& o) { return o.task == id; }))
    return;
  std::vector<agent::TaskOutcome> mine;
  std::erase_if(orphans, [&](const agent::TaskOutcome& o) {
    if (o.task != id) return false;
    mine.push_back(o);
    return true;
  });
  for (const auto& o : mine) credit(o, o.time);
}

void MissionControl::Impl::close_task(std::size_t k, TaskState state, std::string reason,
                                      double now, double finished_at) {
  TaskStatus& t = tasks[k];
  t.state = state;
  t.reason = std::move(reason);
  if (state == TaskState::done) t.finished_at = finished_at;
  const TaskFate fate = state == TaskState::done     ? TaskFate::done
                        : state == TaskState::failed ? TaskFate::failed
                                                     : TaskFate::cancelled;
  say(TaskClosed{now, t.task.id, fate, t.reason, state == TaskState::done ? finished_at : 0.0});
}

void MissionControl::Impl::apply_action(model::Action action, bool update, double now) {
  auto existing = std::find_if(actions.begin(), actions.end(),
                               [&](const model::Action& a) { return a.id == action.id; });
  const bool known = existing != actions.end();
  if (known && !update) {
    // A request repeated by the transport is a duplicate; a different one under a used id is
    // a mistake the crew must hear of.
    say(RequestRefused{now, "new_action", action.id,
                       same_request(action, *existing) ? "duplicate of a request already applied"
                                                       : "action id already in use"});
    return;
  }
  if (!known) {
    action.arrival_time = std::max(action.arrival_time, now);
    actions.push_back(action);
  } else {
    action.arrival_time = existing->arrival_time;  // work may already have started
    *existing = action;
  }
  std::vector<model::Task> lowered = model::lower(action, current_world());
  std::vector<bool> kept(lowered.size(), false);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    TaskStatus& t = tasks[k];
    if (t.task.action_id != action.id || t.state != TaskState::open) continue;
    auto it = std::find_if(lowered.begin(), lowered.end(),
                           [&](const model::Task& l) { return l.id == t.task.id; });
    if (it == lowered.end()) {
      close_task(k, TaskState::cancelled, "removed by an update of its action", now, 0.0);
      continue;
    }
    kept[static_cast<std::size_t>(it - lowered.begin())] = true;
    // The updated definition replaces the open task; finished work is kept (clipped).
    t.task = *it;
    t.slot_done.resize(static_cast<std::size_t>(std::max(1, it->crew_size)), 0.0);
    for (double& d : t.slot_done) d = std::min(d, it->duration);
  }
  for (std::size_t k = 0; k < lowered.size(); ++k) {
    if (kept[k] || find(lowered[k].id)) continue;  // finished under the same id: stays finished
    add_task(lowered[k]);
  }
  trigger(update ? Trigger::action_updated : Trigger::new_action);
}

void MissionControl::Impl::cancel_action(const std::string& action, double now) {
  const auto known = std::find_if(actions.begin(), actions.end(),
                                  [&](const model::Action& a) { return a.id == action; });
  if (known == actions.end()) {
    say(RequestRefused{now, "cancel_action", action, "no such action in force"});
    return;
  }
  for (std::size_t k = 0; k < tasks.size(); ++k)
    if (tasks[k].task.action_id == action && tasks[k].state == TaskState::open)
      close_task(k, TaskState::cancelled, "action cancelled", now, 0.0);
  actions.erase(known);
  trigger(Trigger::action_cancelled);
}

}  // namespace linecrew::mission
