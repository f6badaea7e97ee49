// Problem digest: UAVs, twins, tasks and which construction builds each task's blocks; which
// tasks no plan of the model (or of the space) can hold.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "linecrew/check/timeline.hpp"
#include "search.hpp"

namespace linecrew::planner::exact {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 29;
  return h;
}

Search::Search(const model::Problem& problem, const PlannerOptions& options,
               const ExactOptions& exact, ExactStats& stats, Deadline deadline)
    : problem_(problem),
      options_(options),
      exact_(exact),
      stats_(stats),
      battery_(options.battery_model()),
      weights_(options.weights.value_or(problem.scenario.weights)),
      t0_(problem.state.time),
      deadline_(deadline) {}

int Search::tool_index(const std::string& name) {
  for (std::size_t i = 0; i < tools_.size(); ++i) {
    if (tools_[i] == name) return static_cast<int>(i);
  }
  tools_.push_back(name);
  const model::ToolDepot* depot = problem_.scenario.world.depot_of_tool(name);
  tool_depot_.push_back(depot ? std::optional<Vec3>(depot->position) : std::nullopt);
  return static_cast<int>(tools_.size()) - 1;
}

int Search::fragment_cap(const TaskInfo& info) const {
  return info.task->split == model::SplitPolicy::relay
             ? std::clamp(exact_.max_relay_fragments, 1, 16)
             : 1;
}

void Search::setup_uavs() {
  const auto n = problem_.scenario.uavs.size();
  uavs_.resize(n);
  cursors_.resize(n);
  steps_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    UavInfo& info = uavs_[i];
    info.uav = &problem_.scenario.uavs[i];
    info.state = problem_.state.find(info.uav->id);
    info.usable = info.state && info.state->available;
    if (!info.state) continue;
    Cursor& c = cursors_[i];
    c.pos = info.state->position;
    c.time = std::max(info.state->ready_time, t0_);
    c.charge = info.state->charge;
    c.tool = info.state->tool ? tool_index(*info.state->tool) : -1;
    c.landed = info.state->landed;
    c.emergency =
        c.charge < info.uav->battery.reserve - check::kTolerance ||
        (!c.landed && c.charge < info.uav->battery.reserve +
                                     home_energy(static_cast<int>(i), c.pos) - check::kTolerance);
  }
}

void Search::find_twins() {
  // Interchangeable UAVs: same description apart from the id, same state, no work in progress.
  const auto n = uavs_.size();
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = j; i-- > 0;) {
      if (!uavs_[i].usable || !uavs_[j].usable) continue;
      model::UavState sa = *uavs_[i].state;
      model::UavState sb = *uavs_[j].state;
      sa.uav = sb.uav;
      model::Uav ua = *uavs_[i].uav;
      ua.id = uavs_[j].uav->id;
      if (ua == *uavs_[j].uav && sa == sb && !sa.current_task) {
        uavs_[j].twin = static_cast<int>(i);
        break;
      }
    }
  }
}

TaskInfo Search::describe_task(const model::Task& task) {
  TaskInfo info;
  info.task = &task;
  info.done = problem_.state.done(task.id);
  info.remaining = task.duration - info.done;
  for (int k = 0; k < task.crew_size; ++k) info.slots.push_back(task.slot_position(k));
  info.same_viewpoints = true;
  for (const auto& p : info.slots) {
    info.slot_station.push_back(nearest_station(p));
    info.same_viewpoints = info.same_viewpoints && p == info.slots.front();
  }
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (uavs_[i].usable && uavs_[i].uav->has_capability(task.capability)) {
      info.capable.push_back(static_cast<int>(i));
    }
  }
  if (task.tool) info.tool = tool_index(*task.tool);
  info.min_type_cost = info.capable.empty() ? 0.0 : kInf;
  for (int u : info.capable) {
    info.min_type_cost = std::min(info.min_type_cost,
                                  problem_.scenario.type_costs.cost(uavs_[u].uav->type, task.kind));
  }
  return info;
}

