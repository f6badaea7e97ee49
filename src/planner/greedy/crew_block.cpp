// Crew blocks: a task done by `slots` UAVs at once (crew > 1, or a relay), appended after each
// member's current work. The block starts when the last member is on station (and not before
// the task arrives); early members wait landed at a station when that leaves them more charge.
// Three member strategies are built tentatively and the cheapest is kept; relay cuts inside a
// block are relay_chain.cpp's.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <tuple>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;
using model::StepKind;

namespace {

/// How often a block is retried later when only a late relief was missing (each retry starts
/// it as much later as that relief was late).
constexpr int kDelayAttempts = 16;

}  // namespace

Engine::Proposal Engine::propose_block(int t, int slots, bool continuation) {
  const Snapshot snap = snapshot();
  BlockBuild b;
  b.task = t;
  b.slots = slots;
  b.continuation = continuation;
  b.relay = tasks_[static_cast<std::size_t>(t)].task->split == SplitPolicy::relay;
  Proposal best;
  const bool prompt = try_block_strategies(b, snap, best);
  if (!b.relay || prompt) return best;
  // Battery cuts alone failed or made the block wait: rotations that cut early and bring the
  // relieved members back through recharges. Larger spacings cut less often (less travel), so
  // the first one that starts on time ends the search.
  // Then the same with fitted first cuts (a spare resting until its turn).
  const double away = rotation_away(t);  // the longest time one needs to recharge and back
  const std::vector<double> deltas = rotation_deltas(t, slots, away);
  // (With s spares, a relieved member is back s cuts later: fitted cuts come away / s apart.)
  const auto spares = static_cast<double>(capable_uavs(t).size()) - slots;
  const double spacing = spares > 0 ? away / spares : 0.0;
  bool on_time = false;
  for (const bool fitted : {false, true}) {
    for (std::size_t i = 0; i < deltas.size() && !on_time; ++i) {
      b.policy = {deltas[i], fitted, spacing};
      on_time = try_block_strategies(b, snap, best);
    }
  }
  if (best.valid() || continuation) return best;
  // Nothing placed the block: the small delay steps never reached a start every relief makes
  // (in a long mission each step may meet another UAV just late). Once more, started when
  // every capable UAV has finished its schedule, with battery cuts, then the rotations.
  b.policy = {};
  try_block_strategies(b, snap, best, true);
  for (const bool fitted : {false, true}) {
    for (std::size_t i = 0; i < deltas.size() && !best.valid(); ++i) {
      b.policy = {deltas[i], fitted, spacing};
      try_block_strategies(b, snap, best, true);
    }
  }
  return best;
}

bool Engine::try_block_strategies(BlockBuild& b, const Snapshot& snap, Proposal& best,
                                  bool all_free) {
  // Strategies: 0 nearest members as they are; 1 nearest members recharged first; 2 longest
  // endurance first; on a fitted rotation also 3: nearest, the longest first visit kept out
  // as the first relief. When only a late relay is missing, the block is delayed (members
  // wait).
  const int strategies = b.continuation ? 1 : b.policy.fitted ? 4 : 3;
  bool prompt = false;
  built_blocks_.clear();
  for (int s = 0; s < strategies; ++s) {
    double delay = 0.0;
    if (all_free) {
      delay = capable_free_time(b.task) - block_start(b, 0.0);
      if (!(delay > 0.0)) break;  // (every capable UAV is free already: tried without a delay)
    }
    for (int attempt = 0; attempt < (all_free ? 1 : kDelayAttempts); ++attempt) {
      // (Later attempts start later still: they lose too.)
      if (block_loses(b, delay, snap.makespan, best)) break;
      const double cost = build_block(b, s, delay, snap.makespan);
      if (std::isfinite(cost)) {
        // (A repeated block was offered to keep_if_better when first built.)
        if (!b.repeated) keep_if_better(snap, b.task, cost, best);
        prompt = prompt || delay == 0.0;
      }
      rollback(snap);
      if (std::isfinite(cost) || b.continuation || !std::isfinite(b.lateness)) break;
      delay += b.lateness + 1e-3;
    }
  }
  return prompt;
}

