// The greedy engine: index-form schedules, O(suffix) insertion evaluation, crew blocks with
// relays, and the relocate local search. All arithmetic goes through the battery model,
// model::distance and check::fragment_type_cost; final feasibility and cost are left to
// check::validate / check::evaluate (see greedy_planner.cpp).
#include "greedy_engine.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::planner::detail {
namespace {

// Internal comparisons are tighter than the validator's tolerance so that accumulated
// rounding never crosses it.
constexpr double kEps = 1e-7;

using model::SplitPolicy;
using model::StepKind;

}  // namespace

Engine::Engine(const model::Problem& problem, const PlannerOptions& options)
    : problem_(problem),
      options_(options),
      battery_(options.battery_model()),
      weights_(options.weights.value_or(problem.scenario.weights)),
      now_(problem.state.time),
      makespan_(problem.state.time) {
  const auto& world = problem.scenario.world;
  for (const auto& s : world.stations) {
    stations_.push_back(s.position);
    station_ids_.push_back(s.id);
  }
  auto tool_index = [this](const std::string& tool) {
    const auto it = std::find(tool_ids_.begin(), tool_ids_.end(), tool);
    if (it != tool_ids_.end()) return static_cast<int>(it - tool_ids_.begin());
    tool_ids_.push_back(tool);
    tool_depot_.push_back(-1);
    return static_cast<int>(tool_ids_.size()) - 1;
  };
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

  std::unordered_map<std::string, bool> seen;
  for (const auto& task : problem.tasks) {
    TaskInfo info;
    info.task = &task;
    info.open = seen.emplace(task.id, true).second && !problem.state.finished(task.id);
    info.done = problem.state.done(task.id);
    if (task.tool) info.tool = tool_index(*task.tool);
    for (int k = 0; k < std::max(1, task.crew_size); ++k) {
      int station = -1;
      const bool known = task.viewpoints.empty() || k < static_cast<int>(task.viewpoints.size());
      info.home_dist.push_back(known ? nearest_station_dist(task.slot_position(k), &station) : 0.0);
      info.home_station.push_back(station);
    }
    if (info.open && info.done >= task.duration - kEps) info.open = false;
    tasks_.push_back(std::move(info));
  }

  // Queue: higher priority first, then earlier arrival, then declaration order (of the action,
  // then of the task).
  std::unordered_map<std::string, int> action_rank;
  for (std::size_t i = 0; i < problem.scenario.actions.size(); ++i) {
    action_rank.emplace(problem.scenario.actions[i].id, static_cast<int>(i));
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

  for (const auto& uav : problem.scenario.uavs) {
    UavSched u;
    u.uav = &uav;
    const model::UavState* state = problem.state.find(uav.id);
    u.usable = state && state->available && uav.speed > 0.0;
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

double Engine::nearest_station_dist(const model::Vec3& p, int* station) const {
  double best = kInf;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const double d = model::distance(p, stations_[i]);
    if (d < best) {
      best = d;
      if (station) *station = static_cast<int>(i);
    }
  }
  return best;
}

int Engine::detour_station(const Cursor& c, int target_station, const model::Vec3& target) const {
  const int a = c.near_station;
  const int b = target_station;
  if (a < 0 || b < 0) return a < 0 ? b : a;
  const auto via = [&](int s) {
    const auto& p = stations_[static_cast<std::size_t>(s)];
    return model::distance(c.pos, p) + model::distance(p, target);
  };
  return via(b) < via(a) ? b : a;
}

int Engine::best_station(const model::Vec3& a, const model::Vec3& b) const {
  int best = -1;
  double best_d = kInf;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const double d = model::distance(a, stations_[i]) + model::distance(stations_[i], b);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

double Engine::home_energy(const UavSched& u, double dist) const {
  return check::flight_energy(*u.uav, dist, battery_);
}

bool Engine::capable(const UavSched& u, const TaskInfo& t) const {
  if (!u.usable || !u.uav->has_capability(t.task->capability)) return false;
  if (t.tool < 0) return true;
  return u.initial.tool == t.tool || tool_depot_[static_cast<std::size_t>(t.tool)] >= 0;
}

bool Engine::tool_prefix(const UavSched& /*u*/, int carried, int needed,
                         std::vector<Item>& out) const {
  if (carried == needed) return true;
  if (tool_depot_[static_cast<std::size_t>(needed)] < 0) return false;
  if (carried >= 0) {
    if (tool_depot_[static_cast<std::size_t>(carried)] < 0) return false;
    Item drop;
    drop.kind = StepKind::drop_tool;
    drop.tool = carried;
    out.push_back(drop);
  }
  Item pick;
  pick.kind = StepKind::pick_tool;
  pick.tool = needed;
  out.push_back(pick);
  return true;
}

double Engine::completion_cost(const TaskInfo& t, double end) const {
  const auto& task = *t.task;
  double cost =
      weights_.weighted_completion * task.priority * std::max(0.0, end - task.arrival_time);
  if (task.deadline)
    cost += weights_.deadline_excess * task.priority * std::max(0.0, end - *task.deadline);
  return cost;
}

bool Engine::advance(const UavSched& u, Cursor& c, Item& it) const {
  const model::Uav& v = *u.uav;
  double home = 0.0;
  const model::Task* task = it.task >= 0 ? tasks_[static_cast<std::size_t>(it.task)].task : nullptr;
  switch (it.kind) {
    case StepKind::execute:
      it.place = task->slot_position(it.slot);
      home = tasks_[static_cast<std::size_t>(it.task)].home_dist[static_cast<std::size_t>(it.slot)];
      it.near_station =
          tasks_[static_cast<std::size_t>(it.task)].home_station[static_cast<std::size_t>(it.slot)];
      break;
    case StepKind::recharge:
      it.place = stations_[static_cast<std::size_t>(it.station)];
      it.near_station = it.station;
      break;
    case StepKind::pick_tool:
    case StepKind::drop_tool: {
      const int depot = tool_depot_[static_cast<std::size_t>(it.tool)];
      if (depot < 0) return false;
      it.place = depot_pos_[static_cast<std::size_t>(depot)];
      home = depot_home_[static_cast<std::size_t>(depot)];
      it.near_station = depot_station_[static_cast<std::size_t>(depot)];
      break;
    }
    case StepKind::wait:
      if (it.station >= 0) {
        it.place = stations_[static_cast<std::size_t>(it.station)];
        it.near_station = it.station;
      } else {
        it.place = c.pos;
        home = nearest_station_dist(c.pos, &it.near_station);
      }
      break;
  }
  const double d = model::distance(c.pos, it.place);
  const double tt = d / v.speed;
  const double earliest = c.time + tt;
  double start = earliest;
  if (it.kind == StepKind::execute) {
    if (it.anchored) {
      if (earliest > it.anchor + kEps) return false;
      start = it.anchor;
    } else {
      start = std::max(earliest, task->arrival_time);
    }
    if (task->tool && c.tool != tasks_[static_cast<std::size_t>(it.task)].tool) return false;
  } else if (it.kind == StepKind::pick_tool) {
    if (c.tool >= 0) return false;
  } else if (it.kind == StepKind::drop_tool) {
    if (c.tool != it.tool) return false;
  }
  // The derived timeline's own rule (landed UAVs leave just in time, airborne ones hover).
  const check::Leg leg = check::leg_over(v, d, c.time, c.charge, c.landed, start, battery_);
  const double charge_arrival = leg.charge_at_arrival;
  const double charge_start = leg.charge_at_start;
  double end = start;
  double charge_end = charge_start;
  switch (it.kind) {
    case StepKind::execute:
      end = start + it.length;
      charge_end = charge_start - battery_.work_energy(v, it.length);
      break;
    case StepKind::recharge:
      end = start + battery_.recharge_duration(v, charge_start);
      charge_end = v.battery.capacity;
      break;
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      end = start + problem_.scenario.tool_handling_time;
      charge_end = charge_start - battery_.hover_energy(v, end - start);
      break;
    case StepKind::wait:
      end = std::max(start, it.wait_end);
      charge_end =
          it.station >= 0 ? charge_start : charge_start - battery_.hover_energy(v, end - start);
      break;
  }
  const double reserve = v.battery.reserve;
  if (it.kind == StepKind::recharge) {
    if (std::min(charge_arrival, charge_start) < (c.emergency ? 0.0 : reserve) + kEps) return false;
  } else {
    if (c.emergency) return false;  // a UAV below reserve must fly straight to a recharge
    // Invariant: after every item the UAV can still reach a station above reserve, so a
    // recharge can always be appended later.
    if (charge_end < reserve + home_energy(u, home) + kEps) return false;
  }
  it.start = start;
  it.end = end;
  it.charge_end = charge_end;
  c.dist += d;
  it.dist_cum = c.dist;
  if (it.kind == StepKind::execute) c.max_exec_end = std::max(c.max_exec_end, end);
  it.max_exec_end = c.max_exec_end;
  if (it.kind == StepKind::pick_tool) c.tool = it.tool;
  if (it.kind == StepKind::drop_tool) c.tool = -1;
  if (it.kind == StepKind::execute && task->kind == model::TaskKind::deliver && task->tool &&
      check::completes_task(*task, it.offset, it.length,
                            tasks_[static_cast<std::size_t>(it.task)].done)) {
    c.tool = -1;  // handed over
  }
  it.tool_after = c.tool;
  it.landed_after = it.kind == StepKind::recharge || (it.kind == StepKind::wait && it.station >= 0);
  c.pos = it.place;
  c.near_station = it.near_station;
  c.time = end;
  c.charge = charge_end;
  c.landed = it.landed_after;
  if (it.kind == StepKind::recharge) c.emergency = false;
  return true;
}

Cursor Engine::cursor_before(const UavSched& u, std::size_t pos) const {
  if (pos == 0) return u.initial;
  const Item& it = u.items[pos - 1];
  Cursor c;
  c.pos = it.place;
  c.time = it.end;
  c.charge = it.charge_end;
  c.tool = it.tool_after;
  c.landed = it.landed_after;
  c.emergency = false;
  c.dist = it.dist_cum;
  c.max_exec_end = it.max_exec_end;
  c.near_station = it.near_station;
  return c;
}

bool Engine::resimulate(UavSched& u, std::size_t from) {
  Cursor c = cursor_before(u, from);
  for (std::size_t i = from; i < u.items.size(); ++i) {
    if (!advance(u, c, u.items[i])) return false;
  }
  return true;
}

void Engine::refresh_makespan() {
  makespan_ = now_;
  for (const auto& u : uavs_) {
    if (!u.items.empty()) makespan_ = std::max(makespan_, u.items.back().max_exec_end);
  }
}

// ---------------------------------------------------------------------------------------------
// Seeding from the fleet state.

void Engine::seed_state() {
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    UavSched& u = uavs_[ui];
    if (!u.usable) continue;
    const model::Uav& v = *u.uav;
    int station = -1;
    const double home = nearest_station_dist(u.initial.pos, &station);
    const bool low = u.initial.charge < v.battery.reserve + home_energy(u, home) + kEps;
    if (low) {
      // Battery fault or low charge: recharge first; work in progress is interrupted (J3).
      // Airborne and unable to land above reserve, it may use the reserve on the way (as the
      // validator allows for a first step).
      if (!u.initial.landed) u.initial.emergency = true;
      if (station < 0) {
        u.usable = false;
        continue;
      }
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = station;
      rc.pinned = true;
      u.items.push_back(rc);
      if (!resimulate(u, 0)) {
        u.items.clear();
        u.usable = false;
      }
      continue;
    }
    const model::UavState* state = problem_.state.find(v.id);
    if (!state || !state->current_task) continue;
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      TaskInfo& info = tasks_[t];
      if (!info.open || info.covered || info.task->id != *state->current_task) continue;
      const auto& task = *info.task;
      if (task.crew_size != 1 || task.split == SplitPolicy::relay || state->current_slot != 0)
        break;
      Item ex;
      ex.kind = StepKind::execute;
      ex.task = static_cast<int>(t);
      ex.offset = info.done;
      ex.length = task.duration - info.done;
      ex.last_piece = true;
      u.items.push_back(ex);
      if (resimulate(u, 0)) {
        u.current_priority = task.priority;
        info.covered = true;
      } else {
        u.items.clear();
      }
      break;
    }
  }
  refresh_makespan();
  // Crew and relay tasks in progress continue as one block from now when every slot is held.
  for (const int t : queue_) {
    const auto& info = tasks_[static_cast<std::size_t>(t)];
    if (info.covered) continue;
    const auto& task = *info.task;
    if (task.crew_size == 1 && task.split != SplitPolicy::relay) continue;
    bool held = false;
    for (const auto& s : problem_.state.uavs)
      held = held || (s.current_task && *s.current_task == task.id);
    if (held) plan_block(t, task.crew_size, true);
  }
}

// ---------------------------------------------------------------------------------------------
// Queue and single-UAV insertion.

void Engine::plan_queue() {
  for (const int t : queue_) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
    if (!info.open || info.covered) continue;
    plan_task(t);
  }
}

