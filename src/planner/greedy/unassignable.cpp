// The reason and detail of a task the constructions could not place. A reason other than
// `other` is a claim about the model, so it is made only with a proof (numbers in the detail):
//   no_capable_uav / tool_missing / crew_unavailable — by counting;
//   out_of_range — by bounds that hold for every plan: the most a UAV can work in one visit
//   (from a full battery at the station nearest the work, or from its state, straight there,
//   no hover, back to the nearest station above reserve), the least time it is away between
//   visits (two flights and a recharge from full), and what that allows in any window as long as
//   the work (relays), in one piece (split none) or per round (fragment crews).
// Anything else is `other`, with what was tried.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine.hpp"
#include "linecrew/util/format.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;

namespace {

// Three significant digits are enough below 100 s or m; above, six keep whole seconds visible.
std::string num(double x) {
  return util::format_significant(x, x < 100.0 ? 3 : 6);
}

/// What one capable UAV can do for a task at most, whatever the plan.
struct Reach {
  const model::Uav* uav = nullptr;
  double visit = 0.0;   // longest work of one visit (from its state or a full battery), s
  double full = 0.0;    // longest work of a visit from a full battery, s
  double away = 0.0;    // shortest time between two visits (fly, recharge from full, fly), s
  double flight = 0.0;  // flight time between the work and its nearest station, s
};

/// Most work of a UAV in a window of `window` s with exactly `trips` recharge trips.
double trips_work(const Reach& r, double window, int trips) {
  // (trips · away without 0 × ∞: with no station away is infinite; every UAV is then airborne
  // and stranded, so verdict() has already answered, but the bound must not read NaN as 0.)
  if (trips == 0) return std::max(0.0, std::min(window, r.visit));
  return std::max(0.0, std::min(window - trips * r.away, r.visit + trips * r.full));
}

/// Most work in any window of `window` s: v visits, each ≤ its bound, v − 1 absences between.
double window_work(const Reach& r, double window) {
  double best = 0.0;
  for (int trips = 0; trips < 64; ++trips) {
    if (trips > 0 && !(window - trips * r.away > 0.0)) break;
    best = std::max(best, trips_work(r, window, trips));
    if (!(r.full > 0.0)) break;
  }
  return best;
}

/// The search behind turns_verdict: whether some order of recharge trips fits (true as well when
/// the search gives up: then nothing is proved).
class TurnsSearch {
 public:
  /// `budget`: search nodes left for the whole planning run (spent here).
  TurnsSearch(const std::vector<Reach>& reach, double work, int crew, long& budget)
      : reach_(reach),
        work_(work),
        need_(crew * work - kEps),
        load_(reach.size(), 0.0),
        trips_(reach.size(), 0),
        budget_(budget) {}
  bool fits() { return extend(0.0); }
  long orders() const { return nodes_; }

