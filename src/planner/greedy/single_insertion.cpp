// Single-UAV insertion: one UAV does the whole (remaining) task in one piece, inserted at the
// least-cost position of any capable UAV's schedule; the later items of that schedule are
// re-timed from there in O(suffix) with an early abort once the partial cost loses.
#include <algorithm>
#include <cmath>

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
  UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  if (!capable(u, info)) return;
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const double type_cost = weights_.type_cost * type_cost_of(u, task, work);
  const std::size_t n = u.items.size();
  std::size_t first = 0;
  while (first < n && u.items[first].pinned) ++first;
  double flight = -1.0;  // (into the next position's task place, when known)
  if (!allow_middle) {
    eval_single_at(t, ui, n, type_cost, best, flight);
    return;
  }
  delay_weights(u, first);
  // Runs pay off for a schedule scanned again and again, unchanged, by task after task; some
  // constructions change one at every try, and it is not worth building them then.
  if (++u.bounds.scans == InsertionBounds::kScansBeforeRuns) position_runs(u, first);
  const std::vector<InsertionBounds::AnchorTest>& anchor = u.bounds.anchor;
  const std::vector<InsertionBounds::Run>& runs = u.bounds.runs;
  RunScan scan;
  if (!runs.empty()) {
    scan.info = &info;
    scan.work = work;
    scan.work_energy = battery_.work_energy(*u.uav, work);
    scan.seconds_per_charge = battery_.recharge_seconds_per_charge(*u.uav);
    scan.type_cost = type_cost;
  }
  std::size_t next_run = 0;
  for (std::size_t p = first; p <= n; ++p) {
    if (next_run < runs.size() && runs[next_run].begin == p) {
      const InsertionBounds::Run& r = runs[next_run++];
      if (run_loses(u, scan, r, best.cost)) {
        positions_skipped += r.end - r.begin;
        p = r.end - 1;  // (skipped as one: see below)
        flight = -1.0;
        continue;
      }
    }
    // (Skipping a position skips its break test too: the next one it reaches breaks as well,
    // since its bound is no lower and the gain bound from there no higher.)
    if (prune_insertions && work > anchor[p].least_work &&
        misses_anchor(u, p, anchor[p].time, work)) {
      flight = -1.0;
      continue;
    }
    if (!eval_single_at(t, ui, p, type_cost, best, flight)) break;
  }
}

