// Fragment work in pieces (crew-1 fragment tasks, and soft crews shrunk to one slot): one or
// several UAVs each do pieces separated by recharges, at the same time on different parts of the
// work. For a set of crews (here: single UAVs; fragment_rounds.cpp: crews of several members)
// every crew's pieces at full length are listed once; the end time T by which they can cover
// the work is found by bisection (work done by T is monotone in T), the pieces are cut at T and
// given consecutive offsets in start order (every piece after the first carries
// fragment_overhead). The number of UAVs is chosen by cost: each alone, then the first g by
// availability.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

namespace {

/// At most this many crews share one fragment task (beyond it, pieces get short and travel
/// dominates; it also bounds the cost of the search).
constexpr std::size_t kMaxCrews = 8;
/// Shortest piece worth a flight, seconds (besides the task's min_fragment).
constexpr double kShortestPiece = 1.0;

}  // namespace

Engine::Proposal Engine::propose_pieces(int t, int slot) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  std::vector<std::tuple<int, double, double, int>> order;  // holder?, first start, -cap, index
  std::vector<Crew> all;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    if (!capable(uavs_[ui], info)) continue;
    Crew c = single_crew(t, slot, static_cast<int>(ui));
    if (c.variants.empty()) continue;
    double start = kInf, cap = 0.0;
    for (const auto& v : c.variants) {
      if (v.front().start < start) {
        start = v.front().start;
        cap = v.front().cap;
      }
    }
    order.emplace_back(c.in_place ? 0 : 1, start, -cap, static_cast<int>(all.size()));
    all.push_back(std::move(c));
  }
  Proposal best;
  if (all.empty()) return best;
  std::sort(order.begin(), order.end());
  const Snapshot snap = snapshot();
  const auto evaluate = [&](std::vector<Crew> crews) {
    const double end = balance(task, crews, work);
    if (!(end < kInf)) return;
    const std::vector<PlacedPiece> pieces = place_pieces(info, crews, end);
    if (pieces.empty()) return;
    const double cost = build_pieces(t, slot, crews, pieces);
    if (cost < kInf) keep_if_better(snap, t, cost + shortfall_cost(info, 1), best);
    rollback(snap);
  };
  for (const auto& c : all) evaluate({c});
  std::vector<Crew> crews;
  for (const auto& entry : order) {
    crews.push_back(all[static_cast<std::size_t>(std::get<3>(entry))]);
    if (crews.size() > kMaxCrews) break;
    if (crews.size() >= 2) evaluate(crews);
  }
  return best;
}

Engine::Crew Engine::single_crew(int t, int slot, int ui) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  Crew crew;
  crew.uavs = {ui};
  crew.slots = {slot};
  crew.in_place = holds(u, info, slot);
  const Cursor c = end_cursor(u);
  for (int variant = 0; variant < 2; ++variant) {
    std::vector<Item> prefix;
    if (variant == 1) {
      // Recharged first (a UAV continuing its work in progress does not leave it).
      if (crew.in_place || (c.charge >= u.uav->battery.capacity - kEps && !c.emergency)) continue;
      if (leftover_first && !crew.variants.empty()) continue;
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = detour_station(c, info.home_station[static_cast<std::size_t>(slot)],
                                  info.task->slot_position(slot));
      if (rc.station < 0) continue;
      prefix.push_back(rc);
    } else if (c.emergency) {
      continue;
    }
    if (info.tool >= 0 && !tool_prefix(u, c.tool, info.tool, prefix)) break;
    std::vector<PieceSlot> list = piece_list(t, slot, ui, c, prefix);
    if (list.empty()) continue;
    crew.variants.push_back(std::move(list));
    crew.prefixes.push_back(std::move(prefix));
  }
  return crew;
}

std::vector<Engine::PieceSlot> Engine::piece_list(int t, int slot, int ui, Cursor c,
                                                  std::vector<Item> prefix) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  std::vector<PieceSlot> out;
  for (auto& x : prefix) {
    if (!advance(u, c, x)) return out;
  }
  const double work = task.duration - info.done;
  double covered = task.fragment_overhead;  // the first piece in offset order carries none
  for (int i = 0; i < 64 && covered < work - kEps; ++i) {
    Item probe_item = execute_item(t, slot, 0.0);
    Cursor probe = c;
    if (!advance(u, probe, probe_item)) break;
    const double cap = piece_capacity(u, info, slot, probe_item.charge_end);
    if (!(piece_work(task, cap) > 0.0)) break;
    out.push_back({probe_item.start, cap});
    covered += piece_work(task, cap);
    Item ex = execute_item(t, slot, 0.0);
    ex.length = cap;
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = info.home_station[static_cast<std::size_t>(slot)];
    if (!advance(u, c, ex) || rc.station < 0 || !advance(u, c, rc)) break;
  }
  return out;
}

double Engine::piece_work(const model::Task& task, double length) const {
  const double work = length - task.fragment_overhead;
  return work >= std::max(task.min_fragment, kShortestPiece) ? work : 0.0;
}

double Engine::work_by(const model::Task& task, const std::vector<PieceSlot>& list,
                       double t) const {
  double w = 0.0;
  for (const auto& p : list) {
    if (p.start >= t) break;
    w += piece_work(task, std::min(p.cap, t - p.start));
  }
  return w;
}