double Engine::capable_free_time(int t) {
  double latest = now_;
  for (const int ui : capable_uavs(t))
    latest = std::max(latest, end_cursor(uavs_[static_cast<std::size_t>(ui)]).time);
  return latest;
}

bool Engine::block_loses(const BlockBuild& b, double delay, double saved_makespan,
                         const Proposal& best) const {
  if (!prune_insertions) return false;
  double bar = proposal_bar_;
  if (best.valid()) bar = std::min(bar, best.cost);
  if (!std::isfinite(bar)) return false;
  // Whatever its members, travel and types, a block started at `start` ends when every slot
  // has worked the rest, and pays at least its shortfall, that completion and the makespan
  // up to it (the other terms are never negative).
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  const double end = block_start(b, delay) + (task.duration - info.done);
  const double lower = shortfall_cost(info, b.slots) + completion_cost(info, end) +
                       weights_.makespan * std::max(0.0, end - saved_makespan);
  // Strictly worse, beyond better()'s tie, and beyond rounding of the sums.
  return lower > bar + 1e-9 * std::max(1.0, std::abs(bar)) + 1e-6;
}

double Engine::block_start(const BlockBuild& b, double delay) const {
  if (b.continuation) return now_;
  return std::max(now_, tasks_[static_cast<std::size_t>(b.task)].task->arrival_time) + delay;
}

double Engine::build_block(BlockBuild& b, int strategy, double delay, double saved_makespan) {
  b.lateness = kInf;
  b.member.assign(static_cast<std::size_t>(b.slots), -1);
  b.start = block_start(b, delay);
  b.extra_dist = 0.0;
  b.repeated = false;
  if (b.continuation ? !choose_continuing_members(b) : !chosen_members(b, strategy)) return kInf;
  // The rest depends only on the members and the start (the state is rolled back between
  // builds): strategies and delays often choose the same ones, which build the same block.
  if (remember_blocks) {
    for (const BuiltBlock& seen : built_blocks_) {
      if (seen.start == b.start && seen.member == b.member) {
        b.repeated = true;
        b.lateness = seen.lateness;
        return seen.cost;
      }
    }
  }
  const std::size_t record = built_blocks_.size();
  if (remember_blocks) built_blocks_.push_back({b.member, b.start, kInf, kInf});
  const double cost = build_chosen_block(b, saved_makespan);
  if (remember_blocks) {
    built_blocks_[record].cost = cost;
    built_blocks_[record].lateness = b.lateness;
  }
  return cost;
}

double Engine::build_chosen_block(BlockBuild& b, double saved_makespan) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  b.cut.assign(static_cast<std::size_t>(b.slots), b.start);
  b.reached.assign(static_cast<std::size_t>(b.slots), info.done);
  b.type_cost = 0.0;
  if (!place_first_pieces(b)) return kInf;
  if (!run_relays(b)) return kInf;
  double end = b.start;
  for (int j = 0; j < b.slots; ++j) {
    if (b.reached[static_cast<std::size_t>(j)] < task.duration - kEps) return kInf;
    end = std::max(end, b.cut[static_cast<std::size_t>(j)]);
  }
  refresh_makespan();
  return weights_.type_cost * b.type_cost + completion_cost(info, end) +
         weights_.travel_distance * b.extra_dist +
         weights_.makespan * (makespan_ - saved_makespan) + shortfall_cost(info, b.slots);
}

bool Engine::choose_continuing_members(BlockBuild& b) {
  const auto& task = *tasks_[static_cast<std::size_t>(b.task)].task;
  b.start = now_;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    const auto* s = uavs_[ui].state;
    if (!s || !s->current_task || *s->current_task != task.id) continue;
    if (!uavs_[ui].usable || !uavs_[ui].items.empty() || s->current_slot < 0 ||
        s->current_slot >= b.slots)
      return false;
    if (b.member[static_cast<std::size_t>(s->current_slot)] >= 0) return false;
    b.member[static_cast<std::size_t>(s->current_slot)] = static_cast<int>(ui);
  }
  for (int m : b.member) {
    if (m < 0) return false;
  }
  return true;
}

