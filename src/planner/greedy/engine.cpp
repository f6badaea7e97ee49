// The greedy engine's setup from a problem, the queue and its dispatch to the constructions,
// committing a candidate, and the plan with string ids. All arithmetic goes through the battery
// model, model::distance and check::fragment_type_cost; final feasibility and cost are left to
// check::validate / check::evaluate (see greedy_planner.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include "engine.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;
using model::StepKind;

Engine::Engine(const model::Problem& problem, const PlannerOptions& options)
    : problem_(problem),
      options_(options),
      battery_(options.battery_model()),
      weights_(options.weights.value_or(problem.scenario.weights)),
      now_(problem.state.time),
      makespan_(problem.state.time) {
  index_world();
  index_tasks();
  build_queue();
  index_uavs();
}

int Engine::tool_index(const std::string& tool) {
  const auto it = std::find(tool_ids_.begin(), tool_ids_.end(), tool);
  if (it != tool_ids_.end()) return static_cast<int>(it - tool_ids_.begin());
  tool_ids_.push_back(tool);
  tool_depot_.push_back(-1);
  return static_cast<int>(tool_ids_.size()) - 1;
}

void Engine::index_world() {
  const auto& world = problem_.scenario.world;
  for (const auto& s : world.stations) {
    stations_.push_back(s.position);
    station_ids_.push_back(s.id);
  }
  for (std::size_t d = 0; d < world.depots.size(); ++d) {
    depot_pos_.push_back(world.depots[d].position);
    int station = -1;
    depot_home_.push_back(nearest_station_dist(world.depots[d].position, &station));
    depot_station_.push_back(station);
    for (const auto& tool : world.depots[d].tools) {
      const int ti = tool_index(tool);
      // First depot listed keeps the tool, as World::depot_of_tool says.
      if (tool_depot_[static_cast<std::size_t>(ti)] < 0)
        tool_depot_[static_cast<std::size_t>(ti)] = static_cast<int>(d);
    }
  }
}

void Engine::index_tasks() {
  std::unordered_map<std::string, bool> seen;
  std::unordered_map<std::string, int> capability_index;
  for (const auto& task : problem_.tasks) {
    TaskInfo info;
    info.task = &task;
    const auto cap = capability_index.emplace(task.capability, capability_index.size());
    if (cap.second) capability_names_.push_back(task.capability);
    info.capability = cap.first->second;
    info.open = seen.emplace(task.id, true).second && !problem_.state.finished(task.id);
    info.done = problem_.state.done(task.id);
    if (task.tool) info.tool = tool_index(*task.tool);
    for (int k = 0; k < std::max(1, task.crew_size); ++k) {
      int station = -1;
      const bool known = task.viewpoints.empty() || k < static_cast<int>(task.viewpoints.size());
      info.home_dist.push_back(known ? nearest_station_dist(task.slot_position(k), &station) : 0.0);
      info.home_station.push_back(station);
    }
    if (info.open && check::work_finished(info.done, task.duration)) info.open = false;
    info.slope = task.priority *
                 (weights_.weighted_completion + (task.deadline ? weights_.deadline_excess : 0.0));
    tasks_.push_back(std::move(info));
  }
}

void Engine::build_queue() {
  // Higher priority first, then earlier arrival, then declaration order (of the action, then
  // of the task).
  std::unordered_map<std::string, int> action_rank;
  for (std::size_t i = 0; i < problem_.scenario.actions.size(); ++i) {
    action_rank.emplace(problem_.scenario.actions[i].id, static_cast<int>(i));
  }
  std::vector<std::tuple<double, double, int, int>> keys;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (!tasks_[i].open) continue;
    const auto& task = *tasks_[i].task;
    const auto it = action_rank.find(task.action_id);
    const int rank =
        it == action_rank.end() ? static_cast<int>(action_rank.size() + i) : it->second;
    keys.emplace_back(-task.priority, task.arrival_time, rank, static_cast<int>(i));
  }
  std::sort(keys.begin(), keys.end());
  for (const auto& k : keys) queue_.push_back(std::get<3>(k));
}