 private:
  static constexpr long kNodeLimit = 20000;  // per task
  double bound(std::size_t i) const { return trips_[i] == 0 ? reach_[i].visit : reach_[i].full; }
  bool extend(double track) {
    if (++nodes_ > kNodeLimit || --budget_ < 0) return true;
    double total = 0.0;
    for (std::size_t i = 0; i < reach_.size(); ++i)
      total += trips_work(reach_[i], work_, trips_[i]);
    if (total >= need_) return true;
    for (std::size_t i = 0; i < reach_.size(); ++i) {
      const double away = reach_[i].away;
      if (!(track + away <= work_ + kEps) || same_as_earlier(i)) continue;
      bool others_fit = true;  // every other UAV still within one battery since its last trip
      for (std::size_t j = 0; j < reach_.size() && others_fit; ++j)
        others_fit = j == i || load_[j] + away <= bound(j) + kEps;
      if (!others_fit) continue;
      const std::vector<double> saved = load_;
      for (std::size_t j = 0; j < reach_.size(); ++j) load_[j] = j == i ? 0.0 : load_[j] + away;
      ++trips_[i];
      const bool found = extend(track + away);
      --trips_[i];
      load_ = saved;
      if (found) return true;
    }
    return false;
  }
  /// Interchangeable UAVs (same bounds, same state) need only the first of them tried.
  bool same_as_earlier(std::size_t i) const {
    for (std::size_t k = 0; k < i; ++k) {
      const Reach& a = reach_[k];
      const Reach& b = reach_[i];
      if (a.visit == b.visit && a.full == b.full && a.away == b.away && load_[k] == load_[i] &&
          trips_[k] == trips_[i])
        return true;
    }
    return false;
  }
  const std::vector<Reach>& reach_;
  double work_;
  double need_;
  std::vector<double> load_;  // others' time away since each UAV's own last trip (or the start)
  std::vector<int> trips_;    // recharge trips so far, per UAV
  long& budget_;
  long nodes_ = 0;
};

/// A relay's proof when there is one capable UAV more than the crew: "" when this argument
/// allows the task. All but one UAV work at every instant of the block, so the UAVs off the
/// work (recharging, idle or not yet there) take turns, and the recharge trips made within the
/// block (each at least the UAV's `away`) follow one another in some order. Between two trips
/// of a UAV (and before its first, and after its last) it works at most one battery's worth
/// (`full`; `visit` before the first), and the others' trips there are disjoint from its own
/// time off the work: so they add up to at most that bound. With trips in hand, each UAV works
/// at most trips_work. The search tries every order (interchangeable UAVs once), and proves the
/// task impossible when none lets the crew work crew × work; past 20 000 orders for the task or
/// the run's budget (`budget`) it claims nothing.
std::string turns_verdict(double work, int crew, const std::vector<Reach>& reach, long& budget) {
  if (reach.size() != static_cast<std::size_t>(crew) + 1) return "";
  TurnsSearch search(reach, work, crew, budget);
  if (search.fits()) return "";
  double away = kInf;
  double full = 0.0;
  for (const auto& r : reach) {
    away = std::min(away, r.away);
    full = std::max(full, r.full);
  }
  return "a crew of " + std::to_string(crew) + " on a relay of " + num(work) +
         " s leaves one of the " + std::to_string(reach.size()) +
         " capable UAV(s) off the work at a time, so their recharge trips (each at least " +
         num(away) + " s away) take turns; no order of them (" + std::to_string(search.orders()) +
         " tried) keeps every UAV within one battery between its trips (first visit at most " +
         num(reach.front().visit) + " s of work, later ones " + num(full) +
         " s) while the crew works " + std::to_string(crew) + " x " + num(work) + " s";
}

/// impossibility()'s proof from the reach of every capable UAV (`reach`, sorted here): ""
/// when the bounds allow the task, else why not, with the numbers. `turns_budget`: what is left
/// of the planning run's budget for turns_verdict's searches.
std::string verdict(const model::Task& task, double work, int crew, std::vector<Reach>& reach,
                    long& turns_budget) {
  std::sort(reach.begin(), reach.end(),
            [](const Reach& a, const Reach& b) { return a.visit > b.visit; });
  const Reach& best = reach.front();
  // Built only for a proof (formatting numbers is far dearer than the bounds).
  const auto visit_why = [&best] {
    return " (" + best.uav->id + ": battery " + num(best.uav->battery.capacity) + ", reserve " +
           num(best.uav->battery.reserve) + ", " + num(best.flight) +
           " s from the nearest station each way)";
  };
  if (!(best.visit > kEps)) {
    return "no capable UAV can reach it and still land above reserve" + visit_why();
  }
  const auto nth = static_cast<std::size_t>(crew - 1);
  if (task.split == SplitPolicy::none || task.split == SplitPolicy::fragment) {
    // One piece (or one round) of the whole work by `crew` UAVs at once.
    if (nth < reach.size() && reach[nth].visit >= work - kEps) return "";
    if (task.split == SplitPolicy::none) {
      return "needs " + num(work) + " s in one piece by " + std::to_string(crew) +
             " UAV(s) at once; the most one capable UAV can work in one visit is " +
             num(best.visit) + " s" + visit_why();
    }
    // Pieces: every one after the first carries the overhead and all but the last are at least
    // min_fragment long; a crew's piece is as short as its weakest member's.
    std::vector<double> full;
    for (const auto& r : reach) full.push_back(r.full);
    std::sort(full.rbegin(), full.rend());
    const double later = nth < full.size() ? full[nth] - task.fragment_overhead : 0.0;
    const double first = nth < reach.size() ? reach[nth].visit : 0.0;
    if (later > kEps && later >= task.min_fragment - kEps && first >= task.min_fragment - kEps)
      return "";
    return "needs " + num(work) + " s; a piece by " + std::to_string(crew) +
           " UAV(s) at once can be at most " + num(first) + " s, and a later one (overhead " +
           num(task.fragment_overhead) + " s, minimum " + num(task.min_fragment) +
           " s) adds no work" + visit_why();
  }
  // Relay: the crew works crew × work slot-seconds within one block of `work` seconds.
  double most = 0.0;
  double away = kInf;
  for (const auto& r : reach) {
    most += window_work(r, work);
    away = std::min(away, r.away);
  }
  if (most >= crew * work - kEps) return turns_verdict(work, crew, reach, turns_budget);
  return "a crew of " + std::to_string(crew) + " must work " + std::to_string(crew) + " x " +
         num(work) + " s within the " + num(work) + " s of the relay; the " +
         std::to_string(reach.size()) + " capable UAV(s) can work at most " + num(most) +
         " s in any " + num(work) + " s (one visit at most " + num(best.visit) + " s, at least " +
         num(away) + " s away to recharge between visits)" + visit_why();
}

}  // namespace