bool Engine::chosen_members(BlockBuild& b, int strategy) {
  if (!remember_blocks) return choose_members(b, strategy);
  // The ranking depends on the strategy and the state only, and every build of this search
  // starts from the same state: the members are the same at every delay and spacing, and the
  // start is the later of the one asked and their latest arrival.
  BlockBuild::Chosen& chosen = b.chosen[static_cast<std::size_t>(strategy)];
  if (!chosen.known) {
    const double asked = b.start;
    b.start = -kInf;
    chosen.ok = choose_members(b, strategy);
    chosen.member = b.member;
    chosen.latest_arrival = b.start;
    chosen.known = true;
    b.start = asked;
  }
  if (!chosen.ok) return false;
  b.member = chosen.member;
  b.start = std::max(b.start, chosen.latest_arrival);
  return true;
}

bool Engine::choose_members(BlockBuild& b, int strategy) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  const bool charged = strategy == 1 || strategy == 2;
  auto& ranked = ranked_members_scratch_;  // score, uav, arrival
  ranked.clear();
  int spare = -1;  // strategy 3: the UAV that can work longest on its first visit
  double spare_work = -kInf;
  for (const int ui : capable_uavs(b.task)) {
    const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
    ++nodes;
    double dist = 0.0;
    const double a = earliest_arrival(u, info, 0, charged, &dist);
    if (!std::isfinite(a)) continue;
    // Strategy 2: longest endurance first, so weaker UAVs are left to relay.
    const double score =
        strategy == 2 ? -piece_capacity(u, info, 0, u.uav->battery.capacity) * u.uav->speed
                      : (weights_.makespan + weights_.weighted_completion * task.priority) * a +
                            weights_.type_cost * type_cost_of(u, task, task.duration) +
                            weights_.travel_distance * dist;
    ranked.emplace_back(score, ui, a);
    if (strategy == 3) {
      const Cursor c = end_cursor(u);
      const double charge =
          c.charge - home_energy(u, model::distance(c.pos, task.slot_position(0)));
      const double work = piece_capacity(u, info, 0, charge);
      if (work > spare_work) {
        spare = ui;
        spare_work = work;
      }
    }
  }
  if (spare >= 0) {
    std::erase_if(ranked, [spare](const auto& r) { return std::get<1>(r) == spare; });
  }
  if (static_cast<int>(ranked.size()) < b.slots) return false;
  std::sort(ranked.begin(), ranked.end());
  for (int k = 0; k < b.slots; ++k) {
    const int ui = std::get<1>(ranked[static_cast<std::size_t>(k)]);
    b.member[static_cast<std::size_t>(k)] = ui;
    const double a =
        earliest_arrival(uavs_[static_cast<std::size_t>(ui)], info, k, charged, nullptr);
    if (!std::isfinite(a)) return false;
    b.start = std::max(b.start, a);
  }
  return true;
}

bool Engine::place_first_pieces(BlockBuild& b) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const double done = info.done;
  // Buffers kept from block to block (their item vectors too): asked for every crew size,
  // strategy and member choice of every block task.
  std::vector<Approach>& apps = first_approaches_scratch_;
  std::vector<double>& limits = first_limits_scratch_;
  apps.resize(static_cast<std::size_t>(b.slots));
  limits.assign(static_cast<std::size_t>(b.slots), 0.0);
  for (int k = 0; k < b.slots; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const UavSched& u = uavs_[static_cast<std::size_t>(b.member[ks])];
    if (!b.continuation) {
      apps[ks] = best_approach(u, b.task, k, b.start, done);
    } else {
      apps[ks].reset();
      // Continue in place: the first step is the task itself, starting now, no travel.
      Item ex = execute_item(b.task, k, done);
      ex.anchored = true;
      ex.anchor = now_;
      Cursor c = cursor_before(u, 0);
      if (!advance(u, c, ex)) return false;
      apps[ks].charge_start = ex.charge_end;
      apps[ks].items.push_back(ex);
    }
    if (apps[ks].items.empty()) return false;
    limits[ks] = piece_capacity(u, info, k, apps[ks].charge_start);
  }
  if (b.policy.fitted && !fit_phase(b, limits)) return false;
  b.forced.assign(static_cast<std::size_t>(b.slots), kInf);
  for (int k = 0; k < b.slots; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    if (!place_piece(b, b.member[ks], k, b.start, done, &apps[ks], first_stint(b, k, limits)))
      return false;
  }
  return true;
}

