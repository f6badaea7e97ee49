// Naive enumeration: recursion over "which task next", then over its crew chains; every
// candidate plan is checked by the validator and costed by evaluate().
#include "brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"

namespace linecrew::testing {
namespace {

struct Member {
  int uav;
  int station;  // -1 none; re-entries are always forced to the station nearest the viewpoint
  bool strand;  // the cut ending this member's fragment (ignored for the last member)
};
using ChainSpec = std::vector<Member>;

class Brute {
 public:
  Brute(const model::Problem& problem, int max_fragments, int max_teams)
      : problem_(problem), index_(problem), max_(max_fragments), max_teams_(max_teams) {
    for (const auto& task : problem.tasks) {
      if (!problem.state.finished(task.id)) tasks_.push_back(&task);
    }
    steps_.resize(problem.scenario.uavs.size());
    exhausted_.assign(problem.scenario.uavs.size(), false);
  }

  BruteForceResult run() {
    recurse(std::vector<bool>(tasks_.size(), false), {});
    return result_;
  }

 private:
  model::Plan make_plan(const std::vector<int>& out) const {
    model::Plan plan;
    plan.start_time = problem_.state.time;
    for (std::size_t u = 0; u < steps_.size(); ++u) {
      if (!steps_[u].empty()) plan.uavs.push_back({problem_.scenario.uavs[u].id, steps_[u]});
    }
    for (int t : out)
      plan.unassignable.push_back({tasks_[t]->id, model::UnassignableReason::other, ""});
    return plan;
  }

  check::UavTimeline timeline(int u, const std::vector<model::Step>& steps) const {
    const auto& uav = problem_.scenario.uavs[u];
    return check::derive_uav_timeline(index_, uav, *problem_.state.find(uav.id), steps);
  }

  /// Appends a step that starts as soon as the UAV can get there (recharge, pick, drop).
  void append_earliest(int u, std::vector<model::Step>& steps, model::Step step) const {
    step.start = -1e18;
    steps.push_back(step);
    const auto tl = timeline(u, steps);
    steps.back().start = tl.steps.back().arrival;
    steps.back().end = steps.back().start;
    const auto tl2 = timeline(u, steps);
    steps.back().end = tl2.steps.back().expected_end;
  }

  void recurse(std::vector<bool> done, std::vector<int> out) {
    const auto next = std::find(done.begin(), done.end(), false);
    if (next == done.end()) {
      const model::Plan plan = make_plan(out);
      ++result_.leaves;
      if (!check::validate(problem_, plan).empty()) return;
      const double value = check::evaluate(problem_, plan).total;
      if (value < result_.objective) {
        result_.objective = value;
        result_.plan = plan;
      }
      return;
    }
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      if (done[t]) continue;
      done[t] = true;
      out.push_back(static_cast<int>(t));
      recurse(done, out);
      out.pop_back();
      if (tasks_[t]->split == model::SplitPolicy::fragment) {
        for (const auto& teams : fragment_blocks(*tasks_[t])) {
          const auto saved = steps_;
          if (place_fragment(*tasks_[t], teams)) recurse(done, out);
          steps_ = saved;
        }
        done[t] = false;
        continue;
      }
      for (const auto& chains : all_blocks(*tasks_[t])) {
        const auto saved = steps_;
        const auto saved_ex = exhausted_;
        if (place(*tasks_[t], chains)) recurse(done, out);
        steps_ = saved;
        exhausted_ = saved_ex;
      }
      done[t] = false;
    }
  }

