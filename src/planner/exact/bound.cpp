// Lower bounds. Every term holds for every plan of the model that continues the node's partial
// schedule (not only for the searched space), so the root bound is a bound of the model.
#include <algorithm>
#include <cmath>

#include "search.hpp"

namespace linecrew::planner::exact {

double Search::earliest_arrival(int u, const TaskInfo& info, int slot) const {
  // The UAV flies from its cursor through the depots it must visit (drop the carried tool, pick
  // the task's) to the viewpoint. When that path cannot be flown above reserve, or the UAV
  // starts stranded (its first step must then be a recharge), it stops at some station on the
  // way, for at least the shortest recharge. Detours and waits only make it later.
  const Cursor& c = cursors_[static_cast<std::size_t>(u)];
  const model::Uav& uav = *uavs_[u].uav;
  std::array<Vec3, 3> stops;
  int n = 0;
  if (info.tool >= 0 && c.tool != info.tool) {
    if (c.tool >= 0) {
      if (!tool_depot_[static_cast<std::size_t>(c.tool)]) return kInf;
      stops[static_cast<std::size_t>(n++)] = *tool_depot_[static_cast<std::size_t>(c.tool)];
    }
    if (!tool_depot_[static_cast<std::size_t>(info.tool)]) return kInf;
    stops[static_cast<std::size_t>(n++)] = *tool_depot_[static_cast<std::size_t>(info.tool)];
  }
  stops[static_cast<std::size_t>(n++)] = info.slots[static_cast<std::size_t>(slot)];
  const double handling = (n - 1) * problem_.scenario.tool_handling_time;
  auto path = [&](int station, int before) {
    double dist = 0.0;
    Vec3 at = c.pos;
    for (int i = 0; i < n; ++i) {
      if (i == before) {
        dist += model::distance(at, stations_[static_cast<std::size_t>(station)]);
        at = stations_[static_cast<std::size_t>(station)];
      }
      dist += model::distance(at, stops[static_cast<std::size_t>(i)]);
      at = stops[static_cast<std::size_t>(i)];
    }
    return uav.speed > 0.0 ? dist / uav.speed : 0.0;
  };
  const double direct = path(-1, -1);
  if (!c.emergency) {
    if (!constant_rate_) return c.time + direct + handling;
    const double left =
        c.charge - battery_.travel_energy(uav, direct) - battery_.hover_energy(uav, handling);
    if (left >= uav.battery.reserve - kEps) return c.time + direct + handling;
  }
  const double least_recharge =
      constant_rate_ ? battery_.recharge_duration(uav, uav.battery.capacity) : 0.0;
  double best = kInf;
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    for (int before = 0; before < (c.emergency ? 1 : n); ++before) {
      best = std::min(best, c.time + path(static_cast<int>(s), before) + handling + least_recharge);
    }
  }
  return best;
}

double Search::earliest_start(const TaskInfo& info, double& travel) const {
  // Earliest instant the task's work can start: a hard crew needs a distinct first member at
  // every slot (bottleneck assignment, enumerated for ≤ 4 slots × 8 UAVs; otherwise the latest
  // slot's earliest arrival), a soft crew one member somewhere. Also the least incoming travel.
  const bool hard = info.task->hard_crew;
  const std::size_t nslots = info.slots.size();
  const std::size_t ncap = info.capable.size();
  const bool assign = hard && nslots > 1 && nslots <= 4 && ncap <= 8;
  std::array<std::array<double, 8>, 8> arrival{};
  double earliest = hard ? -kInf : kInf;
  double travel_hard = 0.0;
  double travel_soft = kInf;
  for (std::size_t k = 0; k < nslots; ++k) {
    double arrive = kInf;
    double dist = info.slot_min_dist[k];
    for (std::size_t i = 0; i < ncap; ++i) {
      const int u = info.capable[i];
      const double a = earliest_arrival(u, info, static_cast<int>(k));
      dist =
          std::min(dist, model::distance(cursors_[static_cast<std::size_t>(u)].pos, info.slots[k]));
      arrive = std::min(arrive, a);
      if (assign) arrival[k][i] = a;
    }
    earliest = hard ? std::max(earliest, arrive) : std::min(earliest, arrive);
    travel_hard += dist;
    travel_soft = std::min(travel_soft, dist);
  }
  travel = hard ? travel_hard : travel_soft;
  if (!assign || !std::isfinite(earliest)) return earliest;
  double best_assign = kInf;
  auto rec = [&](auto& self, std::size_t k, std::uint32_t used, double worst) -> void {
    if (worst >= best_assign) return;
    if (k == nslots) {
      best_assign = worst;
      return;
    }
    for (std::size_t i = 0; i < ncap; ++i) {
      if (used & (1u << i)) continue;
      self(self, k + 1, used | (1u << i), std::max(worst, arrival[k][i]));
    }
  };
  rec(rec, 0, 0u, -kInf);
  return best_assign;
}