void Engine::delay_weights(UavSched& u, std::size_t first) {
  // Backwards over the schedule: the completion weight a delay at each position surely
  // carries. Up to the first item that may absorb the delay (a wait, an anchor, an early
  // arrival) it reaches every item unchanged or larger; a recharge passes it on only when the
  // insertion itself holds no recharge (the charge arriving there is then lower, so the
  // recharge is no shorter).
  // Derived from the items alone: kept while the schedule is unchanged (its version).
  if (u.bounds.valid && u.bounds.version == u.items.version()) return;
  // The ones before are kept too: a relocation tried and undone, or a construction rolled
  // back, asks for them again.
  std::swap(u.bounds, u.earlier_bounds);
  if (u.bounds.valid && u.bounds.version == u.items.version()) return;
  u.bounds.version = u.items.version();
  u.bounds.valid = true;
  u.bounds.runs.clear();  // (built again for this version once it is scanned enough)
  u.bounds.scans = 0;
  const std::size_t n = u.items.size();
  PositionBound fill;
  fill.next_recharge = n;
  std::vector<PositionBound>& at = u.bounds.at;
  at.assign(n + 1, fill);
  // A recharge lengthens a delay or keeps it when the charge arriving there is lower: true
  // for an insertion without a recharge, unless some item since the last recharge hovers (a
  // delay shortens its hover and so leaves more charge).
  bool clean = true;
  for (std::size_t j = 0; j < n; ++j) {
    const Item& x = u.items[j];
    if (x.kind == StepKind::recharge) {
      at[j].clean_recharge = clean;
      clean = true;
    }
    clean = clean && !x.hovers;
  }
  double first_clean_drop = 0.0;
  for (std::size_t j = n; j-- > first;) {
    const Item& x = u.items[j];
    PositionBound& b = at[j];
    const PositionBound& after = at[j + 1];
    const bool recharge = x.kind == StepKind::recharge;
    b.slope_sum = after.slope_sum + completion_slope(x);
    // A recharge shortened (and every later item sooner) by at most its own length. Without a
    // recharge in the insertion only unclean ones can shorten; with one, also the first ahead
    // (past it, both timings continue from a full battery).
    const double drop = recharge ? (x.end - x.start) * after.slope_sum : 0.0;
    b.gain_plain = after.gain_plain + (b.clean_recharge ? 0.0 : drop);
    if (recharge) first_clean_drop = b.clean_recharge ? drop : 0.0;
    b.next_recharge = recharge ? j : after.next_recharge;
    b.reaches_recharge = x.passes_delay && (recharge || after.reaches_recharge);
    b.gain_any_max = std::max(b.gain_plain + first_clean_drop, after.gain_any_max);
    b.in_place = hovers_in_place(x);
    b.wait_ahead = after.wait_ahead || b.in_place;
    b.slack_to_recharge = recharge ? 0.0 : x.slack + after.slack_to_recharge;
    b.recharge_before =
        battery_.recharge_duration(*u.uav, j == 0 ? u.initial.charge : u.items[j - 1].charge_end);
    if (recharge) b.recharge_length = battery_.recharge_duration(*u.uav, x.charge_start);
    if (x.kind == StepKind::execute && x.anchored) {
      b.delay_tolerance_plain = b.delay_tolerance_any = x.slack;
    } else {
      const bool passes = !recharge || b.clean_recharge;
      b.delay_tolerance_plain = passes ? x.slack + after.delay_tolerance_plain : kInf;
      b.delay_tolerance_any = !recharge ? x.slack + after.delay_tolerance_any : kInf;
    }
    if (!x.passes_delay) continue;
    // Such an item spends the same energy however late it starts, so an insertion before it
    // lowers its charge by exactly what the insertion costs, up to the next recharge.
    b.energy_margin = recharge ? x.margin : std::min(x.margin, after.energy_margin);
    b.delay_weight_plain = x.delay_weight + after.delay_weight_plain;
    if (!recharge) b.delay_weight_any = x.delay_weight + after.delay_weight_any;
  }
  anchor_tests(u, first);
}

void Engine::anchor_tests(UavSched& u, std::size_t first) {
  const std::size_t n = u.items.size();
  const std::vector<PositionBound>& at = u.bounds.at;
  // The least work misses_anchor cuts at each position: the first tolerance, or the plain one
  // with either tolerance of a variant holding a recharge.
  std::vector<InsertionBounds::AnchorTest>& anchor = u.bounds.anchor;
  anchor.assign(n + 1, {});
  std::vector<double>& old_leg = u.bounds.old_leg;
  old_leg.assign(n + 1, 0.0);
  for (std::size_t j = first; j < n; ++j) {
    const Cursor before = cursor_before(u, j);
    old_leg[j] = model::distance(before.pos, u.items[j].place);
    if (at[j].in_place) continue;
    const PositionBound& b = at[j];
    double recharged = b.delay_tolerance_any - b.recharge_before;
    const std::size_t k = b.next_recharge;
    if (k < n && !(b.delay_tolerance_any < kInf)) {
      const Item& r = u.items[k];
      recharged = std::min(recharged, at[k + 1].delay_tolerance_plain + b.slack_to_recharge +
                                          (r.end - r.start) - b.recharge_before);
    }
    anchor[j].least_work =
        std::min(b.delay_tolerance_any, std::max(b.delay_tolerance_plain, recharged));
    anchor[j].time = before.time;
  }
}