  std::vector<std::vector<std::pair<int, ChainSpec>>> all_blocks(const model::Task& task) const {
    std::vector<int> capable;
    for (std::size_t u = 0; u < problem_.scenario.uavs.size(); ++u) {
      const auto& uav = problem_.scenario.uavs[u];
      const auto* st = problem_.state.find(uav.id);
      if (st && st->available && uav.has_capability(task.capability) && !exhausted_[u]) {
        capable.push_back(static_cast<int>(u));
      }
    }
    const int cap = task.split == model::SplitPolicy::relay ? max_ : 1;
    std::vector<ChainSpec> chains;  // every chain over the capable UAVs
    std::vector<ChainSpec> frontier{{}};
    for (int len = 1; len <= cap; ++len) {
      std::vector<ChainSpec> grown;
      for (const auto& prefix : frontier) {
        for (int u : capable) {
          if (!prefix.empty() && prefix.back().uav == u) continue;
          bool again = false, stranded = false;
          for (const auto& m : prefix) {
            again = again || m.uav == u;
            stranded = stranded || (m.uav == u && m.strand);
          }
          if (stranded) continue;
          std::vector<int> stations{-1};
          if (!again) {
            const auto tl = timeline(u, steps_[u]);
            const double charge = steps_[u].empty()
                                      ? problem_.state.find(problem_.scenario.uavs[u].id)->charge
                                      : tl.final_charge;
            const auto& b = problem_.scenario.uavs[u].battery;
            if (charge < b.reserve - 1e-6) stations.clear();  // must recharge first
            if (charge < b.capacity - 1e-6) {
              for (std::size_t s = 0; s < problem_.scenario.world.stations.size(); ++s) {
                stations.push_back(static_cast<int>(s));
              }
            }
          }
          for (int s : stations) {
            for (int strand_prev = 0; strand_prev < (prefix.empty() ? 1 : 2); ++strand_prev) {
              ChainSpec c = prefix;
              if (!c.empty()) c.back().strand = strand_prev == 1;
              bool ok = true;
              for (std::size_t i = 0; i < c.size(); ++i) {
                if (c[i].strand && c[i].uav == u) ok = false;
              }
              if (!ok) continue;
              c.push_back({u, s, false});
              grown.push_back(c);
            }
          }
        }
      }
      chains.insert(chains.end(), grown.begin(), grown.end());
      frontier = grown;
    }
    std::vector<std::vector<std::pair<int, ChainSpec>>> blocks;
    for (std::uint32_t slots = 1; slots < (1u << task.crew_size); ++slots) {
      if (task.hard_crew && slots != (1u << task.crew_size) - 1) continue;
      std::vector<std::vector<std::pair<int, ChainSpec>>> partial{{}};
      for (int k = 0; k < task.crew_size; ++k) {
        if (!(slots & (1u << k))) continue;
        std::vector<std::vector<std::pair<int, ChainSpec>>> grown;
        for (const auto& p : partial) {
          for (const auto& c : chains) {
            bool clash = false;
            for (const auto& [slot, other] : p) {
              for (const auto& a : other) {
                for (const auto& b : c) clash = clash || a.uav == b.uav;
              }
            }
            if (clash) continue;
            auto q = p;
            q.emplace_back(k, c);
            grown.push_back(q);
          }
        }
        partial = grown;
      }
      blocks.insert(blocks.end(), partial.begin(), partial.end());
    }
    return blocks;
  }

  /// Builds the block at origin x into `trial`; returns the least origin its arrivals allow,
  /// or nullopt when the chain shape is not in the space at this origin.
  std::optional<double> build(const model::Task& task,
                              const std::vector<std::pair<int, ChainSpec>>& block, double x,
                              std::vector<std::vector<model::Step>>& trial, bool& bad) const {
    trial = steps_;
    bad = false;
    double need = x;
    const double done = problem_.state.done(task.id);
    for (const auto& [slot, chain] : block) {
      const model::Vec3 vp = task.slot_position(slot);
      const model::Station* home = problem_.scenario.world.nearest_station(vp);
      double off = done;
      for (std::size_t i = 0; i < chain.size(); ++i) {
        const int u = chain[i].uav;
        const auto& uav = problem_.scenario.uavs[u];
        auto& steps = trial[u];
        bool again = false;
        for (std::size_t j = 0; j < i; ++j) again = again || chain[j].uav == u;
        if (again || chain[i].station >= 0) {
          model::Step r;
          r.kind = model::StepKind::recharge;
          r.station = again ? home->id : problem_.scenario.world.stations[chain[i].station].id;
          append_earliest(u, steps, r);
        }
        if (task.tool) {
          const auto tl = timeline(u, steps);
          const auto carried =
              steps.empty() ? problem_.state.find(uav.id)->tool : tl.steps.back().tool_after;
          if (carried != task.tool) {
            if (carried) {
              model::Step d;
              d.kind = model::StepKind::drop_tool;
              d.tool = *carried;
              append_earliest(u, steps, d);
            }
            model::Step p;
            p.kind = model::StepKind::pick_tool;
            p.tool = *task.tool;
            append_earliest(u, steps, p);
          }
        }
        model::Step e;
        e.kind = model::StepKind::execute;
        e.task = task.id;
        e.slot = slot;
        e.offset = off;
        e.start = x + off;
        e.length = 1.0;
        steps.push_back(e);
        const auto tl = timeline(u, steps);
        const auto& st = tl.steps.back();
        need = std::max(need, st.arrival - off);
        const double charge = st.arrival > e.start ? st.charge_at_arrival : st.charge_at_start;
        double length = task.duration - off;
        if (i + 1 < chain.size()) {
          double spare = charge - uav.battery.reserve;
          if (!chain[i].strand) {
            spare -= battery::default_battery_model().travel_energy(
                uav, model::distance(vp, home->position) / uav.speed);
          }
          length = spare > 0 ? battery::default_battery_model().work_seconds_for(uav, spare) : 0.0;
          if (length >= task.duration - off - 1e-7) {
            bad = true;
            length = task.duration - off;
          }
        }
        steps.back().length = length;
        steps.back().end = e.start + length;
        off += length;
        if (bad) break;
      }
    }
    return need;
  }