void Engine::plan_task(int t) {
  TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  if (banned.count(task.id)) {
    fail(t);
    return;
  }
  bool ok = false;
  if (task.split == SplitPolicy::relay || task.crew_size > 1) {
    const int lowest = task.hard_crew ? task.crew_size : 1;
    for (int slots = task.crew_size; slots >= lowest && !ok; --slots)
      ok = plan_block(t, slots, false);
  } else if (task.split == SplitPolicy::fragment) {
    ok = plan_single(t) || plan_fragmented(t);
  } else {
    ok = plan_single(t);
  }
  if (!ok) fail(t);
}

bool Engine::plan_single(int t) {
  Candidate best;
  const bool middle = tasks_[static_cast<std::size_t>(t)].tool < 0;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui)
    eval_single(t, static_cast<int>(ui), best, middle);
  if (best.uav < 0) return false;
  commit(best);
  return true;
}

void Engine::eval_single(int t, int ui, Candidate& best, bool allow_middle) {
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  if (!capable(u, info)) return;
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const double type_cost =
      weights_.type_cost * check::fragment_type_cost(problem_, *u.uav, task, work);
  Item ex;
  ex.kind = StepKind::execute;
  ex.task = t;
  ex.offset = info.done;
  ex.length = work;
  ex.last_piece = true;
  const std::size_t n = u.items.size();
  std::size_t first = 0;
  while (first < n && u.items[first].pinned) ++first;
  const double old_dist = n ? u.items.back().dist_cum : 0.0;
  const model::Vec3& place = task.slot_position(0);
  std::vector<Item> ins;
  for (std::size_t p = allow_middle ? first : n; p <= n; ++p) {
    const Cursor c = cursor_before(u, p);
    // Lower bound without travel; monotone in p because item end times never decrease.
    const double lb_end = std::max(c.time, task.arrival_time) + work;
    const double lb = type_cost + completion_cost(info, lb_end) +
                      weights_.makespan * std::max(0.0, lb_end - makespan_);
    if (lb >= best.cost) break;
    const double j3 = (p == 0 && n > 0 && u.current_priority > 0.0)
                          ? weights_.interruption * u.current_priority
                          : 0.0;
    // Tighter bound with the direct detour (a recharge on the way only lengthens it).
    const double d_in = model::distance(c.pos, place);
    const double detour = d_in + (p < n ? model::distance(place, u.items[p].place) -
                                              model::distance(c.pos, u.items[p].place)
                                        : 0.0);
    const double lb_end2 = std::max(c.time + d_in / u.uav->speed, task.arrival_time) + work;
    const double lb2 = type_cost + j3 + completion_cost(info, lb_end2) +
                       weights_.makespan * std::max(0.0, lb_end2 - makespan_) +
                       weights_.travel_distance * detour;
    if (lb2 >= best.cost) continue;
    // Options (bits): 1 = recharge first; 2 = (tool tasks) recharge after fetching the tool.
    // The plain option wins when feasible; otherwise the cheapest of the others.
    const int options = info.tool >= 0 && c.tool != info.tool ? 4 : 2;
    bool found = false;
    for (int option = 0; option < options && !found; ++option) {
      ++nodes;
      ins.clear();
      if (option & 1) {
        if (c.charge >= u.uav->battery.capacity - kEps && !c.emergency) continue;
        Item rc;
        rc.kind = StepKind::recharge;
        rc.station = detour_station(c, info.home_station[0], place);
        if (rc.station < 0) continue;
        ins.push_back(rc);
      } else if (c.emergency) {
        continue;
      }
      if (info.tool >= 0 && !tool_prefix(u, c.tool, info.tool, ins)) break;
      if (option & 2) {
        Item rc;
        rc.kind = StepKind::recharge;
        const int depot = tool_depot_[static_cast<std::size_t>(info.tool)];
        const int near_depot = depot_station_[static_cast<std::size_t>(depot)];
        rc.station =
            near_depot >= 0 && info.home_station[0] >= 0 &&
                    model::distance(stations_[static_cast<std::size_t>(info.home_station[0])],
                                    place) <
                        model::distance(stations_[static_cast<std::size_t>(near_depot)], place)
                ? info.home_station[0]
                : near_depot;
        if (rc.station < 0) break;
        ins.push_back(rc);
      }
      ins.push_back(ex);
      Cursor w = c;
      bool ok = true;
      for (auto& x : ins) ok = ok && advance(u, w, x);
      if (!ok) continue;
      double cost = type_cost + j3 + completion_cost(info, ins.back().end);
      // Later work only gets later, so the partial cost is a lower bound: stop once it loses.
      const double floor = weights_.travel_distance * detour;
      for (std::size_t i = p; i < n && ok; ++i) {
        Item x = u.items[i];
        ok = advance(u, w, x);
        if (ok && x.kind == StepKind::execute && x.last_piece && !x.anchored) {
          const auto& other = tasks_[static_cast<std::size_t>(x.task)];
          cost += completion_cost(other, x.end) - completion_cost(other, u.items[i].end);
          if (cost + floor >= best.cost) ok = false;
        }
      }
      if (!ok) continue;
      cost += weights_.travel_distance * (w.dist - old_dist) +
              weights_.makespan * (std::max(makespan_, w.max_exec_end) - makespan_);
      if (cost < best.cost - 1e-12) {
        best.cost = cost;
        best.uav = ui;
        best.pos = p;
        best.items = ins;
      }
      found = option == 0;
    }
  }
}