void Engine::index_uavs() {
  for (const auto& uav : problem_.scenario.uavs) {
    UavSched u;
    u.uav = &uav;
    const model::UavState* state = problem_.state.find(uav.id);
    u.state = state;
    u.usable = state && state->available && uav.speed > 0.0;
    // Capabilities are strings: compared once here, not at every candidate.
    for (const auto& name : capability_names_) u.has_capability.push_back(uav.has_capability(name));
    for (const auto kind :
         {model::TaskKind::inspect, model::TaskKind::monitor, model::TaskKind::deliver})
      u.type_cost[static_cast<std::size_t>(kind)] =
          problem_.scenario.type_costs.cost(uav.type, kind);
    if (state) {
      u.initial.pos = state->position;
      u.initial.time = std::max(state->ready_time, now_);
      u.initial.charge = state->charge;
      u.initial.tool = state->tool ? tool_index(*state->tool) : -1;
      u.initial.landed = state->landed;
      u.initial.emergency = state->charge < uav.battery.reserve - check::kTolerance;
      nearest_station_dist(state->position, &u.initial.near_station);
    }
    u.initial.max_exec_end = now_;
    uavs_.push_back(std::move(u));
  }
}

void Engine::plan_queue() {
  for (const int t : queue_) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
    if (!info.open || info.covered) continue;
    // One clock reading per task tried: negligible next to an insertion search, and a task's
    // search is short next to the slack the limit allows (docs/planner.md, "Time limit").
    stopped_for_time_ = stopped_for_time_ || deadline.passed();
    if (stopped_for_time_) {
      out_of_time(t);
      continue;
    }
    plan_task(t);
  }
}

void Engine::plan_task(int t) {
  if (banned.count(tasks_[static_cast<std::size_t>(t)].task->id)) {
    fail(t);
    return;
  }
  const Proposal best = propose(t);
  if (!best.valid()) {
    fail(t);
    return;
  }
  apply(best, t);
}

Engine::Proposal Engine::propose(int t) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const bool fragment = task.split == SplitPolicy::fragment;
  Proposal best;
  // Approaches and arrivals are remembered for one task's proposals only (a bounded cache; see
  // best_approach): between tasks, schedules grow and old entries are rarely asked again.
  memo_slots_ = static_cast<std::size_t>(std::max(1, task.crew_size));
  capable_task_ = -1;
  arrival_cache_.reset(uavs_.size() * memo_slots_ * 2);
  approach_cache_.reset(uavs_.size() * memo_slots_ * kApproachSets);
  // A task no plan of the model can hold is not worth any construction (fail() says why).
  if (!impossibility(info).empty()) return best;
  proposal_bar_ = kInf;
  const auto consider = [&](Proposal p) {
    if (better(p, best)) best = std::move(p);
    if (best.valid()) proposal_bar_ = best.cost;
  };
  // One piece needs one visit long enough (a cheap bound spares the insertion search).
  const bool one_piece =
      task.split == SplitPolicy::none || longest_visit(info) >= task.duration - info.done - kEps;
  if (task.crew_size == 1 && task.split != SplitPolicy::relay) {
    if (one_piece) consider(propose_single(t));
    if (fragment) consider(propose_pieces(t, 0));
    return best;
  }
  bool held = false;  // work in progress some UAV may continue as one block
  for (const auto& u : uavs_) {
    const model::UavState* s = u.state;
    held = held || (s && holds(u, info, s->current_slot));
  }
  for (const int slots : crew_sizes(task)) {
    // One member in one piece may go anywhere in a schedule, not only at its end.
    if (slots == 1 && one_piece) consider(propose_single(t));
    if (fragment) consider(slots == 1 ? propose_pieces(t, 0) : propose_rounds(t, slots));
    if (held) consider(propose_block(t, slots, true));
    consider(propose_block(t, slots, false));
  }
  return best;
}