bool Engine::place_piece(BlockBuild& b, int ui, int k, double at, double offset,
                         const Approach* app, double stint) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  if (!app) app = &best_approach(u, b.task, k, at, offset);
  if (app->items.empty()) return false;
  const double rem = task.duration - offset;
  const double cap = piece_capacity(u, info, k, app->charge_start);
  double w = std::min(rem, cap);
  // A rotation stint; a remainder too short to be worth a relief of its own stays with it.
  if (stint > 0.0 && w > stint && !(cap >= rem && rem - stint < 0.25 * stint)) w = stint;
  if (w >= rem - kEps) w = rem;
  if (!(w > kEps) || (w < task.min_fragment && w < rem)) return false;
  if (!b.relay && w < rem) return false;
  const std::size_t from = u.items.size();
  std::vector<Item>& items = u.items.edit_from(from);
  items.insert(items.end(), app->items.begin(), app->items.end());
  items.back().length = w;
  items.back().pinned = b.continuation && offset == info.done;
  // The approach was timed from this same end (best_approach is a function of it), so only
  // the work, now `w` long, needs timing again.
  Cursor c = cursor_before(u, items.size() - 1);
  if (!advance(u, c, items.back())) {
    u.items.edit_from(from).resize(from);
    return false;
  }
  const auto ks = static_cast<std::size_t>(k);
  b.extra_dist += app->distance;
  b.type_cost += type_cost_of(u, task, w);
  b.cut[ks] = at + w;
  b.reached[ks] = offset + w;
  if (!b.forced.empty()) b.forced[ks] = at + std::min(cap, rem);
  return true;
}

double Engine::earliest_arrival(const UavSched& u, const TaskInfo& t, int slot, bool recharge_first,
                                double* dist) const {
  const int ui = static_cast<int>(&u - uavs_.data());
  const int task = static_cast<int>(&t - tasks_.data());
  const EndKey key = end_key(ui, end_cursor(u), task, slot, recharge_first ? 1.0 : 0.0, 0.0);
  const std::size_t index = memo_index(ui, slot, 2, recharge_first ? 1 : 0, arrival_cache_.size());
  const Arrival* found = index != kNoMemo ? arrival_cache_.find(index, key) : nullptr;
  const Arrival a = found ? *found : compute_arrival(u, t, slot, recharge_first);
  if (!found && index != kNoMemo) arrival_cache_.put(index, key, a);
  if (dist && a.time < kInf) *dist = a.dist;
  return a.time;
}

std::size_t Engine::memo_index(int ui, int slot, std::size_t per_slot, std::size_t way,
                               std::size_t size) const {
  // Row ui, column slot, `per_slot` entries each; kNoMemo for what the memo was not sized for
  // (a slot past the task's crew, before the first propose()) or with the test hook off.
  if (!cache_approaches || slot < 0 || static_cast<std::size_t>(slot) >= memo_slots_)
    return kNoMemo;
  const std::size_t index =
      (static_cast<std::size_t>(ui) * memo_slots_ + static_cast<std::size_t>(slot)) * per_slot +
      way;
  return index < size ? index : kNoMemo;
}

Engine::Arrival Engine::compute_arrival(const UavSched& u, const TaskInfo& t, int slot,
                                        bool recharge_first) const {
  Cursor c = cursor_before(u, u.items.size());
  const model::Vec3& place = t.task->slot_position(slot);
  // Called for every capable UAV at every relay cut: the scratch keeps its capacity.
  std::vector<Item>& ins = arrival_scratch_;
  ins.clear();
  if (recharge_first || c.emergency) {
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = best_station(c.pos, place);
    if (rc.station < 0) return {};
    ins.push_back(rc);
  }
  if (t.tool >= 0 && !tool_prefix(u, c.tool, t.tool, ins)) return {};
  const double d0 = c.dist;
  for (auto& x : ins) {
    if (!advance(u, c, x)) return {};
  }
  const double d = model::distance(c.pos, place);
  const double tt = d / u.uav->speed;
  const double charge = c.charge - battery_.travel_energy(*u.uav, tt);
  if (charge <
      u.uav->battery.reserve + home_energy(u, t.home_dist[static_cast<std::size_t>(slot)]) + kEps)
    return {};
  return {c.time + tt, c.dist - d0 + d};
}