void Engine::commit(const Candidate& c) {
  UavSched& u = uavs_[static_cast<std::size_t>(c.uav)];
  u.items.insert(u.items.begin() + static_cast<std::ptrdiff_t>(c.pos), c.items.begin(),
                 c.items.end());
  resimulate(u, c.pos);
  if (c.pos == 0) u.current_priority = 0.0;  // the continuation is no longer first: J3 paid
  for (const auto& it : c.items) {
    if (it.kind == StepKind::execute) tasks_[static_cast<std::size_t>(it.task)].covered = true;
  }
  makespan_ = std::max(makespan_, u.items.back().max_exec_end);
}

double Engine::piece_capacity(const UavSched& u, const TaskInfo& t, int slot,
                              double charge_start) const {
  const double spare = charge_start - u.uav->battery.reserve -
                       home_energy(u, t.home_dist[static_cast<std::size_t>(slot)]) - 4.0 * kEps;
  if (!(spare > 0.0)) return 0.0;
  return battery_.work_seconds_for(*u.uav, spare) * (1.0 - 1e-12);
}

bool Engine::plan_fragmented(int t) {
  // Crew-1 fragment task that no UAV can do in one go: pieces separated by recharges on the
  // UAV whose chain costs least (append only).
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  Candidate best;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    const UavSched& u = uavs_[ui];
    if (!capable(u, info)) continue;
    ++nodes;
    Cursor c = cursor_before(u, u.items.size());
    std::vector<Item> ins;
    if (info.tool >= 0 && !tool_prefix(u, c.tool, info.tool, ins)) continue;
    bool ok = true;
    for (auto& x : ins) ok = ok && advance(u, c, x);
    double offset = info.done;
    double type_cost = 0.0;
    const int station = best_station(task.slot_position(0), task.slot_position(0));
    for (int piece = 0; ok && piece < 64; ++piece) {
      const double overhead = piece > 0 ? task.fragment_overhead : 0.0;
      Item ex;
      ex.kind = StepKind::execute;
      ex.task = t;
      ex.offset = offset;
      ex.length = 0.0;
      Cursor probe = c;
      Item trial = ex;
      if (!advance(u, probe, trial)) {
        ok = false;
        break;
      }
      const double rem = task.duration - offset;
      const double cap = piece_capacity(u, info, 0, trial.charge_end) - overhead;
      const double w = std::min(rem, cap);
      if (!(w > kEps) || (w < task.min_fragment && w < rem)) {
        ok = false;
        break;
      }
      ex.length = w + overhead;
      ex.last_piece = w >= rem - kEps;
      if (ex.last_piece) ex.length = rem + overhead;
      ok = advance(u, c, ex);
      type_cost += check::fragment_type_cost(problem_, *u.uav, task, ex.length);
      ins.push_back(ex);
      if (ex.last_piece) break;
      offset += w;
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = station;
      ok = ok && station >= 0 && advance(u, c, rc);
      ins.push_back(rc);
    }
    if (!ok || ins.empty() || !ins.back().last_piece) continue;
    const double old_dist = u.items.empty() ? 0.0 : u.items.back().dist_cum;
    const double cost = weights_.type_cost * type_cost + completion_cost(info, ins.back().end) +
                        weights_.travel_distance * (c.dist - old_dist) +
                        weights_.makespan * (std::max(makespan_, c.max_exec_end) - makespan_);
    if (cost < best.cost - 1e-12) {
      best.cost = cost;
      best.uav = static_cast<int>(ui);
      best.pos = u.items.size();
      best.items = std::move(ins);
    }
  }
  if (best.uav < 0) return false;
  commit(best);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Crew blocks and relays.