std::vector<int> Engine::crew_sizes(const model::Task& task) const {
  const int most = std::max(1, task.crew_size);
  if (task.hard_crew) return {most};
  std::vector<int> sizes;
  if (most <= 8) {
    for (int n = most; n >= 1; --n) sizes.push_back(n);
    return sizes;
  }
  // Large soft crews: the ends and a spread between them (each size is a full construction).
  for (const int n : {most, most - 1, (3 * most) / 4, most / 2, most / 4, 3, 2, 1})
    if (std::find(sizes.begin(), sizes.end(), n) == sizes.end() && n >= 1) sizes.push_back(n);
  return sizes;
}

bool Engine::better(const Proposal& a, const Proposal& b) {
  if (!a.valid()) return false;
  if (!b.valid()) return true;
  const double tie = 1e-9 * std::max(1.0, std::abs(b.cost));
  if (a.cost < b.cost - tie) return true;
  if (a.cost > b.cost + tie) return false;
  return a.busy < b.busy - 1e-9;
}

Engine::Snapshot Engine::snapshot() const {
  Snapshot s;
  s.sizes.reserve(uavs_.size());
  s.versions.reserve(uavs_.size());
  for (const auto& u : uavs_) {
    s.sizes.push_back(u.items.size());
    s.versions.push_back(u.items.version());
  }
  s.makespan = makespan_;
  return s;
}

void Engine::rollback(const Snapshot& s) {
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    // Constructions only append (or change what they appended): a schedule cut back to its
    // size is the one of the snapshot again, and keeps its cached bounds.
    Schedule& items = uavs_[i].items;
    if (items.size() != s.sizes[i]) items.edit_from(s.sizes[i]).resize(s.sizes[i]);
    if (items.version() != s.versions[i] && items.prefix_unchanged(s.versions[i], s.sizes[i]))
      items.restore(s.versions[i]);
  }
  makespan_ = s.makespan;
}

Engine::Proposal Engine::capture(const Snapshot& s, double cost) const {
  Proposal p;
  p.cost = cost;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const UavSched& u = uavs_[i];
    const std::size_t from = s.sizes[i];
    if (u.items.size() <= from) continue;
    const double old_end = from == 0 ? u.initial.time : u.items[from - 1].end;
    p.busy += u.items.back().end - old_end;
    p.tails.emplace_back(
        static_cast<int>(i),
        std::vector<Item>(u.items.begin() + static_cast<std::ptrdiff_t>(from), u.items.end()));
  }
  return p;
}

void Engine::keep_if_better(const Snapshot& s, int t, double cost, Proposal& best) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  Proposal probe;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const UavSched& u = uavs_[i];
    const std::size_t from = s.sizes[i];
    if (from == 0 && u.state && u.state->current_task == info.task->id && u.usable &&
        !u.initial.emergency) {
      // A holder of this task: continued only when its first item is the task at its slot.
      const bool continued = !u.items.empty() && u.items.front().kind == StepKind::execute &&
                             u.items.front().task == t &&
                             u.items.front().slot == u.state->current_slot;
      if (!continued) cost += weights_.interruption * info.task->priority;
    }
    if (u.items.size() <= from) continue;
    probe.busy += u.items.back().end - (from == 0 ? u.initial.time : u.items[from - 1].end);
  }
  probe.cost = cost;
  if (better(probe, best)) {
    best = capture(s, cost);
    best.busy = probe.busy;
  }
}

void Engine::apply(const Proposal& p, int t) {
  if (p.single.uav >= 0) {
    commit(p.single);
  } else {
    for (const auto& [ui, items] : p.tails) {
      UavSched& u = uavs_[static_cast<std::size_t>(ui)];
      const std::size_t from = u.items.size();
      u.items.edit_from(from).insert(u.items.end(), items.begin(), items.end());
      resimulate(u, from);
      makespan_ = std::max(makespan_, u.items.back().max_exec_end);
    }
  }
  tasks_[static_cast<std::size_t>(t)].covered = true;
}

