// The shared evaluation core of every greedy construction: where a UAV is between items, the
// arithmetic of one item from there (check::leg_over and the battery model, as the derived
// timeline does it), re-timing a suffix, stations, tools, and the objective's terms a candidate
// changes.
#include <algorithm>
#include <cmath>
#include <map>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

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
  if (!u.usable || !u.has_capability[static_cast<std::size_t>(t.capability)]) return false;
  if (!t.excluded_uavs.empty() && std::binary_search(t.excluded_uavs.begin(), t.excluded_uavs.end(),
                                                     static_cast<int>(&u - uavs_.data())))
    return false;
  if (t.tool < 0) return true;
  return u.initial.tool == t.tool || tool_depot_[static_cast<std::size_t>(t.tool)] >= 0;
}

const std::vector<int>& Engine::capable_uavs(int t) {
  if (capable_task_ == t) return capable_uavs_;
  capable_task_ = t;
  capable_uavs_.clear();
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui)
    if (capable(uavs_[ui], info)) capable_uavs_.push_back(static_cast<int>(ui));
  return capable_uavs_;
}

void Engine::exclude(const std::set<std::pair<std::string, std::string>>& pairs) {
  // Indices once, so that capable() (asked for every UAV at every cut) compares no strings.
  // Most runs exclude nothing: no id maps for them.
  if (pairs.empty()) return;
  std::map<std::string, int> uav_index;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui)
    uav_index[uavs_[ui].uav->id] = static_cast<int>(ui);
  std::map<std::string, std::vector<std::size_t>> task_index;
  for (std::size_t ti = 0; ti < tasks_.size(); ++ti) task_index[tasks_[ti].task->id].push_back(ti);
  for (const auto& [task, uav] : pairs) {
    const auto t = task_index.find(task);
    const auto v = uav_index.find(uav);
    if (t == task_index.end() || v == uav_index.end()) continue;
    for (const std::size_t ti : t->second) tasks_[ti].excluded_uavs.push_back(v->second);
  }
  for (auto& info : tasks_) {
    std::sort(info.excluded_uavs.begin(), info.excluded_uavs.end());
    info.excluded_uavs.erase(std::unique(info.excluded_uavs.begin(), info.excluded_uavs.end()),
                             info.excluded_uavs.end());
  }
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

double Engine::piece_capacity(const UavSched& u, const TaskInfo& t, int slot,
                              double charge_start) const {
  const double spare = charge_start - u.uav->battery.reserve -
                       home_energy(u, t.home_dist[static_cast<std::size_t>(slot)]) - 4.0 * kEps;
  if (!(spare > 0.0)) return 0.0;
  return battery_.work_seconds_for(*u.uav, spare) * (1.0 - 1e-12);
}

Item Engine::execute_item(int task, int slot, double offset) const {
  Item ex;
  ex.kind = StepKind::execute;
  ex.task = task;
  ex.slot = slot;
  ex.offset = offset;
  return ex;
}

bool Engine::locate(const Cursor& c, Item& it, double& home) const {
  home = 0.0;
  switch (it.kind) {
    case StepKind::execute: {
      const TaskInfo& info = tasks_[static_cast<std::size_t>(it.task)];
      it.place = info.task->slot_position(it.slot);
      home = info.home_dist[static_cast<std::size_t>(it.slot)];
      it.near_station = info.home_station[static_cast<std::size_t>(it.slot)];
      break;
    }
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
  return true;
}

bool Engine::item_start(const Cursor& c, const Item& it, double earliest, double& start) const {
  start = earliest;
  if (it.kind == StepKind::execute) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(it.task)];
    if (it.anchored) {
      if (earliest > it.anchor + kEps) return false;
      start = it.anchor;
    } else {
      start = std::max(earliest, info.task->arrival_time);
    }
    if (info.task->tool && c.tool != info.tool) return false;
  } else if (it.kind == StepKind::pick_tool) {
    if (c.tool >= 0) return false;
  } else if (it.kind == StepKind::drop_tool) {
    if (c.tool != it.tool) return false;
  }
  return true;
}

bool Engine::advance(const UavSched& u, Cursor& c, Item& it) const {
  if (!locate(c, it, it.home)) return false;
  return advance_located(u, c, it);
}

