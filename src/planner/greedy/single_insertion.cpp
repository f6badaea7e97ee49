// Single-UAV insertion: one UAV does the whole (remaining) task in one piece, inserted at the
// least-cost position of any capable UAV's schedule; the later items of that schedule are
// re-timed from there in O(suffix) with an early abort once the partial cost loses.
#include <algorithm>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

Engine::Proposal Engine::propose_single(int t) {
  Candidate best;
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const bool middle = info.tool < 0;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui)
    eval_single(t, static_cast<int>(ui), best, middle);
  Proposal p;
  if (best.uav < 0) return p;
  p.busy = best.busy;
  p.single = std::move(best);
  p.cost = p.single.cost + shortfall_cost(info, 1) + interruption_cost(p, t);
  return p;
}

void Engine::eval_single(int t, int ui, Candidate& best, bool allow_middle) {
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  if (!capable(u, info)) return;
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const double type_cost =
      weights_.type_cost * check::fragment_type_cost(problem_, *u.uav, task, work);
  const std::size_t n = u.items.size();
  std::size_t first = 0;
  while (first < n && u.items[first].pinned) ++first;
  for (std::size_t p = allow_middle ? first : n; p <= n; ++p) {
    if (!eval_single_at(t, ui, p, type_cost, best)) break;
  }
}

bool Engine::eval_single_at(int t, int ui, std::size_t p, double type_cost, Candidate& best) {
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const std::size_t n = u.items.size();
  const model::Vec3& place = task.slot_position(0);
  const Cursor c = cursor_before(u, p);
  // Lower bound without travel; monotone in p because item end times never decrease.
  const double lb_end = std::max(c.time, task.arrival_time) + work;
  const double lb = type_cost + completion_cost(info, lb_end) +
                    weights_.makespan * std::max(0.0, lb_end - makespan_);
  if (lb >= best.cost) return false;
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
  if (lb2 >= best.cost) return true;
  Item ex;
  ex.kind = StepKind::execute;
  ex.task = t;
  ex.offset = info.done;
  ex.length = work;
  ex.last_piece = true;
  // Variants (bits): 1 = recharge first; 2 = (tool tasks) recharge after fetching the tool.
  // The plain variant wins when feasible; otherwise the cheapest of the others.
  const int options = info.tool >= 0 && c.tool != info.tool ? 4 : 2;
  std::vector<Item>& ins = insertion_scratch_;
  for (int option = 0; option < options; ++option) {
    ++nodes;
    bool stop = false;
    if (!single_variant(u, info, c, option, ex, ins, stop)) {
      if (stop) break;
      continue;
    }
    Cursor w = c;
    bool ok = true;
    for (auto& x : ins) ok = ok && advance(u, w, x);
    if (!ok) continue;
    const double own = type_cost + j3 + completion_cost(info, ins.back().end);
    double end = 0.0;
    const double cost =
        suffix_cost(u, p, w, own, weights_.travel_distance * detour, best.cost, end);
    if (!(cost < kInf)) continue;
    if (cost < best.cost - 1e-12) {
      best.cost = cost;
      best.uav = ui;
      best.pos = p;
      best.items = ins;
      best.busy = end - (n ? u.items.back().end : u.initial.time);
    }
    if (option == 0) break;
  }
  return true;
}

bool Engine::single_variant(const UavSched& u, const TaskInfo& info, const Cursor& c, int option,
                            const Item& ex, std::vector<Item>& ins, bool& stop) const {
  ins.clear();
  const model::Vec3& place = info.task->slot_position(0);
  if (option & 1) {
    if (c.charge >= u.uav->battery.capacity - kEps && !c.emergency) return false;
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = detour_station(c, info.home_station[0], place);
    if (rc.station < 0) return false;
    ins.push_back(rc);
  } else if (c.emergency) {
    return false;
  }
  if (info.tool >= 0 && !tool_prefix(u, c.tool, info.tool, ins)) {
    stop = true;
    return false;
  }
  if (option & 2) {
    Item rc;
    rc.kind = StepKind::recharge;
    const int depot = tool_depot_[static_cast<std::size_t>(info.tool)];
    const int near_depot = depot_station_[static_cast<std::size_t>(depot)];
    rc.station =
        near_depot >= 0 && info.home_station[0] >= 0 &&
                model::distance(stations_[static_cast<std::size_t>(info.home_station[0])], place) <
                    model::distance(stations_[static_cast<std::size_t>(near_depot)], place)
            ? info.home_station[0]
            : near_depot;
    if (rc.station < 0) {
      stop = true;
      return false;
    }
    ins.push_back(rc);
  }
  ins.push_back(ex);
  return true;
}

double Engine::suffix_cost(const UavSched& u, std::size_t p, Cursor w, double cost, double floor,
                           double bar, double& end) const {
  const std::size_t n = u.items.size();
  const double old_dist = n ? u.items.back().dist_cum : 0.0;
  // Later work only gets later, so the partial cost is a lower bound: stop once it loses.
  for (std::size_t i = p; i < n; ++i) {
    Item x = u.items[i];
    if (!advance(u, w, x)) return kInf;
    if (x.kind == StepKind::execute && x.last_piece && !x.anchored) {
      const auto& other = tasks_[static_cast<std::size_t>(x.task)];
      cost += completion_cost(other, x.end) - completion_cost(other, u.items[i].end);
      if (cost + floor >= bar) return kInf;
    }
  }
  cost += weights_.travel_distance * (w.dist - old_dist) +
          weights_.makespan * (std::max(makespan_, w.max_exec_end) - makespan_);
  end = w.time;
  return cost;
}

}  // namespace linecrew::planner::greedy