double Engine::rest_gain(const UavSched& u, const Cursor& c, std::size_t p, bool any, double d_in,
                         double work, double late, double& shortening) const {
  if (p >= u.items.size()) return 0.0;
  // The first recharge ahead may be reached with more charge: after a recharge in the
  // insertion, up to a full battery, and with a first flight shorter by up to d_in (flight
  // energy taken as subadditive in distance).
  // A moved wait ends no earlier than before, but the flight after it may be shorter by up to
  // the flight into the insertion (triangle inequality).
  if (hovers_in_place(u.items[p])) {
    const double more = (any ? u.uav->battery.capacity - c.charge : 0.0) + home_energy(u, d_in);
    return d_in / u.uav->speed * u.bounds.at[p + 1].slope_sum + u.bounds.at[p + 1].gain_plain +
           first_recharge_gain(u, p + 1, first_recharge_shortening(u, p + 1, more));
  }
  if (!any) return u.bounds.at[p].gain_plain;
  return u.bounds.at[p].gain_plain +
         first_recharge_gain(u, p, recharged_shortening(u, c, p, d_in, work, shortening) - late);
}

double Engine::first_recharge_gain(const UavSched& u, std::size_t j, double sooner) const {
  return sooner > 0.0 ? sooner * u.bounds.at[u.bounds.at[j].next_recharge + 1].slope_sum : 0.0;
}

double Engine::first_recharge_shortening(const UavSched& u, std::size_t j, double delta) const {
  const std::size_t k = u.bounds.at[j].next_recharge;
  if (k >= u.items.size() || !u.bounds.at[k].clean_recharge || !(delta > 0.0)) return 0.0;
  // (Unclean ones are in gain_plain already, at their full length.)
  const Item& r = u.items[k];
  const double full = u.uav->battery.capacity;
  const double shorter = u.bounds.at[k].recharge_length -
                         battery_.recharge_duration(*u.uav, std::min(full, r.charge_start + delta));
  return std::clamp(shorter, 0.0, r.end - r.start);
}

bool Engine::eval_single_at(int t, int ui, std::size_t p, double type_cost, Candidate& best,
                            double& flight_in) {
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const std::size_t n = u.items.size();
  const model::Vec3& place = task.slot_position(0);
  const Cursor c = cursor_before(u, p);
  // Lower bound without travel, less what the rest of the schedule may gain (rest_gain). The
  // bound grows with p (item end times never decrease) and the gain from a later position is
  // at most gain_any_max (unless a moved wait lies ahead), so a loss there may end the scan.
  // (The flight out of the task at the position before is the same one, reversed: the same
  // number.)
  const double d_in = flight_in >= 0.0 ? flight_in : model::distance(c.pos, place);
  flight_in = -1.0;
  double shortening = -1.0;  // (recharged_shortening's memo)
  // (Worked out only when a bound reaches the bar: it can only weaken a bound.)
  double gain = -1.0;
  // Without a moved wait ahead that gain is at most gain_any_max: a loss with it needs no
  // exact gain (and no battery model).
  const double most_gain = p < n && !u.bounds.at[p].wait_ahead ? u.bounds.at[p].gain_any_max : -1;
  const auto bound_loses = [&](double bound) {
    if (!prune_insertions || bound < best.cost) return false;
    if (most_gain >= 0.0 && loses(bound, most_gain, best.cost)) return true;
    if (gain < 0.0) gain = rest_gain(u, c, p, true, d_in, work, 0.0, shortening);
    return loses(bound, gain, best.cost);
  };
  const double lb_end = std::max(c.time, task.arrival_time) + work;
  const double lb = type_cost + completion_cost(info, lb_end) +
                    weights_.makespan * std::max(0.0, lb_end - makespan_);
  if (bound_loses(lb)) {
    // Every later position loses too unless one gains more (or holds a moved wait).
    return p < n &&
           (u.bounds.at[p].wait_ahead || !loses(lb, u.bounds.at[p].gain_any_max, best.cost));
  }
  const double j3 = (p == 0 && n > 0 && u.current_priority > 0.0)
                        ? weights_.interruption * u.current_priority
                        : 0.0;
  // Tighter bound with the direct detour (a recharge on the way only lengthens it).
  const double d_out = p < n ? model::distance(place, u.items[p].place) : 0.0;
  flight_in = p < n ? d_out : -1.0;
  // (Only the end is asked without the records: see eval_single.)
  const double d_old = p < n ? u.bounds.old_leg[p] : 0.0;
  double detour = d_in + d_out - d_old;
  if (p < n && u.bounds.at[p].in_place) {
    // A moved wait hovers at the task, so the flight it replaces is the one after it.
    const model::Vec3* next = p + 1 < n ? &u.items[p + 1].place : nullptr;
    detour = next ? d_in + model::distance(place, *next) - model::distance(c.pos, *next) : d_in;
  }
  const double lb_end2 = std::max(c.time + d_in / u.uav->speed, task.arrival_time) + work;
  const double lb2 = type_cost + j3 + completion_cost(info, lb_end2) +
                     weights_.makespan * std::max(0.0, lb_end2 - makespan_) +
                     weights_.travel_distance * detour;
  if (bound_loses(lb2)) return true;
  const Legs legs{d_in, d_out, d_old};
  bool plain_loses = false;
  // Whether every variant holding a recharge is known to lose (worked out when first needed).
  bool recharged_known = !prune_insertions;
  if (prune_insertions) {
    if (!plain_bound(u, info, c, p, lb2, legs, best.cost, plain_loses)) return true;
    if (plain_loses) {
      if (recharged_loses(u, info, c, p, lb2, legs, best.cost, shortening)) return true;
      recharged_known = true;
    }
  }
  PositionOpen open{
      type_cost + j3, weights_.travel_distance * detour, legs, lb2, plain_loses, recharged_known,
      shortening};
  cost_single_variants(t, ui, p, c, open, best);
  return true;
}