void Engine::fail(int t) {
  TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  ++failures_;
  int capable_count = 0;
  bool tool_reachable = info.tool < 0 || tool_depot_[static_cast<std::size_t>(info.tool)] >= 0;
  for (const auto& u : uavs_) {
    const model::UavState* s = u.state;
    if (!s || !s->available || !u.uav->has_capability(task.capability)) continue;
    ++capable_count;
    if (info.tool >= 0 && u.initial.tool == info.tool) tool_reachable = true;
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
  } else if (std::string proof = impossibility(info); !proof.empty()) {
    out.reason = model::UnassignableReason::out_of_range;
    out.detail = std::move(proof);
  } else {
    out.detail = tried(info);
  }
  unplaced_.push_back(std::move(out));
}

void Engine::out_of_time(int t) {
  ++failures_;
  // Formatted once: after the limit, thousands of tasks may get the same words.
  if (time_limit_detail_.empty()) {
    time_limit_detail_ = "construction stopped by the time limit of " + num(deadline.limit()) +
                         " s before this task was tried";
  }
  unplaced_.push_back({t, model::UnassignableReason::time_limit, time_limit_detail_});
}

bool Engine::whole_visits_suffice(const TaskInfo& info, double work, int crew) const {
  const auto& task = *info.task;
  // The common case: `crew` capable UAVs that can each do all of it in one visit from a full
  // battery at the nearest station prove nothing is impossible.
  if (info.tool >= 0 || stations_.empty()) return false;
  int whole = 0;
  for (const auto& u : uavs_) {
    if (!u.state || !u.state->available || !u.uav->has_capability(task.capability)) continue;
    const model::Uav& v = *u.uav;
    const double spare =
        v.battery.capacity - v.battery.reserve - 2.0 * home_energy(u, info.home_dist[0]);
    if (task.viewpoints.empty() && spare > 0.0 && battery_.work_seconds_for(v, spare) >= work)
      ++whole;
    if (whole >= crew) return true;
  }
  return false;
}