Search::TaskBound Search::task_bound(const TaskInfo& info, double ms_now) const {
  const model::Task& task = *info.task;
  TaskBound b;
  b.fill = task.hard_crew ? task.crew_size : 1.0;
  double travel = 0.0;
  const double earliest = earliest_start(info, travel);
  if (!std::isfinite(earliest)) return b;
  double completion = std::max(task.arrival_time, earliest) + info.remaining;
  if (info.kind == BlockKind::fragment) {
    // Pieces may run in parallel on every capable UAV: by instant T they hold at most
    // Σ (T − arrival)⁺ seconds of work, and the crew needs fill × remaining of it.
    std::array<double, 32> ready{};
    std::size_t n = 0;
    for (int u : info.capable) {
      double a = kInf;
      for (std::size_t k = 0; k < info.slots.size(); ++k)
        a = std::min(a, earliest_arrival(u, info, static_cast<int>(k)));
      if (std::isfinite(a)) ready[n++] = std::max(a, task.arrival_time);
    }
    std::sort(ready.begin(), ready.begin() + static_cast<std::ptrdiff_t>(n));
    double prefix = 0.0;
    completion = kInf;
    for (std::size_t k = 0; k < n; ++k) {
      prefix += ready[k];
      completion =
          std::min(completion, (prefix + b.fill * info.remaining) / static_cast<double>(k + 1));
    }
    if (!std::isfinite(completion)) return b;
  }
  b.completion_term =
      weights_.weighted_completion * task.priority * std::max(0.0, completion - task.arrival_time);
  b.cost = b.completion_term +
           weights_.type_cost * b.fill * info.min_type_cost *
               std::min(1.0, info.remaining / task.duration) +
           weights_.travel_distance * travel;
  if (task.deadline)
    b.cost += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
  b.makespan = weights_.makespan * std::max(0.0, completion - ms_now);
  return b;
}

double Search::capacity_inverse(double w) const {
  // G(W): the earliest instant by which the UAVs, each from its ready time, can have done W
  // seconds of work (a concave, increasing function of W).
  double prefix = 0.0;
  double best = kInf;
  for (std::size_t k = 0; k < ready_.size(); ++k) {
    prefix += ready_[k];
    best = std::min(best, (prefix + w) / static_cast<double>(k + 1));
  }
  return best;
}

double Search::recharge_time_bound(double must_work) const {
  // Work the fleet's charge above reserve cannot pay for needs recharges, and recharge time
  // occupies UAVs before that work ends (constant-rate batteries: each recharge takes at least
  // the fixed time, and the missing energy at the fastest rate).
  if (!constant_rate_ || must_work <= 0.0 || !energy_.valid) return 0.0;
  double avail = 0.0;
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!uavs_[u].usable) continue;
    avail += std::max(0.0, cursors_[u].charge - uavs_[u].uav->battery.reserve);
  }
  const double deficit = must_work * energy_.min_work_rate - avail;
  if (deficit <= 1e-9) return 0.0;
  const double recharges = std::ceil(deficit / energy_.max_capacity - 1e-12);
  return std::max(1.0, recharges) * energy_.min_fixed + deficit / energy_.max_rate;
}

double Search::smith_bound(double wc_single) {
  // Weighted completion of the must-do tasks, as slot jobs (weight shared by the slots of a
  // hard crew): ordering them by completion, job j completes no earlier than G(work of the jobs
  // completed by then) ≥ the chord of G over [0, total]; Smith's rule minimises that linear form.
  if (jobs_.empty() || ready_.empty()) return 0.0;
  double total = 0.0;
  for (const Job& j : jobs_) total += j.p;
  const double g0 = ready_.front();
  const double g1 = capacity_inverse(total);
  if (total <= 0.0 || !std::isfinite(g1)) return 0.0;
  const double slope = (g1 - g0) / total;
  std::sort(jobs_.begin(), jobs_.end(),
            [](const Job& x, const Job& y) { return x.ratio > y.ratio; });
  double cumulative = 0.0;
  double wspt = 0.0;
  for (const Job& j : jobs_) {
    cumulative += j.p;
    wspt += j.w * (g0 + slope * cumulative - j.arr);
  }
  return std::max(0.0, wspt - wc_single);
}

double Search::bound() {
  const double ms_now = end_;
  const double base = cost_ + weights_.makespan * (ms_now - t0_);
  double sum = 0.0, best_m = 0.0, work = 0.0, wc_single = 0.0, must_work = 0.0;
  jobs_.clear();
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const TaskInfo& info = tasks_[t];
    const double a = weights_.unassigned * info.task->priority;
    const TaskBound b = task_bound(info, ms_now);
    // A task whose omission alone reaches the incumbent is done in every improving completion.
    if (base + a >= best_) {
      if (!std::isfinite(b.cost)) return kInf;  // must be done and cannot be
      sum += b.cost;
      best_m = std::max(best_m, b.makespan);
      work += b.fill * info.remaining;
      must_work += b.fill * info.remaining;
      wc_single += b.completion_term;
      const double w = weights_.weighted_completion * info.task->priority / b.fill;
      for (int k = 0; k < static_cast<int>(b.fill); ++k) {
        jobs_.push_back({info.remaining > 0.0 ? w / info.remaining : kInf, info.remaining, w,
                         info.task->arrival_time});
      }
    } else {
      sum += std::min(a, b.cost);
      best_m = std::max(best_m, std::min(b.makespan, std::max(0.0, a - b.cost)));
      // Tasks that may be left out enter the averaging bound only when leaving them out cannot
      // pay for the makespan their work adds.
      if (a - b.cost >= weights_.makespan * b.fill * info.remaining)
        work += b.fill * info.remaining;
    }
  }
  ready_.clear();
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (uavs_[u].usable) ready_.push_back(std::max(cursors_[u].time, t0_));
  }
  std::sort(ready_.begin(), ready_.end());
  // Averaging bound: the last of the UAVs doing the remaining work ends no earlier than G(work).
  double avg_term = 0.0;
  if (work > 0.0) {
    const double g = capacity_inverse(work + recharge_time_bound(must_work));
    if (std::isfinite(g)) avg_term = weights_.makespan * std::max(0.0, g - ms_now);
  }
  return base + sum + smith_bound(wc_single) + std::max(best_m, avg_term);
}

}  // namespace linecrew::planner::exact