void Engine::cost_single_variants(int t, int ui, std::size_t p, const Cursor& c, PositionOpen& open,
                                  Candidate& best) {
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const double work = info.task->duration - info.done;
  const std::size_t n = u.items.size();
  Item ex;
  ex.kind = StepKind::execute;
  ex.task = t;
  ex.offset = info.done;
  ex.length = work;
  ex.last_piece = true;
  // Variants (bits): 1 = recharge first (with a full battery: wait landed at the station);
  // 2 = (tool tasks) recharge after fetching the tool. Every one but the plain one (0) holds a
  // recharge. The plain variant is taken when it beats the best so far; otherwise the cheapest
  // of all.
  const int options = info.tool >= 0 && c.tool != info.tool ? 4 : 2;
  std::vector<Item>& ins = insertion_scratch_;
  for (int option = open.plain_loses ? 1 : 0; option < options; ++option) {
    if (option == 1 && !open.recharged_known) {
      open.recharged_known = true;
      if (recharged_loses(u, info, c, p, open.bound, open.legs, best.cost, open.shortening)) break;
    }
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
    if (prune_insertions && p < n && !variant_fits(u, c, w, p, option, open.legs)) continue;
    const double own = open.fixed_cost + completion_cost(info, ins.back().end);
    double end = 0.0;
    const double cost = suffix_cost(u, p, w, own, open.travel_cost, best.cost, option != 0, end);
    if (!(cost < kInf)) continue;
    if (cost < best.cost - 1e-12) {
      best.cost = cost;
      best.uav = ui;
      best.pos = p;
      best.items = ins;
      best.busy = end - (n ? u.items.back().end : u.initial.time);
      if (option == 0) break;
    }
  }
}