double Engine::balanced_end(const model::Task& task, const std::vector<Crew>& crews,
                            double work) const {
  // A piece adds nothing until it is worth making (start + overhead + shortest), then jumps to
  // the shortest piece and grows by 1 s per s until it is full: events with jumps and slopes.
  const double overhead = task.fragment_overhead;
  const double shortest = std::max(task.min_fragment, kShortestPiece);
  struct Event {
    double t;
    double jump;
    int slope;
    bool operator<(const Event& o) const { return t < o.t; }
  };
  std::vector<Event> events;
  for (const auto& crew : crews) {
    for (const auto& p : crew.variants[static_cast<std::size_t>(crew.chosen)]) {
      if (p.cap - overhead < shortest) continue;
      const double on = p.start + overhead + shortest;
      const double off = p.start + p.cap;
      events.push_back({on, shortest, off > on ? 1 : 0});
      if (off > on) events.push_back({off, 0.0, -1});
    }
  }
  std::sort(events.begin(), events.end());
  // The first piece in offset order carries no overhead: once any piece counts, add it back.
  const double need = work - overhead;
  double value = 0.0, previous = 0.0;
  int slope = 0;
  for (std::size_t i = 0; i < events.size();) {
    const double t = events[i].t;
    if (i > 0) {
      const double at = value + slope * (t - previous);
      if (at >= need && slope > 0) return previous + (need - value) / slope;
      value = at;
    }
    for (; i < events.size() && events[i].t == t; ++i) {
      value += events[i].jump;
      slope += events[i].slope;
    }
    previous = t;
    if (value >= need) return t;
  }
  return kInf;
}

double Engine::balance(const model::Task& task, std::vector<Crew>& crews, double work) const {
  for (auto& crew : crews) crew.chosen = 0;
  double end = balanced_end(task, crews, work);
  for (int round = 0; round < 3 && end < kInf; ++round) {
    bool changed = false;
    for (auto& crew : crews) {
      int best = crew.chosen;
      double most = work_by(task, crew.variants[static_cast<std::size_t>(best)], end);
      for (std::size_t v = 0; v < crew.variants.size(); ++v) {
        const double w = work_by(task, crew.variants[v], end);
        if (w > most + kEps) {
          most = w;
          best = static_cast<int>(v);
        }
      }
      changed = changed || best != crew.chosen;
      crew.chosen = best;
    }
    if (!changed) break;
    end = balanced_end(task, crews, work);
  }
  return end;
}

std::vector<Engine::PlacedPiece> Engine::place_pieces(const TaskInfo& info,
                                                      const std::vector<Crew>& crews,
                                                      double end) const {
  const auto& task = *info.task;
  // Each crew's pieces cut at `end`, in start order.
  std::vector<std::tuple<double, int, double>> candidates;  // start, crew, length
  for (std::size_t c = 0; c < crews.size(); ++c) {
    for (const auto& p : crews[c].variants[static_cast<std::size_t>(crews[c].chosen)])
      if (p.start < end)
        candidates.emplace_back(p.start, static_cast<int>(c), std::min(p.cap, end - p.start));
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<PlacedPiece> out;
  double offset = info.done;
  for (const auto& [start, crew, length] : candidates) {
    const double overhead = out.empty() ? 0.0 : task.fragment_overhead;
    const double rest = task.duration - offset;
    double work = std::min(length - overhead, rest);
    const double worth = out.empty() ? length : piece_work(task, length);
    if (work < rest - kEps && worth < std::max(task.min_fragment, kShortestPiece))
      continue;  // too short to be worth a piece (the last one may be short)
    if (!(work > kEps)) continue;
    if (work >= rest - kEps) work = rest;
    out.push_back({crew, start, work + overhead, offset});
    offset += work;
    if (offset >= task.duration) break;
  }
  if (out.empty() || offset < task.duration - kEps) return {};
  // Close the last piece exactly on the duration (the validator tiles [done, duration]).
  PlacedPiece& last = out.back();
  last.length = task.duration - last.offset + (out.size() > 1 ? task.fragment_overhead : 0.0);
  return out;
}

double Engine::build_pieces(int t, int slot, const std::vector<Crew>& crews,
                            const std::vector<PlacedPiece>& pieces) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  double type_cost = 0.0, distance = 0.0, end = now_, makespan = makespan_;
  Item* latest = nullptr;
  for (std::size_t c = 0; c < crews.size(); ++c) {
    UavSched& u = uavs_[static_cast<std::size_t>(crews[c].uavs.front())];
    const std::size_t from = u.items.size();
    const double old_dist = end_cursor(u).dist;
    bool any = false;
    for (const auto& p : pieces) {
      if (p.crew != static_cast<int>(c)) continue;
      if (!any) {
        const auto& prefix = crews[c].prefixes[static_cast<std::size_t>(crews[c].chosen)];
        u.items.edit_from(from).insert(u.items.end(), prefix.begin(), prefix.end());
      } else {
        Item rc;
        rc.kind = StepKind::recharge;
        rc.station = info.home_station[static_cast<std::size_t>(slot)];
        u.items.edit_from(from).push_back(rc);
      }
      Item ex = execute_item(t, slot, p.offset);
      ex.length = p.length;
      ex.pinned = crews[c].in_place && !any;  // continues the work in progress: stays first
      u.items.edit_from(from).push_back(ex);
      type_cost += type_cost_of(u, task, p.length);
      any = true;
    }
    if (!any) continue;
    if (!resimulate(u, from)) return kInf;
    distance += u.items.back().dist_cum - old_dist;
    makespan = std::max(makespan, u.items.back().max_exec_end);
    if (u.items.back().end > end) {
      end = u.items.back().end;
      latest = &u.items.edit_from(from).back();
    }
  }
  if (latest) latest->last_piece = true;  // the piece that completes the task last, in time
  return weights_.type_cost * type_cost + completion_cost(info, end) +
         weights_.travel_distance * distance + weights_.makespan * (makespan - makespan_);
}

}  // namespace linecrew::planner::greedy