Engine::EndKey Engine::end_key(int uav, const Cursor& c, int task, int slot, double a, double b) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  const auto pack = [](int hi, int lo) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(hi)) << 32) |
           static_cast<std::uint32_t>(lo);
  };
  EndKey k;
  k.words = {pack(uav, task),
             pack(slot, c.tool),
             pack(c.near_station, (c.landed ? 1 : 0) | (c.emergency ? 2 : 0)),
             bits(c.pos.x()),
             bits(c.pos.y()),
             bits(c.pos.z()),
             bits(c.time),
             bits(c.charge),
             bits(c.dist),
             bits(c.max_exec_end),
             bits(a),
             bits(b)};
  return k;
}

const Engine::Approach& Engine::best_approach(const UavSched& u, int task, int slot, double start,
                                              double offset) const {
  const int ui = static_cast<int>(&u - uavs_.data());
  const EndKey key = end_key(ui, end_cursor(u), task, slot, start, offset);
  // The set: the start and offset asked (the rest of the key is the UAV's, fixed by the index).
  const std::uint64_t mix =
      (key.words[10] ^ (key.words[11] * 0x9e3779b97f4a7c15ULL)) * 0xbf58476d1ce4e5b9ULL;
  const std::size_t index = memo_index(ui, slot, kApproachSets, static_cast<std::size_t>(mix >> 61),
                                       approach_cache_.size());
  if (index == kNoMemo) {
    compute_approach(u, task, slot, start, offset, approach_scratch_);
    return approach_scratch_;
  }
  if (const Approach* found = approach_cache_.find(index, key)) return *found;
  Approach& fresh = approach_cache_.claim(index, key);
  compute_approach(u, task, slot, start, offset, fresh);
  return fresh;
}

void Engine::compute_approach(const UavSched& u, int task, int slot, double start, double offset,
                              Approach& best) const {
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
  best.reset();
  // A losing variant's buffer is reused by the next one (and by the next call).
  std::vector<Item>& ins = approach_variant_scratch_;
  for (int option = 0; option < 3; ++option) {
    ins.clear();
    if (option == 1) {
      // Recharge on the way: free when there is time before the start. A full battery gains
      // from it only at a station nearer the place than the UAV (it then arrives fuller).
      Item rc;
      rc.kind = StepKind::recharge;
      rc.station = best_station(c0.pos, place);
      if (rc.station < 0) continue;
      if (c0.charge >= u.uav->battery.capacity - kEps && !c0.emergency &&
          model::distance(stations_[static_cast<std::size_t>(rc.station)], place) >=
              model::distance(c0.pos, place))
        continue;
      ins.push_back(rc);
    }
    if (info.tool >= 0 && !tool_prefix(u, c0.tool, info.tool, ins)) return;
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
      std::swap(best.items, ins);
      best.charge_start = charge;
      best.distance = dist;
    }
  }
  if (!best.items.empty()) add_landed_wait(u, c0, place, start, best);
}

void Engine::add_landed_wait(const UavSched& u, const Cursor& c0, const model::Vec3& place,
                             double start, Approach& best) const {
  // A UAV idle on the ground before the start gets an explicit landed wait, so its queue
  // says "wait at the station until ..." rather than leaving it implicit. Costs nothing.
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
  if (!landed || station < 0 || (before && before->kind == StepKind::wait) ||
      !(leave - idle_from > 1.0))
    return;
  std::vector<Item>& items = approach_variant_scratch_;
  items.assign(best.items.begin(), best.items.begin() + static_cast<std::ptrdiff_t>(last));
  Item wt;
  wt.kind = StepKind::wait;
  wt.station = station;
  wt.wait_end = leave;
  items.push_back(wt);
  items.push_back(best.items.back());
  Cursor c = c0;
  bool ok = true;
  for (auto& x : items) ok = ok && advance(u, c, x);
  if (ok) std::swap(best.items, items);
}

}  // namespace linecrew::planner::greedy