bool Engine::advance_located(const UavSched& u, Cursor& c, Item& it) const {
  const model::Uav& v = *u.uav;
  const double home = it.home;
  const double d = model::distance(c.pos, it.place);
  double start = 0.0;
  const double earliest = c.time + d / v.speed;
  if (!item_start(c, it, earliest, start)) return false;
  // The derived timeline's own rule (landed UAVs leave just in time, airborne ones hover).
  const check::Leg leg = check::leg_over(v, d, c.time, c.charge, c.landed, start, battery_);
  const double charge_start = leg.charge_at_start;
  const ItemEnd ends = item_end(v, it, start, charge_start);
  const double end = ends.time;
  const double charge_end = ends.charge;
  const double reserve = v.battery.reserve;
  if (it.kind == StepKind::recharge) {
    const double lowest = std::min(leg.charge_at_arrival, charge_start);
    // A stranded start may spend its reserve on the way to a first recharge: the validator's
    // own rule (floor 0, its tolerance), so the planner sends it exactly when the validator
    // says a station is reachable. Otherwise keep the planning margin above reserve.
    if (c.emergency ? !check::at_least(lowest, 0.0) : lowest < reserve + kEps) return false;
    it.margin = c.emergency ? kInf : lowest - (reserve + kEps);
  } else {
    if (c.emergency) return false;  // a UAV below reserve must fly straight to a recharge
    // Invariant: after every item the UAV can still reach a station above reserve, so a
    // recharge can always be appended later.
    const double needed = reserve + home_energy(u, home) + kEps;
    if (charge_end < needed) return false;
    it.margin = charge_end - needed;
  }
  it.start = start;
  it.end = end;
  it.charge_start = charge_start;
  it.charge_end = charge_end;
  pass_item(c, it, d, earliest, leg.hover);
  return true;
}

Engine::ItemEnd Engine::item_end(const model::Uav& v, const Item& it, double start,
                                 double charge_start) const {
  switch (it.kind) {
    case StepKind::execute:
      return {start + it.length, charge_start - battery_.work_energy(v, it.length)};
    case StepKind::recharge:
      return {start + battery_.recharge_duration(v, charge_start), v.battery.capacity};
    case StepKind::pick_tool:
    case StepKind::drop_tool: {
      const double end = start + problem_.scenario.tool_handling_time;
      return {end, charge_start - battery_.hover_energy(v, end - start)};
    }
    case StepKind::wait: {
      const double end = std::max(start, it.wait_end);
      return {end, it.station >= 0 ? charge_start
                                   : charge_start - battery_.hover_energy(v, end - start)};
    }
  }
  return {start, charge_start};
}

void Engine::pass_item(Cursor& c, Item& it, double d, double earliest, double hover) const {
  const double start = it.start;
  const double end = it.end;
  const bool floating = it.kind != StepKind::execute || !it.anchored;
  if (!floating) {
    it.slack = it.anchor + kEps - earliest;
  } else {
    it.slack = (it.kind == StepKind::wait ? end : start) - earliest;
  }
  const bool on_ground = c.landed && d <= check::kTolerance;
  it.hovers =
      (hover > 0.0 && !on_ground) || (it.kind == StepKind::wait && it.station < 0 && end > start);
  it.passes_delay = floating && start == earliest && (it.kind != StepKind::wait || end == start);
  it.delay_weight =
      it.kind == StepKind::execute && it.last_piece && !it.anchored
          ? weights_.weighted_completion * tasks_[static_cast<std::size_t>(it.task)].task->priority
          : 0.0;
  c.dist += d;
  it.dist_cum = c.dist;
  if (it.kind == StepKind::execute) c.max_exec_end = std::max(c.max_exec_end, end);
  it.max_exec_end = c.max_exec_end;
  if (it.kind == StepKind::pick_tool) c.tool = it.tool;
  if (it.kind == StepKind::drop_tool) c.tool = -1;
  if (it.kind == StepKind::execute) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(it.task)];
    const model::Task& task = *info.task;
    if (task.kind == model::TaskKind::deliver && task.tool &&
        check::completes_task(task, it.offset, it.length, info.done))
      c.tool = -1;  // handed over
  }
  it.tool_after = c.tool;
  it.landed_after = it.kind == StepKind::recharge || (it.kind == StepKind::wait && it.station >= 0);
  c.pos = it.place;
  c.near_station = it.near_station;
  c.time = end;
  c.charge = it.charge_end;
  c.landed = it.landed_after;
  if (it.kind == StepKind::recharge) c.emergency = false;
}

bool Engine::resimulate(UavSched& u, std::size_t from) {
  return first_unfit(u, from) == u.items.size();
}

std::size_t Engine::first_unfit(UavSched& u, std::size_t from) {
  Cursor c = cursor_before(u, from);
  std::vector<Item>& items = u.items.edit_from(from);
  for (std::size_t i = from; i < items.size(); ++i) {
    if (!advance(u, c, items[i])) return i;
  }
  return items.size();
}

void Engine::refresh_makespan() {
  makespan_ = now_;
  for (const auto& u : uavs_) {
    if (!u.items.empty()) makespan_ = std::max(makespan_, u.items.back().max_exec_end);
  }
}

}  // namespace linecrew::planner::greedy
