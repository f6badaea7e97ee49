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
  Brute(const model::Problem& problem, int max_fragments)
      : problem_(problem), index_(problem), max_(max_fragments) {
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

  const model::Problem& problem_;
  check::ProblemIndex index_;
  int max_;
  std::vector<const model::Task*> tasks_;
  std::vector<std::vector<model::Step>> steps_;
  std::vector<bool> exhausted_;
  BruteForceResult result_{std::numeric_limits<double>::infinity(), {}, 0};
};

}  // namespace

BruteForceResult brute_force(const model::Problem& problem, int max_relay_fragments) {
  return Brute(problem, max_relay_fragments).run();
}

}  // namespace linecrew::testing