  bool place(const model::Task& task, const std::vector<std::pair<int, ChainSpec>>& block) {
    std::vector<std::vector<model::Step>> trial;
    bool bad = false;
    double x = task.arrival_time - problem_.state.done(task.id);
    for (int iter = 0; iter < 400; ++iter) {
      const double need = *build(task, block, x, trial, bad);
      if (need <= x + 1e-9) {
        if (bad) return false;
        for (const auto& [slot, chain] : block) {
          for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
            if (chain[i].strand) exhausted_[chain[i].uav] = true;
          }
        }
        steps_ = trial;
        return true;
      }
      x = need;
    }
    return false;
  }

  // ---- fragment tasks: teams working synchronised rounds, meeting at the water level ----
  struct TeamMember {
    int uav;
    int slot;
    int station;  // recharge before the first round (-1 none)
  };
  using Team = std::vector<TeamMember>;

  std::vector<int> recharge_options(int u) const {
    const auto& uav = problem_.scenario.uavs[u];
    const auto* state = problem_.state.find(uav.id);
    const double charge = steps_[u].empty() ? state->charge : timeline(u, steps_[u]).final_charge;
    std::vector<int> options{-1};
    if (charge < uav.battery.reserve - 1e-6) options.clear();
    if (charge < uav.battery.capacity - 1e-6) {
      for (std::size_t s = 0; s < problem_.scenario.world.stations.size(); ++s)
        options.push_back(static_cast<int>(s));
    }
    return options;
  }

  /// Every list of 1..max_teams_ UAV-disjoint teams over every allowed slot set, in every order.
  std::vector<std::vector<Team>> fragment_blocks(const model::Task& task) const {
    std::vector<int> capable;
    for (std::size_t u = 0; u < problem_.scenario.uavs.size(); ++u) {
      const auto& uav = problem_.scenario.uavs[u];
      const auto* st = problem_.state.find(uav.id);
      if (st && st->available && uav.has_capability(task.capability))
        capable.push_back(static_cast<int>(u));
    }
    std::vector<std::vector<Team>> blocks;
    for (std::uint32_t slots = 1; slots < (1u << task.crew_size); ++slots) {
      if (task.hard_crew && slots != (1u << task.crew_size) - 1) continue;
      std::vector<int> slot_list;
      for (int k = 0; k < task.crew_size; ++k)
        if (slots & (1u << k)) slot_list.push_back(k);
      std::vector<Team> teams{{}};  // every injective assignment of UAVs (and recharges) to slots
      for (int k : slot_list) {
        std::vector<Team> grown;
        for (const auto& team : teams) {
          for (int u : capable) {
            bool used = false;
            for (const auto& m : team) used = used || m.uav == u;
            if (used) continue;
            for (int s : recharge_options(u)) {
              auto t = team;
              t.push_back({u, k, s});
              grown.push_back(t);
            }
          }
        }
        teams = grown;
      }
      std::vector<std::vector<Team>> frontier{{}};
      for (int n = 1; n <= max_teams_; ++n) {
        std::vector<std::vector<Team>> grown;
        for (const auto& list : frontier) {
          for (const auto& team : teams) {
            bool clash = false;
            for (const auto& other : list)
              for (const auto& a : other)
                for (const auto& b : team) clash = clash || a.uav == b.uav;
            if (clash) continue;
            auto l = list;
            l.push_back(team);
            grown.push_back(l);
          }
        }
        blocks.insert(blocks.end(), grown.begin(), grown.end());
        frontier = grown;
      }
    }
    return blocks;
  }