bool Engine::misses_anchor(const UavSched& u, std::size_t p, double time, double work) const {
  // (Asked only where the anchor test's least work is finite: bounded_at holds there.)
  // Every variant delays item p by at least the work, and one holding a recharge also by the
  // recharge from the charge at p: the tolerance checks of plain_bound, recharged_loses and
  // past_recharge_missed with the detour taken as 0 (they cut at least what this cuts; twice
  // their rounding slack keeps it so).
  const PositionBound& at = u.bounds.at[p];
  // (Their slack grows with the delay by a billionth of it; it is taken at the least delay.)
  const auto beyond = [&](double excess, double tolerance, double delay) {
    return excess > tolerance + 2e-9 * std::max(1.0, time + delay);
  };
  if (beyond(work, at.delay_tolerance_any, work)) return true;
  if (!beyond(work, at.delay_tolerance_plain, work)) return false;
  const double recharged = work + at.recharge_before;
  if (beyond(recharged, at.delay_tolerance_any, recharged)) return true;
  const std::size_t k = at.next_recharge;
  if (k >= u.items.size() || at.delay_tolerance_any < kInf) return false;
  const Item& r = u.items[k];
  return beyond(recharged - at.slack_to_recharge - (r.end - r.start),
                u.bounds.at[k + 1].delay_tolerance_plain, recharged);
}

bool Engine::plain_bound(const UavSched& u, const TaskInfo& info, const Cursor& c, std::size_t p,
                         double lb, const Legs& legs, double bar, bool& plain_loses) const {
  // Item p started as soon as the flight from c allowed (else its weights are 0), so every
  // variant delays it by at least the direct detour's flight time plus the work (a station or
  // depot on the way only lengthens it). Margins keep rounding from pruning a winner.
  const double work = info.task->duration - info.done;
  double lb_plain = lb;
  bool plain_fits = true;
  if (bounded_at(u, p)) {
    const double delay = std::max(0.0, legs.in + legs.out - legs.old) / u.uav->speed + work;
    // Past what the schedule absorbs before an anchored execute, no variant fits (the plain
    // one, without a recharge, is held by the recharges too).
    const double slack = 1e-9 * std::max(1.0, c.time + delay);
    if (delay > u.bounds.at[p].delay_tolerance_any + slack) return false;
    plain_fits = delay <= u.bounds.at[p].delay_tolerance_plain + slack;
    lb_plain += delay * u.bounds.at[p].delay_weight_plain;
  }
  // What the rest of the schedule may gain lowers the bound (delay_weights).
  // (Worked out only when the bound reaches the bar: a gain can only weaken it.)
  const double margin = 1e-9 * std::max(1.0, std::abs(bar));
  const auto gain = [&] {
    if (bounded_at(u, p)) return u.bounds.at[p].gain_plain;  // (rest_gain's, read here)
    double unused = -1.0;  // (no recharge: rest_gain needs no shortening)
    return rest_gain(u, c, p, false, legs.in, work, 0.0, unused);
  };
  plain_loses = !plain_fits || (lb_plain - margin >= bar && loses(lb_plain - margin, gain(), bar));
  if (!plain_loses && bounded_at(u, p)) {
    // The plain variant spends at least the work and the detour's flight more before item p.
    // (Worked out only when the cost does not already lose.)
    const double spent = battery_.work_energy(*u.uav, work) + home_energy(u, legs.in) +
                         home_energy(u, legs.out) - home_energy(u, legs.old);
    plain_loses =
        spent > u.bounds.at[p].energy_margin + 1e-9 * std::max(1.0, u.uav->battery.capacity);
  }
  return true;
}

