// Synchronised fragment rounds (crew > 1, split fragment): the members work the same interval
// of the task at their viewpoints, starting together, then recharge, and the next round starts
// when all are back. Rounds at different offsets may run at the same time on disjoint crews
// (several crews of `slots` UAVs), balanced by parallel_pieces.cpp's end-time search; every
// round after the first carries fragment_overhead, the same on every slot, so the slots share
// their cuts as the model asks.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

namespace {

/// At most this many crews run rounds of one task at once.
constexpr std::size_t kMaxRoundCrews = 4;

}  // namespace

Engine::Proposal Engine::propose_rounds(int t, int slots) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  std::vector<Crew> crews = round_crews(t, slots);
  Proposal best;
  for (auto& crew : crews) {
    for (const bool recharged : {false, true}) {
      if (recharged && (crew.in_place || (leftover_first && !crew.variants.empty()))) continue;
      std::vector<PieceSlot> list = round_list(t, crew, recharged);
      if (!list.empty()) crew.variants.push_back(std::move(list));
    }
  }
  crews.erase(
      std::remove_if(crews.begin(), crews.end(), [](const Crew& c) { return c.variants.empty(); }),
      crews.end());
  const Snapshot snap = snapshot();
  std::vector<Crew> used;
  for (const auto& crew : crews) {
    used.push_back(crew);
    const double end = balance(task, used, work);
    if (!(end < kInf)) continue;
    const std::vector<PlacedPiece> pieces = place_pieces(info, used, end);
    if (pieces.empty()) continue;
    const double cost = build_rounds(t, used, pieces);
    if (cost < kInf) keep_if_better(snap, t, cost + shortfall_cost(info, slots), best);
    rollback(snap);
  }
  return best;
}

std::vector<Engine::Crew> Engine::round_crews(int t, int slots) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  std::vector<Crew> crews;
  std::vector<bool> taken(uavs_.size(), false);
  // The UAVs holding every slot of the task now continue their round first.
  Crew held;
  held.in_place = true;
  for (int k = 0; k < slots; ++k) {
    for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
      if (taken[ui] || !holds(uavs_[ui], info, k)) continue;
      held.uavs.push_back(static_cast<int>(ui));
      held.slots.push_back(k);
      taken[ui] = true;
      break;
    }
  }
  if (static_cast<int>(held.uavs.size()) == slots) {
    crews.push_back(held);
  } else {
    for (const int ui : held.uavs) taken[static_cast<std::size_t>(ui)] = false;
  }
  // The others by the earliest time they can be at the task, `slots` at a time.
  std::vector<std::pair<double, int>> ranked;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    if (taken[ui] || !capable(uavs_[ui], info)) continue;
    const double a = std::min(earliest_arrival(uavs_[ui], info, 0, false, nullptr),
                              earliest_arrival(uavs_[ui], info, 0, true, nullptr));
    if (a < kInf) ranked.emplace_back(a, static_cast<int>(ui));
  }
  std::sort(ranked.begin(), ranked.end());
  for (std::size_t i = 0; i + static_cast<std::size_t>(slots) <= ranked.size(); i += slots) {
    if (crews.size() >= kMaxRoundCrews) break;
    Crew crew;
    for (int k = 0; k < slots; ++k) {
      crew.uavs.push_back(ranked[i + static_cast<std::size_t>(k)].second);
      crew.slots.push_back(k);
    }
    crews.push_back(std::move(crew));
  }
  return crews;
}