double Engine::shortfall_cost(const TaskInfo& info, int slots) const {
  const auto& task = *info.task;
  if (task.hard_crew) return 0.0;
  return weights_.crew_shortfall * task.priority * (task.crew_size - slots) *
         (task.duration - info.done);
}

bool Engine::holds(const UavSched& u, const TaskInfo& info, int slot) const {
  if (!u.usable || !u.items.empty() || u.initial.emergency) return false;
  const model::UavState* s = u.state;
  return s && s->current_task && *s->current_task == info.task->id && s->current_slot == slot;
}

double Engine::interruption_cost(const Proposal& p, int t) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  double cost = 0.0;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    const UavSched& u = uavs_[ui];
    const model::UavState* state = u.state;
    if (!state || !holds(u, info, state->current_slot)) continue;
    const std::vector<Item>* first = nullptr;
    if (p.single.uav == static_cast<int>(ui) && p.single.pos == 0) first = &p.single.items;
    for (const auto& [vi, items] : p.tails)
      if (vi == static_cast<int>(ui)) first = &items;
    const int slot = state->current_slot;
    const bool continued = first && !first->empty() && first->front().kind == StepKind::execute &&
                           first->front().task == t && first->front().slot == slot;
    if (!continued) cost += weights_.interruption * info.task->priority;
  }
  return cost;
}

void Engine::commit(const Candidate& c) {
  UavSched& u = uavs_[static_cast<std::size_t>(c.uav)];
  std::vector<Item>& items = u.items.edit_from(c.pos);
  items.insert(items.begin() + static_cast<std::ptrdiff_t>(c.pos), c.items.begin(), c.items.end());
  resimulate(u, c.pos);
  if (c.pos == 0) u.current_priority = 0.0;  // the continuation is no longer first: J3 paid
  for (const auto& it : c.items) {
    if (it.kind == StepKind::execute) tasks_[static_cast<std::size_t>(it.task)].covered = true;
  }
  makespan_ = std::max(makespan_, u.items.back().max_exec_end);
}

model::Plan Engine::build_plan() const {
  model::Plan plan;
  plan.version = options_.plan_version;
  plan.start_time = now_;
  for (const auto& u : uavs_) {
    if (u.items.empty()) continue;
    model::UavPlan up;
    up.uav = u.uav->id;
    up.steps.reserve(u.items.size());
    for (const auto& it : u.items) {
      model::Step s;
      s.kind = it.kind;
      if (it.kind == StepKind::execute) {
        s.task = tasks_[static_cast<std::size_t>(it.task)].task->id;
        s.slot = it.slot;
        s.offset = it.offset;
        s.length = it.length;
      }
      if (it.station >= 0) s.station = station_ids_[static_cast<std::size_t>(it.station)];
      if (it.tool >= 0) s.tool = tool_ids_[static_cast<std::size_t>(it.tool)];
      s.start = it.start;
      s.end = it.end;
      up.steps.push_back(std::move(s));
    }
    plan.uavs.push_back(std::move(up));
  }
  std::map<int, const Unplaced*> by_task;
  for (const auto& u : unplaced_) by_task.emplace(u.task, &u);
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const TaskInfo& info = tasks_[t];
    if (!info.open || info.covered) continue;
    const auto it = by_task.find(static_cast<int>(t));
    model::Unassignable entry;
    entry.task = info.task->id;
    if (it != by_task.end()) {
      entry.reason = it->second->reason;
      entry.detail = it->second->detail;
    } else {
      entry.detail = "not planned";
    }
    plan.unassignable.push_back(std::move(entry));
  }
  return plan;
}

}  // namespace linecrew::planner::greedy