bool Engine::recharged_loses(const UavSched& u, const TaskInfo& info, const Cursor& c,
                             std::size_t p, double lb, const Legs& legs, double bar,
                             double& shortening) const {
  // A variant holding a recharge also spends that recharge's time: it starts with at most the
  // charge at c, so it takes at least as long as one from c's charge (a recharge is never
  // shorter from a lower charge). The task itself ends that much later too (lb holds its end
  // after the direct flight), and so do item p and the items the delay reaches from there.
  const double work = info.task->duration - info.done;
  // (At the end of the schedule the bounds may not be filled: see eval_single.)
  const double recharge = p < u.items.size() ? u.bounds.at[p].recharge_before
                                             : battery_.recharge_duration(*u.uav, c.charge);
  const auto own = [&](double end) {
    return completion_cost(info, end) + weights_.makespan * std::max(0.0, end - makespan_);
  };
  const double flown = c.time + legs.in / u.uav->speed;
  const double arrival = info.task->arrival_time;
  double bound =
      lb + own(std::max(flown + recharge, arrival) + work) - own(std::max(flown, arrival) + work);
  double late = 0.0;
  if (bounded_at(u, p)) {
    const double delay =
        std::max(0.0, legs.in + legs.out - legs.old) / u.uav->speed + work + recharge;
    const double slack = 1e-9 * std::max(1.0, c.time + delay);
    if (delay > u.bounds.at[p].delay_tolerance_any + slack) return true;
    // The same delay reaches the first recharge ahead when every step up to it passes it on:
    // the recharge's shortening then first makes up for it. What it does not make up for (a
    // clean one shortens by at most first_recharge_shortening) goes on past it, where both
    // timings continue from a full battery: with the plain weights from there on.
    late = u.bounds.at[p].reaches_recharge ? delay : 0.0;
    if (cost_surely_loses(u, p, bound + delay * u.bounds.at[p].delay_weight_any, late, bar))
      return true;
    if (past_recharge_missed(u, c, p, legs, work, delay, slack, shortening)) return true;
    bound += delay * u.bounds.at[p].delay_weight_any;
  }
  const double margin = 1e-9 * std::max(1.0, std::abs(bar));
  double gain = -1.0;  // (worked out once, when first needed)
  const auto bound_loses = [&] {
    if (bound - margin < bar) return false;
    if (gain < 0.0) gain = rest_gain(u, c, p, true, legs.in, work, late, shortening);
    return loses(bound - margin, gain, bar);
  };
  if (bound_loses()) return true;
  if (!(late > 0.0)) return false;  // (then bounded_at, and u.bounds is that of the schedule)
  const std::size_t k = u.bounds.at[p].next_recharge;
  if (!(k < u.items.size() && u.bounds.at[k].clean_recharge)) return false;
  const double residual = late - recharged_shortening(u, c, p, legs.in, work, shortening);
  if (!(residual > 0.0) || !(u.bounds.at[k + 1].delay_weight_plain > 0.0)) return false;
  bound += residual * u.bounds.at[k + 1].delay_weight_plain;
  return bound_loses();
}

bool Engine::cost_surely_loses(const UavSched& u, std::size_t p, double bound, double late,
                               double bar) const {
  // The cost tests below without the battery model: the next recharge k ends sooner by at
  // most its length from the charge it starts with (a recharge takes no negative time), so
  // the gain is at most this one's and the residual past k at least this one's.
  const PositionBound& at = u.bounds.at[p];
  const std::size_t k = at.next_recharge;
  const bool clean = k < u.items.size() && u.bounds.at[k].clean_recharge;
  const double most_sooner = clean ? u.bounds.at[k].recharge_length : 0.0;
  const double most_gain = at.gain_plain + first_recharge_gain(u, p, most_sooner - late);
  const double margin = 1e-9 * std::max(1.0, std::abs(bar));
  if (bound - margin >= bar && loses(bound - margin, most_gain, bar)) return true;
  const double least_residual = late - most_sooner;
  if (!clean || !(least_residual > 0.0) || !(u.bounds.at[k + 1].delay_weight_plain > 0.0))
    return false;
  const double more = bound + least_residual * u.bounds.at[k + 1].delay_weight_plain;
  return more - margin >= bar && loses(more - margin, most_gain, bar);
}

double Engine::recharged_shortening(const UavSched& u, const Cursor& c, std::size_t p, double d_in,
                                    double work, double& memo) const {
  if (memo < 0.0) {
    // After its last recharge the variant holds at most a full battery, and it still does the
    // work before it flies on.
    const double more = u.uav->battery.capacity - c.charge + home_energy(u, d_in) -
                        battery_.work_energy(*u.uav, work);
    memo = first_recharge_shortening(u, p, more);
  }
  return memo;
}