void Search::classify(TaskInfo& info) {
  const model::Task& task = *info.task;
  const int needed = task.hard_crew ? task.crew_size : 1;
  const int capable = static_cast<int>(info.capable.size());
  auto out = [&info](bool proven, model::UnassignableReason reason, std::string detail) {
    info.forced_out = true;
    info.proven = proven;
    info.reason = reason;
    info.detail = std::move(detail);
  };
  using R = model::UnassignableReason;
  if (info.capable.empty()) {
    out(true, R::no_capable_uav, "no available UAV has \"" + task.capability + "\"");
  } else if (info.tool >= 0 && !tool_depot_[info.tool]) {
    out(true, R::tool_missing, "no depot keeps \"" + *task.tool + "\"");
  } else if (capable < needed) {
    out(true, R::crew_unavailable, "needs " + std::to_string(needed) + " capable UAVs");
  } else if (info.remaining <= check::kTolerance) {
    out(true, R::other, "no work left but not finished");  // cannot be planned
  } else if (task.split == model::SplitPolicy::fragment) {
    info.kind = BlockKind::fragment;
    int can_work = 0;
    for (int u : info.capable) {
      double best = 0.0;
      for (const auto& vp : info.slots) best = std::max(best, longest_sortie(u, vp));
      can_work += best > check::kTolerance ? 1 : 0;
    }
    if (can_work < needed) {
      out(true, R::out_of_range,
          "exact: only " + std::to_string(can_work) +
              " capable UAV(s) can work at the task and "
              "still land above reserve, even on a full battery; the crew needs " +
              std::to_string(needed));
    }
  } else if (!crew_can_cover(info, needed, fragment_cap(info))) {
    // One piece per slot and no spare UAV to relieve a member: the chains' condition is then
    // a condition of the model.
    const bool no_relief = task.split == model::SplitPolicy::none || capable == needed;
    if (no_relief && !crew_can_cover(info, needed, 1)) {
      out(true, R::out_of_range,
          "exact: no crew of capable UAVs holds the " + std::to_string(info.remaining) +
              " s of work in one piece per slot (longest sortie on the most favourable charge, "
              "landing above reserve)" +
              (task.split == model::SplitPolicy::relay ? " and no spare UAV can relieve one" : ""));
    } else if (task.split == model::SplitPolicy::relay) {
      info.kind = BlockKind::rotation;  // members must cut early and rotate
    } else {
      out(false, R::other, "exact: outside the searched space");
    }
  }
}

void Search::setup_costs() {
  const auto n = uavs_.size();
  // Travel bound: a slot is reached from some other place a UAV can be at.
  std::vector<Vec3> places = stations_;
  for (const auto& d : problem_.scenario.world.depots) places.push_back(d.position);
  for (auto& info : tasks_) {
    for (const auto& p : info.slots) {
      double best = kInf;
      for (const auto& q : places) best = std::min(best, model::distance(p, q));
      for (const auto& other : tasks_) {
        if (&other == &info) continue;
        for (const auto& q : other.slots) best = std::min(best, model::distance(p, q));
      }
      info.slot_min_dist.push_back(best);
    }
  }
  type_cost_.assign(n, std::vector<double>(tasks_.size(), 0.0));
  current_task_.assign(n, -1);
  interruption_.assign(n, std::nullopt);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      type_cost_[i][t] =
          problem_.scenario.type_costs.cost(uavs_[i].uav->type, tasks_[t].task->kind);
    }
    const model::UavState* state = uavs_[i].state;
    if (!state || !state->current_task) continue;
    const model::Task* current = problem_.find_task(*state->current_task);
    if (!current || finished(*current)) continue;
    interruption_[i] = weights_.interruption * current->priority;
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      if (tasks_[t].task->id != *state->current_task) continue;
      current_task_[i] = static_cast<int>(t);
      tasks_[t].in_progress = true;
    }
  }
}

void Search::setup_energy_limits() {
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (!uavs_[i].usable) continue;
    const auto& b = uavs_[i].uav->battery;
    energy_.min_work_rate = std::min(energy_.min_work_rate, b.work_rate);
    energy_.max_capacity = std::max(energy_.max_capacity, b.capacity);
    energy_.min_fixed = std::min(energy_.min_fixed, b.recharge_fixed_time);
    energy_.max_rate = std::max(energy_.max_rate, b.recharge_rate);
  }
  energy_.valid = energy_.max_capacity > 0.0 && energy_.max_rate > 0.0 &&
                  energy_.min_work_rate >= 0.0 && energy_.min_fixed >= 0.0 &&
                  std::isfinite(energy_.min_work_rate);
}