std::vector<Engine::PieceSlot> Engine::round_list(int t, const Crew& crew, bool recharged) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const Snapshot snap = snapshot();
  std::vector<PieceSlot> out;
  const double work = task.duration - info.done;
  double covered = task.fragment_overhead;
  for (int r = 0; r < 64 && covered < work - kEps; ++r) {
    const bool in_place = crew.in_place && r == 0;
    double start = std::max(now_, task.arrival_time);
    for (std::size_t i = 0; i < crew.uavs.size() && !in_place; ++i) {
      const UavSched& u = uavs_[static_cast<std::size_t>(crew.uavs[i])];
      start =
          std::max(start, earliest_arrival(u, info, crew.slots[i], recharged && r == 0, nullptr));
    }
    if (in_place) start = now_;
    if (!(start < kInf)) break;
    double cap = kInf;
    for (std::size_t i = 0; i < crew.uavs.size(); ++i) {
      const UavSched& u = uavs_[static_cast<std::size_t>(crew.uavs[i])];
      double charge = 0.0;
      if (in_place) {
        charge = end_cursor(u).charge;
      } else {
        const Approach& app = best_approach(u, t, crew.slots[i], start, 0.0);
        charge = app.items.empty() ? -kInf : app.charge_start;
      }
      cap = std::min(cap, piece_capacity(u, info, crew.slots[i], charge));
    }
    if (!(piece_work(task, cap) > 0.0)) break;
    if (!append_round(t, crew, start, cap, 0.0, true, in_place)) break;
    out.push_back({start, cap});
    covered += piece_work(task, cap);
  }
  rollback(snap);
  return out;
}

bool Engine::append_round(int t, const Crew& crew, double start, double length, double offset,
                          bool recharge_after, bool first_in_place) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  for (std::size_t i = 0; i < crew.uavs.size(); ++i) {
    const int k = crew.slots[i];
    UavSched& u = uavs_[static_cast<std::size_t>(crew.uavs[i])];
    Approach app;
    if (first_in_place) {
      Item ex = execute_item(t, k, offset);
      ex.anchored = true;
      ex.anchor = now_;
      ex.pinned = true;  // continues the work in progress: stays first
      app.items.push_back(ex);
    } else {
      app = best_approach(u, t, k, start, offset);
    }
    if (app.items.empty()) return false;
    const std::size_t from = u.items.size();
    u.items.edit_from(from).insert(u.items.end(), app.items.begin(), app.items.end());
    u.items.edit_from(from).back().length = length;
    if (recharge_after) {
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = info.home_station[static_cast<std::size_t>(k)];
      u.items.edit_from(from).push_back(rc);
    }
    if (!resimulate(u, from)) {
      u.items.edit_from(from).resize(from);
      return false;
    }
  }
  return true;
}

double Engine::build_rounds(int t, const std::vector<Crew>& crews,
                            const std::vector<PlacedPiece>& pieces) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  std::vector<double> old_dist(uavs_.size(), 0.0);
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) old_dist[ui] = end_cursor(uavs_[ui]).dist;
  double type_cost = 0.0, end = now_;
  std::vector<int> rounds(crews.size(), 0);
  for (const auto& p : pieces) rounds[static_cast<std::size_t>(p.crew)]++;
  std::vector<int> placed(crews.size(), 0);
  for (const auto& p : pieces) {
    const auto c = static_cast<std::size_t>(p.crew);
    const bool more = ++placed[c] < rounds[c];
    // The start was found for this crew's schedules as they were; the rounds before it are
    // the same (only the crew's last round is cut), so the members still make it.
    if (!append_round(t, crews[c], p.start, p.length, p.offset, more,
                      crews[c].in_place && placed[c] == 1))
      return kInf;
    for (const int ui : crews[c].uavs)
      type_cost += type_cost_of(uavs_[static_cast<std::size_t>(ui)], task, p.length);
    end = std::max(end, p.start + p.length);
  }
  double distance = 0.0, makespan = makespan_;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    const UavSched& u = uavs_[ui];
    if (u.items.empty()) continue;
    distance += u.items.back().dist_cum - old_dist[ui];
    makespan = std::max(makespan, u.items.back().max_exec_end);
  }
  return weights_.type_cost * type_cost + completion_cost(info, end) +
         weights_.travel_distance * distance + weights_.makespan * (makespan - makespan_);
}

}  // namespace linecrew::planner::greedy