double Engine::earliest_arrival(const UavSched& u, const TaskInfo& t, int slot, bool recharge_first,
                                double* dist) const {
  Cursor c = cursor_before(u, u.items.size());
  const model::Vec3& place = t.task->slot_position(slot);
  std::vector<Item> ins;
  if (recharge_first || c.emergency) {
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = best_station(c.pos, place);
    if (rc.station < 0) return kInf;
    ins.push_back(rc);
  }
  if (t.tool >= 0 && !tool_prefix(u, c.tool, t.tool, ins)) return kInf;
  const double d0 = c.dist;
  for (auto& x : ins) {
    if (!advance(u, c, x)) return kInf;
  }
  const double d = model::distance(c.pos, place);
  const double tt = d / u.uav->speed;
  const double charge = c.charge - battery_.travel_energy(*u.uav, tt);
  if (charge <
      u.uav->battery.reserve + home_energy(u, t.home_dist[static_cast<std::size_t>(slot)]) + kEps)
    return kInf;
  if (dist) *dist = c.dist - d0 + d;
  return c.time + tt;
}

Engine::Approach Engine::best_approach(const UavSched& u, int task, int slot, double start,
                                       double offset) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(task)];
  const Cursor c0 = cursor_before(u, u.items.size());
  const model::Vec3& place = info.task->slot_position(slot);
  Item ex;
  ex.kind = StepKind::execute;
  ex.task = task;
  ex.slot = slot;
  ex.offset = offset;
  ex.length = 0.0;
  ex.anchored = true;
  ex.anchor = start;
  Approach best;
  for (int option = 0; option < 3; ++option) {
    std::vector<Item> ins;
    if (option == 1) {
      // Recharge on the way: free when there is time before the start.
      if (c0.charge >= u.uav->battery.capacity - kEps && !c0.emergency) continue;
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = best_station(c0.pos, place);
      if (rc.station < 0) continue;
      ins.push_back(rc);
    }
    if (info.tool >= 0 && !tool_prefix(u, c0.tool, info.tool, ins)) return best;
    if (option == 2) {
      // Wait landed at the station nearest the place instead of hovering there.
      if (c0.landed && ins.empty()) continue;
      int station = -1;
      const double sd = nearest_station_dist(place, &station);
      if (station < 0) continue;
      Item wt;
      wt.kind = StepKind::wait;
      wt.station = station;
      wt.wait_end = start - sd / u.uav->speed;
      ins.push_back(wt);
    }
    ins.push_back(ex);
    Cursor c = c0;
    bool ok = true;
    for (auto& x : ins) ok = ok && advance(u, c, x);
    if (!ok) continue;
    const double charge = ins.back().charge_end;
    const double dist = c.dist - c0.dist;
    if (charge > best.charge_start + 1e-9 ||
        (std::abs(charge - best.charge_start) <= 1e-9 && dist < best.distance - 1e-9)) {
      best.items = std::move(ins);
      best.charge_start = charge;
      best.distance = dist;
    }
  }
  // A UAV idle on the ground before the start gets an explicit landed wait, so its queue
  // says "wait at the station until ..." rather than leaving it implicit. Costs nothing.
  if (best.items.size() >= 1) {
    const std::size_t last = best.items.size() - 1;
    const Item* before = last > 0 ? &best.items[last - 1] : nullptr;
    const bool landed = before ? before->landed_after : c0.landed;
    const model::Vec3& at = before ? before->place : c0.pos;
    const double idle_from = before ? before->end : c0.time;
    int station = before && before->station >= 0 ? before->station : -1;
    if (station < 0 && landed) {
      for (std::size_t i = 0; i < stations_.size() && station < 0; ++i) {
        if (model::distance(stations_[i], at) <= check::kTolerance) station = static_cast<int>(i);
      }
    }
    const double leave = start - model::distance(at, place) / u.uav->speed;
    if (landed && station >= 0 && (!before || before->kind != StepKind::wait) &&
        leave - idle_from > 1.0) {
      std::vector<Item> items(best.items.begin(),
                              best.items.begin() + static_cast<std::ptrdiff_t>(last));
      Item wt;
      wt.kind = StepKind::wait;
      wt.station = station;
      wt.wait_end = leave;
      items.push_back(wt);
      items.push_back(best.items.back());
      Cursor c = c0;
      bool ok = true;
      for (auto& x : items) ok = ok && advance(u, c, x);
      if (ok) best.items = std::move(items);
    }
  }
  return best;
}