bool Engine::past_recharge_missed(const UavSched& u, const Cursor& c, std::size_t p,
                                  const Legs& legs, double work, double delay, double slack,
                                  double& shortening) const {
  // With no anchored execute before the next recharge k (else delay_tolerance_any is finite
  // and holds), the items up to k absorb at most their slack and k itself at most its
  // shortening: the rest reaches the items past k, where both timings continue from a full
  // battery, so the plain tolerance there holds.
  const std::size_t k = u.bounds.at[p].next_recharge;
  if (k >= u.items.size() || u.bounds.at[p].delay_tolerance_any < kInf) return false;
  const double after = u.bounds.at[k + 1].delay_tolerance_plain;
  if (!(after < kInf)) return false;
  const double reaching = delay - u.bounds.at[p].slack_to_recharge;
  const Item& r = u.items[k];
  if (reaching - (r.end - r.start) > after + slack) return true;  // (at most its whole length)
  if (!u.bounds.at[k].clean_recharge) return false;
  return reaching - recharged_shortening(u, c, p, legs.in, work, shortening) > after + slack;
}

bool Engine::variant_fits(const UavSched& u, const Cursor& c, const Cursor& w, std::size_t p,
                          int option, const Legs& legs) const {
  if (hovers_in_place(u.items[p])) return true;  // see bounded_at
  // Energy: item p and the ones energy_margin covers start with less charge by exactly the
  // insertion's cost; more than their margin (plus rounding) cannot fit.
  const double spent =
      (c.charge - home_energy(u, legs.old)) - (w.charge - home_energy(u, legs.out));
  if (spent > u.bounds.at[p].energy_margin + 1e-9 * std::max(1.0, u.uav->battery.capacity))
    return false;
  // Time: the delay of item p's earliest start against what the schedule can absorb before
  // an anchored execute (a crew block) would be missed.
  const double delay = (w.time + legs.out / u.uav->speed) - (c.time + legs.old / u.uav->speed);
  const double tolerance =
      option == 0 ? u.bounds.at[p].delay_tolerance_plain : u.bounds.at[p].delay_tolerance_any;
  return delay <= tolerance + 1e-9 * std::max(1.0, std::abs(w.time));
}