std::string Engine::impossibility(const TaskInfo& info) const {
  const auto& task = *info.task;
  const double work = task.duration - info.done;
  const int crew = task.hard_crew ? std::max(1, task.crew_size) : 1;
  if (whole_visits_suffice(info, work, crew)) return "";
  std::vector<Reach> reach;
  int fetchers = 0;  // capable UAVs that carry the tool or can fetch it and land
  for (const auto& u : uavs_) {
    const model::UavState* s = u.state;
    if (!s || !s->available || !u.uav->has_capability(task.capability)) continue;
    const model::Uav& v = *u.uav;
    // Without stations nothing recharges and nothing must be kept to land (docs/model.md).
    const bool landable = !stations_.empty();
    const auto flight = [&](double d) { return landable ? home_energy(u, d) : 0.0; };
    Reach r;
    r.uav = &v;
    const bool stranded = u.initial.emergency;
    for (int k = 0; k < std::max(1, task.crew_size); ++k) {
      const double home = info.home_dist[static_cast<std::size_t>(k)];
      const model::Vec3& p = task.slot_position(k);
      const double full =
          landable ? v.battery.capacity - v.battery.reserve - 2.0 * flight(home) : -kInf;
      const double now = stranded ? -kInf
                                  : s->charge - v.battery.reserve -
                                        flight(model::distance(s->position, p)) - flight(home);
      const auto seconds = [&](double energy) {
        return energy > 0.0 ? battery_.work_seconds_for(v, energy) : 0.0;
      };
      r.full = std::max(r.full, seconds(full));
      r.visit = std::max({r.visit, seconds(full), seconds(now)});
      const double fly = home / v.speed;
      r.away = k == 0 ? 2.0 * fly : std::min(r.away, 2.0 * fly);
      r.flight = k == 0 ? fly : std::min(r.flight, fly);
    }
    r.away = landable ? r.away + battery_.recharge_duration(v, v.battery.capacity) : kInf;
    if (info.tool < 0 || u.initial.tool == info.tool) {
      ++fetchers;
    } else if (tool_depot_[static_cast<std::size_t>(info.tool)] >= 0) {
      const auto depot = static_cast<std::size_t>(tool_depot_[static_cast<std::size_t>(info.tool)]);
      const double hover = battery_.hover_energy(v, problem_.scenario.tool_handling_time);
      const double at_depot = std::max(
          stranded ? -kInf : s->charge - flight(model::distance(s->position, depot_pos_[depot])),
          v.battery.capacity - flight(depot_home_[depot]));
      if (at_depot - hover - v.battery.reserve - flight(depot_home_[depot]) >= -kEps) ++fetchers;
    }
    reach.push_back(r);
  }
  // propose() asks before fail() has ruled out these cases: say so rather than read past them.
  if (reach.empty()) return "no available UAV has capability \"" + task.capability + "\"";
  if (fetchers == 0) {
    return "no capable UAV carries tool \"" + *task.tool +
           "\" or can fetch it at its depot and still land above reserve";
  }
  return verdict(task, work, crew, reach, turns_budget_);
}

double Engine::longest_visit(const TaskInfo& info) const {
  if (stations_.empty()) return kInf;  // nothing to keep for landing: no cheap bound
  const auto& task = *info.task;
  const model::Vec3& p = task.slot_position(0);
  double best = 0.0;
  for (const auto& u : uavs_) {
    if (!capable(u, info) || !u.state) continue;
    const model::Uav& v = *u.uav;
    const double home = home_energy(u, info.home_dist[0]);
    double spare = v.battery.capacity - v.battery.reserve - 2.0 * home;
    if (!u.initial.emergency) {
      const double now = u.state->charge - v.battery.reserve -
                         home_energy(u, model::distance(u.state->position, p)) - home;
      spare = std::max(spare, now);
    }
    if (spare > 0.0) best = std::max(best, battery_.work_seconds_for(v, spare));
  }
  return best;
}

std::string Engine::tried(const TaskInfo& info) const {
  const auto& task = *info.task;
  int capable_count = 0;
  for (const auto& u : uavs_) capable_count += capable(u, info) ? 1 : 0;
  std::string what;
  const bool fragment = task.split == SplitPolicy::fragment;
  if (task.crew_size == 1 || !task.hard_crew) what += "single-UAV insertion at every position";
  if (fragment) {
    what += what.empty() ? "" : ", ";
    what += task.crew_size == 1 || !task.hard_crew ? "pieces on one or several UAVs" : "";
    if (task.crew_size > 1) {
      what += task.hard_crew ? "" : ", ";
      what += "synchronised rounds of " +
              std::string(task.hard_crew ? std::to_string(task.crew_size) : "each crew size");
    }
  }
  if (task.crew_size > 1 || task.split == SplitPolicy::relay) {
    what += what.empty() ? "" : ", ";
    what += task.split == SplitPolicy::relay
                ? "relay blocks with battery cuts and with rotations (early cuts)"
                : "one block with the whole crew";
  }
  return "not placed by any construction (tried " + what + "; " + std::to_string(capable_count) +
         " capable UAV(s)), although no bound of the model rules it out";
}

}  // namespace linecrew::planner::greedy