bool Engine::plan_block(int t, int slots, bool continuation) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const bool relay = task.split == SplitPolicy::relay;
  std::vector<std::size_t> saved(uavs_.size());
  for (std::size_t i = 0; i < uavs_.size(); ++i) saved[i] = uavs_[i].items.size();
  const double saved_makespan = makespan_;
  auto rollback = [&] {
    for (std::size_t i = 0; i < uavs_.size(); ++i) uavs_[i].items.resize(saved[i]);
    makespan_ = saved_makespan;
  };

  // Builds the block with one member-selection strategy; returns its estimated cost (inf: failed).
  double lateness = kInf;  // how much later the block must start for a relay to make it
  auto build = [&](int strategy, double delay) -> double {
    lateness = kInf;
    std::vector<int> member(static_cast<std::size_t>(slots), -1);
    const bool charged = strategy != 0;
    double start = std::max(now_, task.arrival_time) + delay;
    double extra_dist = 0.0;
    if (continuation) {
      start = now_;
      for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
        const auto* s = problem_.state.find(uavs_[ui].uav->id);
        if (!s || !s->current_task || *s->current_task != task.id) continue;
        if (!uavs_[ui].usable || !uavs_[ui].items.empty() || s->current_slot < 0 ||
            s->current_slot >= slots)
          return kInf;
        if (member[static_cast<std::size_t>(s->current_slot)] >= 0) return kInf;
        member[static_cast<std::size_t>(s->current_slot)] = static_cast<int>(ui);
      }
      for (int m : member) {
        if (m < 0) return kInf;
      }
    } else {
      std::vector<std::tuple<double, int, double>> ranked;  // score, uav, arrival
      for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
        const UavSched& u = uavs_[ui];
        if (!capable(u, info)) continue;
        ++nodes;
        double dist = 0.0;
        const double a = earliest_arrival(u, info, 0, charged, &dist);
        if (!std::isfinite(a)) continue;
        double score =
            (weights_.makespan + weights_.weighted_completion * task.priority) * a +
            weights_.type_cost * check::fragment_type_cost(problem_, *u.uav, task, task.duration) +
            weights_.travel_distance * dist;
        // Strategy 2: longest endurance first, so weaker UAVs are left to relay.
        if (strategy == 2)
          score = -piece_capacity(u, info, 0, u.uav->battery.capacity) * u.uav->speed;
        ranked.emplace_back(score, static_cast<int>(ui), a);
      }
      if (static_cast<int>(ranked.size()) < slots) return kInf;
      std::sort(ranked.begin(), ranked.end());
      for (int k = 0; k < slots; ++k) {
        const int ui = std::get<1>(ranked[static_cast<std::size_t>(k)]);
        member[static_cast<std::size_t>(k)] = ui;
        const double a =
            earliest_arrival(uavs_[static_cast<std::size_t>(ui)], info, k, charged, nullptr);
        if (!std::isfinite(a)) return kInf;
        start = std::max(start, a);
      }
    }
    const double done = info.done;
    std::vector<double> cut(static_cast<std::size_t>(slots), start);
    std::vector<double> reached(static_cast<std::size_t>(slots), done);
    double type_cost = 0.0;

    // Appends an anchored piece for `ui` at slot k from `at`; false when it cannot work at all.
    auto place_piece = [&](int ui, int k, double at, double offset, const Approach* app) -> bool {
      UavSched& u = uavs_[static_cast<std::size_t>(ui)];
      Approach local;
      if (!app) {
        local = best_approach(u, t, k, at, offset);
        app = &local;
      }
      if (app->items.empty()) return false;
      const double rem = task.duration - offset;
      const double cap = piece_capacity(u, info, k, app->charge_start);
      double w = std::min(rem, cap);
      if (w >= rem - kEps) w = rem;
      if (!(w > kEps) || (w < task.min_fragment && w < rem)) return false;
      if (!relay && w < rem) return false;
      const std::size_t from = u.items.size();
      u.items.insert(u.items.end(), app->items.begin(), app->items.end());
      u.items.back().length = w;
      u.items.back().pinned = continuation && offset == done;
      if (!resimulate(u, from)) {
        u.items.resize(from);
        return false;
      }
      extra_dist += app->distance;
      type_cost += check::fragment_type_cost(problem_, *u.uav, task, w);
      cut[static_cast<std::size_t>(k)] = at + w;
      reached[static_cast<std::size_t>(k)] = offset + w;
      return true;
    };

    for (int k = 0; k < slots; ++k) {
      const int ui = member[static_cast<std::size_t>(k)];
      if (continuation) {
        // Continue in place: the first step is the task itself, starting now, no travel.
        Approach app;
        Item ex;
        ex.kind = StepKind::execute;
        ex.task = t;
        ex.slot = k;
        ex.offset = done;
        ex.anchored = true;
        ex.anchor = now_;
        Cursor c = cursor_before(uavs_[static_cast<std::size_t>(ui)], 0);
        if (!advance(uavs_[static_cast<std::size_t>(ui)], c, ex)) return kInf;
        app.charge_start = ex.charge_end;
        app.items.push_back(ex);
        if (!place_piece(ui, k, start, done, &app)) return kInf;
      } else if (!place_piece(ui, k, start, done, nullptr)) {
        return kInf;
      }
    }
    // Relays, in time order of the cuts.
    for (int guard = 0; guard < 64 * slots; ++guard) {
      int k = -1;
      for (int j = 0; j < slots; ++j) {
        if (reached[static_cast<std::size_t>(j)] >= task.duration - kEps) continue;
        if (k < 0 || cut[static_cast<std::size_t>(j)] < cut[static_cast<std::size_t>(k)]) k = j;
      }
      if (k < 0) break;
      const double at = cut[static_cast<std::size_t>(k)];
      const double offset = reached[static_cast<std::size_t>(k)];
      const double rem = task.duration - offset;
      const int leaving = member[static_cast<std::size_t>(k)];
      int best = -1;
      Approach best_app;
      double best_work = 0.0;
      for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
        if (static_cast<int>(ui) == leaving || !capable(uavs_[ui], info)) continue;
        ++nodes;
        Approach app = best_approach(uavs_[ui], t, k, at, offset);
        if (app.items.empty()) continue;
        const double w = std::min(rem, piece_capacity(uavs_[ui], info, k, app.charge_start));
        if (!(w > kEps) || (w < task.min_fragment && w < rem)) continue;
        if (w > best_work + 1e-9 ||
            (std::abs(w - best_work) <= 1e-9 && best >= 0 && app.distance < best_app.distance)) {
          best = static_cast<int>(ui);
          best_work = w;
          best_app = std::move(app);
        }
      }
      if (best < 0) {
        for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
          if (static_cast<int>(ui) == leaving || !capable(uavs_[ui], info)) continue;
          const double a = earliest_arrival(uavs_[ui], info, k, true, nullptr);
          if (std::isfinite(a) && a > at) lateness = std::min(lateness, a - at);
        }
        return kInf;
      }
      // The relieved member leaves to recharge at the station nearest its viewpoint.
      UavSched& old = uavs_[static_cast<std::size_t>(leaving)];
      int station = -1;
      nearest_station_dist(task.slot_position(k), &station);
      if (station >= 0) {
        Item rc;
        rc.kind = StepKind::recharge;
        rc.station = station;
        Cursor c = cursor_before(old, old.items.size());
        if (advance(old, c, rc)) {
          old.items.push_back(rc);
          extra_dist +=
              model::distance(task.slot_position(k), stations_[static_cast<std::size_t>(station)]);
        }
      }
      // The relay may have changed because the leaving UAV's recharge does not affect it.
      if (!place_piece(best, k, at, offset, &best_app)) return kInf;
      member[static_cast<std::size_t>(k)] = best;
    }
    double end = start;
    for (int j = 0; j < slots; ++j) {
      if (reached[static_cast<std::size_t>(j)] < task.duration - kEps) return kInf;
      end = std::max(end, cut[static_cast<std::size_t>(j)]);
    }
    refresh_makespan();
    const double shortfall =
        weights_.crew_shortfall * task.priority * (task.crew_size - slots) * (task.duration - done);
    return weights_.type_cost * type_cost + completion_cost(info, end) +
           weights_.travel_distance * extra_dist +
           weights_.makespan * (makespan_ - saved_makespan) + shortfall;
  };

  // Strategies: 0 nearest members as they are; 1 nearest members recharged first; 2 longest
  // endurance first. When only a late relay is missing, the block is delayed (members wait).
  const int strategies = continuation ? 1 : 3;
  double best_cost = kInf;
  int best_strategy = -1;
  double best_delay = 0.0;
  for (int s = 0; s < strategies; ++s) {
    double delay = 0.0;
    for (int attempt = 0; attempt < 4; ++attempt) {
      const double cost = build(s, delay);
      rollback();
      if (cost < best_cost - 1e-12) {
        best_cost = cost;
        best_strategy = s;
        best_delay = delay;
      }
      if (std::isfinite(cost) || continuation || !std::isfinite(lateness)) break;
      delay += lateness + 1e-3;
    }
  }
  if (best_strategy < 0) return false;
  build(best_strategy, best_delay);
  tasks_[static_cast<std::size_t>(t)].covered = true;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Failures.