bool Engine::single_variant(const UavSched& u, const TaskInfo& info, const Cursor& c, int option,
                            const Item& ex, std::vector<Item>& ins, bool& stop) const {
  ins.clear();
  const model::Vec3& place = info.task->slot_position(0);
  if (option & 1) {
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = detour_station(c, info.home_station[0], place);
    if (rc.station < 0) return false;
    if (c.charge >= u.uav->battery.capacity - kEps && !c.emergency) {
      // A full battery gains nothing from a recharge; but an airborne UAV that would hover
      // until the task arrives may wait landed at the station instead, for free, and leave
      // just in time (not with a tool to fetch first: the flight to the depot comes later).
      const bool fetches = info.tool >= 0 && c.tool != info.tool;
      const double to_task = model::distance(c.pos, place) / u.uav->speed;
      if (c.landed || fetches || !(c.time + to_task < info.task->arrival_time)) return false;
      rc.kind = StepKind::wait;
      rc.wait_end =
          info.task->arrival_time -
          model::distance(stations_[static_cast<std::size_t>(rc.station)], place) / u.uav->speed;
    }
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
                           double bar, bool recharged, double& end) const {
  const std::size_t n = u.items.size();
  double travel = 0.0;  // metres added by the insertion
  double final_exec_end = w.max_exec_end;
  end = w.time;
  bool synced = false;
  // The partial cost less what later items may gain is a lower bound: stop once it loses.
  // A moved wait (see rest_gain): the flight after it may be shorter by up to this, and the
  // charge higher up to the next recharge.
  const double flight_gain =
      p < n && hovers_in_place(u.items[p]) ? model::distance(w.pos, u.items[p].place) : 0.0;
  recharged = recharged || flight_gain > 0.0;
  // While no recharge of the schedule is passed, the first one ahead is the same one (worked
  // out once, when first needed). It may see more charge than before (rest_gain): what the
  // insertion leaves above the charge before it, and a first flight shorter by up to the
  // distance between the two.
  const Cursor w0 = w;
  double first_gain = -1.0;
  const auto first_recharge = [&] {
    if (first_gain < 0.0) {
      const Cursor before = cursor_before(u, p);
      const double more =
          (w0.charge - before.charge) + home_energy(u, model::distance(before.pos, w0.pos));
      first_gain = p < n ? first_recharge_shortening(u, p, more) : 0.0;
    }
    return first_gain;
  };
  for (std::size_t i = p; i < n && !synced; ++i) {
    const Item& old = u.items[i];
    Item x = old;
    // Only an airborne wait right after the insertion changes place (it hovers where the UAV
    // now is); every other item keeps the place, station and home distance derived before.
    const bool moved = i == p && hovers_in_place(x);
    if (!(moved ? advance(u, w, x) : advance_located(u, w, x))) return kInf;
    recharged = recharged && x.kind != StepKind::recharge;
    // What the later items may still gain: as early as this one now ends (earlier than before,
    // if so; after a moved wait, sooner by its shorter flight) and shortened recharges ahead.
    const double shift =
        std::max(0.0, old.end - x.end) + (moved ? flight_gain / u.uav->speed : 0.0);
    // The delay reached here (delay_weights) first makes up for the first recharge's shortening
    // when every step up to it passes it on.
    const double delay = x.end - old.end;
    const double late = delay > 0.0 && !moved && u.bounds.at[i + 1].reaches_recharge ? delay : 0.0;
    const auto gain = [&] {
      const double sooner = recharged ? first_recharge() - late : 0.0;
      return shift * u.bounds.at[i + 1].slope_sum + u.bounds.at[i + 1].gain_plain +
             first_recharge_gain(u, p, sooner);
    };
    if (x.kind == StepKind::execute && x.last_piece && !x.anchored) {
      const auto& other = tasks_[static_cast<std::size_t>(x.task)];
      cost += completion_cost(other, x.end) - completion_cost(other, old.end);
      if (prune_insertions && cost + floor >= bar && loses(cost + floor, gain(), bar)) return kInf;
    }
    // The delay reached here goes on to the next items (delay_weights): stop once it loses.
    // Past a recharge of the schedule both timings continue from a full battery.
    // (A moved wait also changes the next flight, so its delay bounds nothing after it.)
    if (prune_insertions && delay > 0.0 && !moved) {
      const PositionBound& next = u.bounds.at[i + 1];
      const double weight = recharged ? next.delay_weight_any : next.delay_weight_plain;
      const double bound = cost + floor + delay * weight - 1e-9 * std::max(1.0, std::abs(bar));
      if (bound >= bar && loses(bound, gain(), bar)) return kInf;
    }
    end = w.time;
    travel = w.dist - old.dist_cum;
    final_exec_end = w.max_exec_end;
    // Back in the very state the schedule had after this item (slack absorbed the insertion):
    // every later item is timed as before, so the rest adds nothing. Exact, not a bound.
    synced = prune_insertions && x.end == old.end && x.charge_end == old.charge_end &&
             x.tool_after == old.tool_after && x.landed_after == old.landed_after &&
             x.place == old.place && w.max_exec_end >= old.max_exec_end;
    if (synced) {
      end = u.items.back().end;
      final_exec_end = std::max(w.max_exec_end, u.items.back().max_exec_end);
    }
  }
  if (p == n) travel = w.dist - (n ? u.items.back().dist_cum : 0.0);
  cost += weights_.travel_distance * travel +
          weights_.makespan * (std::max(makespan_, final_exec_end) - makespan_);
  return cost;
}

}  // namespace linecrew::planner::greedy