void Search::setup() {
  for (const auto& st : problem_.scenario.world.stations) {
    stations_.push_back(st.position);
    station_ids_.push_back(st.id);
  }
  constant_rate_ = dynamic_cast<const battery::ConstantRateBattery*>(&battery_) != nullptr;
  setup_uavs();
  find_twins();
  std::vector<std::string> seen;
  for (const auto& task : problem_.tasks) {
    if (std::find(seen.begin(), seen.end(), task.id) != seen.end()) continue;
    seen.push_back(task.id);
    if (finished(task)) continue;
    tasks_.push_back(describe_task(task));
  }
  if (tasks_.size() > 64) {
    throw std::invalid_argument("exact planner: at most 64 tasks (this problem has " +
                                std::to_string(tasks_.size()) + "); use the greedy planner");
  }
  if (problem_.scenario.uavs.size() > 32) {
    throw std::invalid_argument("exact planner: at most 32 UAVs (this problem has " +
                                std::to_string(problem_.scenario.uavs.size()) +
                                "); use the greedy planner");
  }
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    TaskInfo& info = tasks_[t];
    classify(info);
    if (info.kind != BlockKind::rotation || info.forced_out) continue;
    setup_rotation(info);
    if (!rotation_possible(static_cast<int>(t))) {
      info.forced_out = true;  // outside the space, not proven for the model
      info.reason = model::UnassignableReason::other;
      info.detail = "exact: outside the searched space (no relay rotation on the grid of " +
                    std::to_string(std::max(2, exact_.relay_grid)) + " cut points with at most " +
                    std::to_string(fragment_cap(info)) + " members per slot holds it)";
    }
  }
  setup_costs();
  initial_cursors_ = cursors_;
  setup_energy_limits();
}

double Search::longest_sortie(int u, const Vec3& vp) const {
  // The charge at the viewpoint is at most the initial charge less the direct flight from the
  // start, or (after any recharge) a full battery less the flight from the nearest station
  // (constant-rate travel energy: any detour costs more); the piece must end with the energy
  // to land above reserve. Other batteries: a full battery, travel ignored.
  const model::Uav& uav = *uavs_[u].uav;
  const model::UavState& state = *uavs_[u].state;
  double spare = std::max(uav.battery.capacity, state.charge) - uav.battery.reserve;
  if (constant_rate_) {
    double from_station = -kInf;
    for (const auto& st : stations_) {
      from_station =
          std::max(from_station, uav.battery.capacity - battery_.travel_energy(uav, tt(u, st, vp)));
    }
    const double charge = std::max(
        state.charge - battery_.travel_energy(uav, tt(u, state.position, vp)), from_station);
    spare = charge - uav.battery.reserve - home_energy(u, vp);
  }
  return battery_.work_seconds_for(uav, std::max(0.0, spare) + check::kTolerance);
}

bool Search::crew_can_cover(const TaskInfo& info, int needed, int cap) const {
  const std::size_t k = info.capable.size();
  const std::size_t slots = info.slots.size();
  if (needed <= 0 || static_cast<std::size_t>(needed) > slots) return true;
  double leaves = 1.0;
  for (std::size_t i = 0; i < k; ++i) leaves *= static_cast<double>(slots + 1);
  if (leaves > 2e5) return true;  // not worth it: assume coverable
  std::vector<std::vector<double>> most(k, std::vector<double>(slots));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t sl = 0; sl < slots; ++sl)
      most[i][sl] = longest_sortie(info.capable[i], info.slots[sl]);
  }
  const double need = info.remaining - check::kTolerance;
  // Per slot, the best two fragment lengths of its group; a chain alternates them.
  std::vector<std::array<double, 2>> top(slots, {-1.0, -1.0});
  auto holds = [&](const std::array<double, 2>& t) {
    if (t[0] < 0.0) return false;
    if (t[1] < 0.0 || cap == 1) return t[0] >= need;
    return (cap + 1) / 2 * t[0] + cap / 2 * t[1] >= need;
  };
  auto rec = [&](auto& self, std::size_t i) -> bool {
    if (i == k) {
      int covered = 0;
      for (const auto& t : top) covered += holds(t) ? 1 : 0;
      return covered >= needed;
    }
    if (self(self, i + 1)) return true;  // UAV i serves no slot
    for (std::size_t sl = 0; sl < slots; ++sl) {
      auto& t = top[sl];
      const auto before = t;
      const double w = most[i][sl];
      if (w > t[0]) {
        t[1] = t[0];
        t[0] = w;
      } else if (w > t[1]) {
        t[1] = w;
      }
      const bool ok = self(self, i + 1);
      t = before;
      if (ok) return true;
    }
    return false;
  };
  return rec(rec, 0);
}

bool Search::finished(const model::Task& task) const {
  return problem_.state.finished(task.id) ||
         check::work_finished(problem_.state.done(task.id), task.duration);
}

}  // namespace linecrew::planner::exact