void Engine::fail(int t) {
  TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  ++failures_;
  int capable_count = 0;
  bool tool_reachable = info.tool < 0 || tool_depot_[static_cast<std::size_t>(info.tool)] >= 0;
  bool in_range = false;
  int whole = 0;  // capable UAVs that can do all the remaining work on one battery
  for (const auto& u : uavs_) {
    const model::UavState* s = problem_.state.find(u.uav->id);
    if (!s || !s->available || !u.uav->has_capability(task.capability)) continue;
    ++capable_count;
    if (info.tool >= 0 && u.initial.tool == info.tool) tool_reachable = true;
    // Full battery from the nearest station: go, work (all of it unless relays may cut), return.
    const double need_work = task.split == SplitPolicy::none ? task.duration - info.done : kEps;
    const double round_trip = 2.0 * home_energy(u, info.home_dist[0]);
    const double spare = u.uav->battery.capacity - u.uav->battery.reserve - round_trip;
    // A tool is fetched on its own leg: station, depot, back to a station (recharge), then the
    // task.
    bool tool_leg = true;
    if (info.tool >= 0 && u.initial.tool != info.tool &&
        tool_depot_[static_cast<std::size_t>(info.tool)] >= 0) {
      const auto depot = static_cast<std::size_t>(tool_depot_[static_cast<std::size_t>(info.tool)]);
      tool_leg = u.uav->battery.capacity - u.uav->battery.reserve >=
                 2.0 * home_energy(u, depot_home_[depot]) +
                     battery_.hover_energy(*u.uav, problem_.scenario.tool_handling_time);
    }
    if (tool_leg && spare >= battery_.work_energy(*u.uav, need_work)) in_range = true;
    if (tool_leg && spare >= battery_.work_energy(*u.uav, task.duration - info.done)) ++whole;
  }
  Unplaced out{t, model::UnassignableReason::other, ""};
  if (banned.count(task.id)) {
    out.detail = "removed by the planner's feasibility safety net";
  } else if (capable_count == 0) {
    out.reason = model::UnassignableReason::no_capable_uav;
    out.detail = "no available UAV has capability \"" + task.capability + "\"";
  } else if (!tool_reachable) {
    out.reason = model::UnassignableReason::tool_missing;
    out.detail = "no depot keeps tool \"" + *task.tool + "\" and no capable UAV carries it";
  } else if (task.hard_crew && capable_count < task.crew_size) {
    out.reason = model::UnassignableReason::crew_unavailable;
    out.detail = "crew of " + std::to_string(task.crew_size) + " but only " +
                 std::to_string(capable_count) + " capable UAV(s)";
  } else if (!in_range) {
    out.reason = model::UnassignableReason::out_of_range;
    out.detail = "no capable UAV can reach it, work and return to a station on a full battery";
  } else if (whole < task.crew_size && capable_count <= task.crew_size) {
    out.reason = model::UnassignableReason::out_of_range;
    out.detail = "longer than one battery allows and no spare capable UAV to relay";
  } else {
    out.detail = "no feasible position in any capable UAV's schedule";
  }
  unplaced_.push_back(std::move(out));
}