  struct Round {
    int team;
    double start, length, most, overhead;
    std::vector<std::pair<int, std::size_t>> steps;  // (uav, step index)
  };

  /// Appends an execute step at `start` (work length 0 for now) and returns its timing.
  check::StepTiming probe_execute(int u, std::vector<model::Step>& steps, const model::Task& task,
                                  int slot, double start) const {
    model::Step e;
    e.kind = model::StepKind::execute;
    e.task = task.id;
    e.slot = slot;
    e.offset = problem_.state.done(task.id);
    e.start = start;
    e.length = 0.0;
    e.end = start;
    steps.push_back(e);
    return timeline(u, steps).steps.back();
  }

  /// The rounds of every team up to instant T, built into `trial`; returns the work they hold.
  double rounds_until(const model::Task& task, const std::vector<Team>& teams, double T,
                      std::vector<std::vector<model::Step>>& trial, std::vector<Round>& rounds,
                      bool& ok) const {
    const auto& model_battery = battery::default_battery_model();
    const double overhead = task.fragment_overhead;
    rounds.clear();
    ok = true;
    // Each team's first round, to find the piece without overhead (earliest, lower team first).
    std::vector<double> first(teams.size());
    for (std::size_t j = 0; j < teams.size(); ++j) {
      double start = task.arrival_time;
      for (const auto& m : teams[j]) {
        auto steps = trial[m.uav];
        start = std::max(start, probe_execute(m.uav, steps, task, m.slot, -1e18).arrival);
      }
      first[j] = start;
    }
    const std::size_t lead = std::min_element(first.begin(), first.end()) - first.begin();
    double held = 0.0;
    for (std::size_t j = 0; j < teams.size(); ++j) {
      double start = first[j];
      for (int r = 0; r < 64; ++r) {
        Round round{
            static_cast<int>(j), start, 0.0, 1e300, (j == lead && r == 0) ? 0.0 : overhead, {}};
        for (const auto& m : teams[j]) {
          const auto& uav = problem_.scenario.uavs[m.uav];
          const model::Vec3 vp = task.slot_position(m.slot);
          const auto st = probe_execute(m.uav, trial[m.uav], task, m.slot, start);
          const double spare =
              st.charge_at_start - uav.battery.reserve -
              check::landing_energy(uav, problem_.scenario.world, vp, model_battery);
          round.most =
              std::min(round.most, spare > 0 ? model_battery.work_seconds_for(uav, spare) : 0.0);
          round.steps.emplace_back(m.uav, trial[m.uav].size() - 1);
        }
        round.length = std::min(round.most, T - start);
        if (round.length - round.overhead <= 1e-6) {
          for (const auto& [u, i] : round.steps)
            trial[u].erase(trial[u].begin() + static_cast<long>(i));
          if (r == 0) ok = false;
          break;
        }
        for (const auto& [u, i] : round.steps) {
          trial[u][i].length = round.length;
          trial[u][i].end = start + round.length;
        }
        held += round.length - round.overhead;
        rounds.push_back(round);
        if (round.length < round.most - 1e-7 || start + round.most >= T - 1e-7) break;
        double next = -1e300;
        for (const auto& m : teams[j]) {
          model::Step rc;
          rc.kind = model::StepKind::recharge;
          rc.station = problem_.scenario.world.nearest_station(task.slot_position(m.slot))->id;
          append_earliest(m.uav, trial[m.uav], rc);
          auto steps = trial[m.uav];
          next = std::max(next, probe_execute(m.uav, steps, task, m.slot, -1e18).arrival);
        }
        start = next;
      }
    }
    return held;
  }