// ---------------------------------------------------------------------------------------------
// Improvement: relocate single-UAV tasks.

void Engine::improve() {
  const double t0 = options_.clock ? options_.clock() : 0.0;
  auto out_of_time = [&] {
    return options_.clock && options_.time_limit_seconds > 0.0 &&
           options_.clock() - t0 > options_.time_limit_seconds;
  };
  // Per-UAV part of the estimated cost that a relocation can change.
  auto uav_cost = [&](const UavSched& u) {
    double cost = u.items.empty() ? 0.0 : weights_.travel_distance * u.items.back().dist_cum;
    for (const auto& it : u.items) {
      if (it.kind == StepKind::execute && it.last_piece && !it.anchored) {
        cost += completion_cost(tasks_[static_cast<std::size_t>(it.task)], it.end);
      }
    }
    return cost;
  };
  std::uint64_t iterations = 0;
  bool improved = true;
  while (improved && iterations < options_.improvement_iterations && !out_of_time()) {
    improved = false;
    for (std::size_t ui = 0; ui < uavs_.size() && iterations < options_.improvement_iterations;
         ++ui) {
      for (std::size_t i = 0;
           i < uavs_[ui].items.size() && iterations < options_.improvement_iterations; ++i) {
        UavSched& u = uavs_[ui];
        const Item item = u.items[i];
        if (item.kind != StepKind::execute || item.anchored || item.pinned || !item.last_piece)
          continue;
        const TaskInfo& info = tasks_[static_cast<std::size_t>(item.task)];
        if (info.tool >= 0 || info.task->split != SplitPolicy::none || info.task->crew_size != 1)
          continue;
        if (i == 0 && u.current_priority > 0.0) continue;
        ++iterations;
        if ((iterations & 63) == 0 && out_of_time()) return;
        const std::vector<Item> backup = u.items;
        const double before = uav_cost(u) + weights_.makespan * makespan_;
        u.items.erase(u.items.begin() + static_cast<std::ptrdiff_t>(i));
        if (!resimulate(u, i)) {
          u.items = backup;
          continue;
        }
        const double saved_makespan = makespan_;
        refresh_makespan();
        // Gain of removing it: its own completion and type cost, the shift of later work, travel.
        const double gain = before - (uav_cost(u) + weights_.makespan * makespan_) +
                            weights_.type_cost * check::fragment_type_cost(problem_, *u.uav,
                                                                           *info.task, item.length);
        // Only strict improvements count, so the bar starts at the gain: pruning does the rest.
        Candidate best;
        best.cost = gain - 1e-6;
        for (std::size_t vi = 0; vi < uavs_.size(); ++vi)
          eval_single(item.task, static_cast<int>(vi), best, true);
        if (best.uav >= 0) {
          commit(best);
          ++moves;
          improved = true;
        } else {
          u.items = backup;
          makespan_ = saved_makespan;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Repair: load a previous plan.

bool Engine::load(const model::Plan& previous, const std::set<std::string>& drop) {
  std::unordered_map<std::string, int> task_index;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (tasks_[t].open) task_index.emplace(tasks_[t].task->id, static_cast<int>(t));
  }
  auto find_index = [](const std::vector<std::string>& ids, const std::string& id) {
    const auto it = std::find(ids.begin(), ids.end(), id);
    return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
  };
  for (auto& u : uavs_) {
    if (!u.usable) continue;
    const model::UavPlan* plan = previous.find(u.uav->id);
    if (!plan) continue;
    for (const auto& step : plan->steps) {
      if (step.end <= now_ + kEps && !(step.kind == StepKind::execute && step.start >= now_))
        continue;
      Item it;
      it.kind = step.kind;
      switch (step.kind) {
        case StepKind::execute: {
          const auto found = task_index.find(step.task);
          if (found == task_index.end() || drop.count(step.task)) continue;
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
            if (!(it.length > kEps)) continue;
          }
          it.last_piece = it.offset + it.length >= task.duration - check::kTolerance;
          info.covered = true;
          break;
        }
        case StepKind::recharge:
          it.station = find_index(station_ids_, step.station);
          if (it.station < 0) return false;
          break;
        case StepKind::wait:
          it.station = step.station.empty() ? -1 : find_index(station_ids_, step.station);
          if (!step.station.empty() && it.station < 0) return false;
          it.wait_end = step.end;
          break;
        case StepKind::pick_tool:
        case StepKind::drop_tool:
          it.tool = find_index(tool_ids_, step.tool);
          if (it.tool < 0) return false;
          break;
      }
      u.items.push_back(it);
    }
    if (!resimulate(u, 0)) return false;
  }
  refresh_makespan();
  return true;
}

// ---------------------------------------------------------------------------------------------
// Output.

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

}  // namespace linecrew::planner::detail