  bool place_fragment(const model::Task& task, const std::vector<Team>& teams) {
    std::vector<std::vector<model::Step>> base = steps_;
    for (const auto& team : teams) {
      for (const auto& m : team) {
        if (m.station >= 0) {
          model::Step r;
          r.kind = model::StepKind::recharge;
          r.station = problem_.scenario.world.stations[m.station].id;
          append_earliest(m.uav, base[m.uav], r);
        }
        if (!task.tool) continue;
        const auto tl = timeline(m.uav, base[m.uav]);
        const auto carried = base[m.uav].empty()
                                 ? problem_.state.find(problem_.scenario.uavs[m.uav].id)->tool
                                 : tl.steps.back().tool_after;
        if (carried == task.tool) continue;
        if (carried) {
          model::Step d;
          d.kind = model::StepKind::drop_tool;
          d.tool = *carried;
          append_earliest(m.uav, base[m.uav], d);
        }
        model::Step p;
        p.kind = model::StepKind::pick_tool;
        p.tool = *task.tool;
        append_earliest(m.uav, base[m.uav], p);
      }
    }
    const double need = task.duration - problem_.state.done(task.id);
    // Water level by bisection: the least T whose rounds hold the remaining work.
    std::vector<Round> rounds;
    std::vector<std::vector<model::Step>> trial;
    bool ok = true;
    double lo = 0.0, hi = 1e7;
    trial = base;
    if (rounds_until(task, teams, hi, trial, rounds, ok) < need - 1e-9 || !ok) return false;
    lo = hi;
    hi = 0.0;
    for (const auto& r : rounds) {
      lo = std::min(lo, r.start);
      hi = std::max(hi, r.start + r.most);
    }
    for (int i = 0; i < 56; ++i) {
      const double mid = 0.5 * (lo + hi);
      trial = base;
      if (rounds_until(task, teams, mid, trial, rounds, ok) >= need - 1e-9 && ok)
        hi = mid;
      else
        lo = mid;
    }
    trial = base;
    rounds_until(task, teams, hi, trial, rounds, ok);
    if (!ok) return false;
    if (task.kind == model::TaskKind::deliver && task.tool && rounds.size() > 1) return false;
    for (std::size_t j = 0; j < teams.size(); ++j) {
      bool any = false;
      for (const auto& r : rounds) any = any || r.team == static_cast<int>(j);
      if (!any) return false;
    }
    // Offsets: the overhead-free round first, then by start; the shortest other round last,
    // taking the exact remainder.
    std::stable_sort(rounds.begin(), rounds.end(), [](const Round& a, const Round& b) {
      if ((a.overhead == 0.0) != (b.overhead == 0.0) && a.team != b.team) return a.overhead == 0.0;
      return a.start < b.start;
    });
    if (rounds.size() > 2) {
      auto shortest =
          std::min_element(rounds.begin() + 1, rounds.end(), [](const Round& a, const Round& b) {
            return a.length - a.overhead < b.length - b.overhead;
          });
      std::rotate(shortest, shortest + 1, rounds.end());
    }
    double offset = problem_.state.done(task.id);
    for (std::size_t i = 0; i < rounds.size(); ++i) {
      const bool last = i + 1 == rounds.size();
      const double useful = last ? task.duration - offset : rounds[i].length - rounds[i].overhead;
      if (!last && useful < task.min_fragment - 1e-7) return false;
      for (const auto& [u, k] : rounds[i].steps) {
        trial[u][k].offset = offset;
        trial[u][k].length = useful + rounds[i].overhead;
        trial[u][k].end = trial[u][k].start + trial[u][k].length;
      }
      offset += useful;
    }
    steps_ = trial;
    return true;
  }

  const model::Problem& problem_;
  check::ProblemIndex index_;
  int max_;
  int max_teams_;
  std::vector<const model::Task*> tasks_;
  std::vector<std::vector<model::Step>> steps_;
  std::vector<bool> exhausted_;
  BruteForceResult result_{std::numeric_limits<double>::infinity(), {}, 0};
};

}  // namespace

BruteForceResult brute_force(const model::Problem& problem, int max_relay_fragments,
                             int max_fragment_teams) {
  return Brute(problem, max_relay_fragments, max_fragment_teams).run();
}

}  // namespace linecrew::testing
