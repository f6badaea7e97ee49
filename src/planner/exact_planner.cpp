// The exact planner: depth-first branch and bound over "blocks" (one task with its whole crew
// and relay chains) appended in a global order. docs/exact.md defines the searched space.
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/greedy_planner.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"

namespace linecrew::planner {

double relative_gap(double incumbent, double lower_bound) {
  if (!std::isfinite(incumbent)) return std::numeric_limits<double>::infinity();
  if (lower_bound >= incumbent) return 0.0;
  return (incumbent - lower_bound) / std::max(std::abs(incumbent), 1e-9);
}

std::string format_progress(const Progress& p) {
  char buffer[160];
  const double gap = relative_gap(p.incumbent, p.lower_bound);
  if (std::isfinite(p.incumbent)) {
    std::snprintf(buffer, sizeof buffer,
                  "nodes %llu  incumbent %.4g  bound %.4g  gap %.2f%%  %.1f s",
                  static_cast<unsigned long long>(p.nodes), p.incumbent, p.lower_bound, 100.0 * gap,
                  p.elapsed_seconds);
  } else {
    std::snprintf(buffer, sizeof buffer, "nodes %llu  incumbent none  bound %.4g  %.1f s",
                  static_cast<unsigned long long>(p.nodes), p.lower_bound, p.elapsed_seconds);
  }
  return buffer;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Own feasibility checks use a tolerance well inside the validator's (check::kTolerance).
constexpr double kEps = 1e-7;

using model::Vec3;

/// Where one UAV is after the steps planned for it so far.
struct Cursor {
  Vec3 pos = Vec3::Zero();
  double time = 0.0;
  double charge = 0.0;
  int tool = -1;
  bool landed = false;
  bool used = false;
  bool exhausted = false;  ///< ended a relay fragment at its reserve: no further steps
  bool emergency = false;  ///< below reserve at the start: must recharge first
};

struct UavInfo {
  const model::Uav* uav = nullptr;
  const model::UavState* state = nullptr;
  bool usable = false;
  int twin = -1;  ///< previous interchangeable UAV (symmetry breaking), or -1
};

struct TaskInfo {
  const model::Task* task = nullptr;
  double done = 0.0;
  double remaining = 0.0;
  int tool = -1;
  std::vector<int> capable;
  std::vector<Vec3> slots;
  std::vector<int> slot_station;      ///< station nearest each viewpoint (relay returns)
  std::vector<double> slot_min_dist;  ///< distance from the nearest other place (travel bound)
  double min_type_cost = 0.0;
  bool forced_out = false;
  model::UnassignableReason reason = model::UnassignableReason::other;
  std::string detail;
};

/// One slot's relay chain: members in order, the recharge before each (−1 none) and the cut
/// kind ending each non-last member's fragment (true: strand at reserve).
struct Chain {
  int slot = 0;
  std::vector<int> members;
  std::vector<int> stations;
  std::vector<bool> strand;
};

/// A decided task with everything needed to apply and undo it.
struct Child {
  int task = -1;
  bool left_out = false;
  std::uint32_t mask = 0;
  std::vector<std::pair<int, std::vector<model::Step>>> steps;
  std::vector<std::pair<int, Cursor>> cursors;
  double cost = 0.0;   ///< increment of the non-makespan terms (weighted)
  double end = -kInf;  ///< latest execute end in the block
  double bound = 0.0;
};

class Search {
 public:
  Search(const model::Problem& problem, const PlannerOptions& options, const ExactOptions& exact,
         ExactStats& stats)
      : problem_(problem),
        options_(options),
        exact_(exact),
        stats_(stats),
        battery_(options.battery_model()),
        weights_(options.weights.value_or(problem.scenario.weights)),
        t0_(problem.state.time) {}

  PlanResult run();

 private:
  // --- setup -----------------------------------------------------------------------------
  int tool_index(const std::string& name) {
    for (std::size_t i = 0; i < tools_.size(); ++i) {
      if (tools_[i] == name) return static_cast<int>(i);
    }
    tools_.push_back(name);
    const model::ToolDepot* depot = problem_.scenario.world.depot_of_tool(name);
    tool_depot_.push_back(depot ? std::optional<Vec3>(depot->position) : std::nullopt);
    return static_cast<int>(tools_.size()) - 1;
  }
  void setup();

  // --- block simulation --------------------------------------------------------------------
  double tt(int u, const Vec3& a, const Vec3& b) const {
    const double speed = uavs_[u].uav->speed;
    return speed > 0.0 ? model::distance(a, b) / speed : 0.0;
  }
  bool go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
          double& charge_start, double& arrival) const;
  bool recharge(int u, Cursor& c, int station, std::vector<model::Step>& out, double& dist) const;
  bool tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>& out,
                 double& dist) const;
  bool simulate(int t, const std::vector<Chain>& chains, Child& out) const;
  void enumerate_blocks(int t, std::vector<Child>& out) const;
  void enumerate_chain(int t, int slot, std::vector<int>& members, std::vector<int>& stations,
                       std::vector<bool>& strand, std::uint32_t blocked,
                       std::vector<Chain>& out) const;

  // --- search --------------------------------------------------------------------------------
  void apply(const Child& c, std::vector<Cursor>& saved);
  void undo(const Child& c, const std::vector<Cursor>& saved);
  double bound() const;
  void dfs();
  void leaf();
  bool out_of_limits();
  double elapsed() const { return options_.clock ? options_.clock() - clock_start_ : 0.0; }
  double cut_threshold() const;
  std::string state_key() const;
  void report_progress();
  double open_bound() const;

  const model::Problem& problem_;
  const PlannerOptions& options_;
  const ExactOptions& exact_;
  ExactStats& stats_;
  const battery::BatteryModel& battery_;
  model::ObjectiveWeights weights_;
  double t0_;

  std::vector<UavInfo> uavs_;
  std::vector<TaskInfo> tasks_;
  std::vector<std::string> tools_;
  std::vector<std::optional<Vec3>> tool_depot_;
  std::vector<Vec3> stations_;
  std::vector<std::string> station_ids_;

  // Mutable search state.
  std::vector<Cursor> cursors_;
  std::vector<std::vector<model::Step>> steps_;
  std::uint64_t decided_ = 0;
  std::vector<int> left_out_;
  double cost_ = 0.0;  ///< non-makespan terms so far
  double end_ = 0.0;   ///< latest execute end so far (absolute), ≥ t0
  int last_task_ = -1;
  std::uint32_t last_mask_ = 0;
  int forced_out_ = 0;

  // Incumbent and bookkeeping.
  model::Plan best_plan_;
  double best_ = kInf;
  bool best_full_ = false;  ///< best plan leaves out only tasks no UAV can do
  bool have_plan_ = false;
  bool cover_pruned_ = false;
  double gap_bound_ = kInf;
  double open_bound_ = kInf;
  bool abort_ = false;
  std::uint64_t nodes_ = 0;
  double clock_start_ = 0.0;
  double last_report_ = 0.0;
  std::vector<std::pair<const std::vector<Child>*, std::size_t>> stack_;
  std::unordered_map<std::string, std::pair<double, double>> table_;
};

void Search::setup() {
  for (const auto& st : problem_.scenario.world.stations) {
    stations_.push_back(st.position);
    station_ids_.push_back(st.id);
  }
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
    c.emergency = c.charge < info.uav->battery.reserve - check::kTolerance;
  }
  // Interchangeable UAVs: same description apart from the id, same state, no work in progress.
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = j; i-- > 0;) {
      const model::Uav& a = *uavs_[i].uav;
      const model::Uav& b = *uavs_[j].uav;
      if (!uavs_[i].usable || !uavs_[j].usable) continue;
      model::UavState sa = *uavs_[i].state;
      model::UavState sb = *uavs_[j].state;
      sa.uav = sb.uav;
      model::Uav ua = a;
      ua.id = b.id;
      if (ua == b && sa == sb && !sa.current_task) {
        uavs_[j].twin = static_cast<int>(i);
        break;
      }
    }
  }

  std::vector<std::string> seen;
  for (const auto& task : problem_.tasks) {
    if (std::find(seen.begin(), seen.end(), task.id) != seen.end()) continue;
    seen.push_back(task.id);
    if (problem_.state.finished(task.id)) continue;
    TaskInfo info;
    info.task = &task;
    info.done = problem_.state.done(task.id);
    info.remaining = task.duration - info.done;
    for (int k = 0; k < task.crew_size; ++k) info.slots.push_back(task.slot_position(k));
    for (const auto& p : info.slots) {
      int best = -1;
      for (std::size_t s = 0; s < stations_.size(); ++s) {
        if (best < 0 ||
            model::distance(p, stations_[s]) < model::distance(p, stations_[best]) - 1e-12) {
          best = static_cast<int>(s);
        }
      }
      info.slot_station.push_back(best);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (uavs_[i].usable && uavs_[i].uav->has_capability(task.capability)) {
        info.capable.push_back(static_cast<int>(i));
      }
    }
    if (task.tool) info.tool = tool_index(*task.tool);
    const int needed = task.hard_crew ? task.crew_size : 1;
    if (info.capable.empty()) {
      info.forced_out = true;
      info.reason = model::UnassignableReason::no_capable_uav;
      info.detail = "no available UAV has \"" + task.capability + "\"";
    } else if (info.tool >= 0 && !tool_depot_[info.tool]) {
      info.forced_out = true;
      info.reason = model::UnassignableReason::tool_missing;
      info.detail = "no depot keeps \"" + *task.tool + "\"";
    } else if (static_cast<int>(info.capable.size()) < needed) {
      info.forced_out = true;
      info.reason = model::UnassignableReason::crew_unavailable;
      info.detail = "needs " + std::to_string(needed) + " capable UAVs";
    } else if (info.remaining <= check::kTolerance) {
      info.forced_out = true;  // nothing left to do but not marked finished: cannot be planned
      info.detail = "no work left but not finished";
    }
    info.min_type_cost = kInf;
    for (int u : info.capable) {
      info.min_type_cost = std::min(
          info.min_type_cost, problem_.scenario.type_costs.cost(uavs_[u].uav->type, task.kind));
    }
    if (info.capable.empty()) info.min_type_cost = 0.0;
    tasks_.push_back(std::move(info));
  }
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
  if (tasks_.size() > 64) throw std::invalid_argument("exact planner: more than 64 tasks");
  if (n > 32) throw std::invalid_argument("exact planner: more than 32 UAVs");
}

bool Search::go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
                double& charge_start, double& arrival) const {
  const model::Uav& uav = *uavs_[u].uav;
  const double d = model::distance(c.pos, place);
  const double travel = uav.speed > 0.0 ? d / uav.speed : 0.0;
  arrival = c.time + travel;
  const double at_arrival = c.charge - battery_.travel_energy(uav, travel);
  // Landed UAVs leave just in time (no hover); airborne ones hover from arrival to start.
  const double hover = c.landed ? 0.0 : std::max(0.0, start - arrival);
  charge_start = at_arrival - (hover > 0.0 ? battery_.hover_energy(uav, hover) : 0.0);
  dist += d;
  return at_arrival >= floor - kEps && charge_start >= floor - kEps;
}

bool Search::recharge(int u, Cursor& c, int station, std::vector<model::Step>& out,
                      double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  const Vec3& place = stations_[static_cast<std::size_t>(station)];
  const double travel = tt(u, c.pos, place);
  const double start = c.time + travel;
  double charge = 0.0;
  double arrival = 0.0;
  const double floor = c.emergency ? 0.0 : uav.battery.reserve;
  if (!go(u, c, place, start, floor, dist, charge, arrival)) return false;
  model::Step step;
  step.kind = model::StepKind::recharge;
  step.station = station_ids_[static_cast<std::size_t>(station)];
  step.start = start;
  step.end = start + battery_.recharge_duration(uav, charge);
  out.push_back(step);
  c.pos = place;
  c.time = step.end;
  c.charge = uav.battery.capacity;
  c.landed = true;
  c.emergency = false;
  return true;
}

bool Search::tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>& out,
                       double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  if (!tool_depot_[tool]) return false;
  const Vec3 place = *tool_depot_[tool];
  const double start = c.time + tt(u, c.pos, place);
  double charge = 0.0;
  double arrival = 0.0;
  if (!go(u, c, place, start, uav.battery.reserve, dist, charge, arrival)) return false;
  model::Step step;
  step.kind = pick ? model::StepKind::pick_tool : model::StepKind::drop_tool;
  step.tool = tools_[static_cast<std::size_t>(tool)];
  step.start = start;
  step.end = start + problem_.scenario.tool_handling_time;
  const double end_charge = charge - battery_.hover_energy(uav, step.end - step.start);
  if (end_charge < uav.battery.reserve - kEps) return false;
  out.push_back(step);
  c.pos = place;
  c.time = step.end;
  c.charge = end_charge;
  c.landed = false;
  c.tool = pick ? tool : -1;
  return true;
}

bool Search::simulate(int t, const std::vector<Chain>& chains, Child& out) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const model::Task& task = *info.task;
  struct Local {
    int uav;
    Cursor cursor;
    std::vector<model::Step> steps;
  };
  std::vector<Local> locals;
  double dist = 0.0;
  double type_cost = 0.0;
  double block_end = -kInf;
  bool shape_bad = false;

  // Runs the block with origin x; returns the least origin its arrivals allow (or NaN: infeasible).
  auto run = [&](double x) -> double {
    locals.clear();
    dist = 0.0;
    type_cost = 0.0;
    block_end = -kInf;
    shape_bad = false;
    double need = x;
    for (const Chain& chain : chains) {
      const Vec3& vp = info.slots[static_cast<std::size_t>(chain.slot)];
      double off = info.done;
      for (std::size_t i = 0; i < chain.members.size(); ++i) {
        const int u = chain.members[i];
        const model::Uav& uav = *uavs_[u].uav;
        auto it =
            std::find_if(locals.begin(), locals.end(), [u](const Local& l) { return l.uav == u; });
        const bool again = it != locals.end();
        if (!again) {
          locals.push_back({u, cursors_[static_cast<std::size_t>(u)], {}});
          it = std::prev(locals.end());
        }
        Cursor& c = it->cursor;
        const int station =
            again ? info.slot_station[static_cast<std::size_t>(chain.slot)] : chain.stations[i];
        if (station >= 0 && !recharge(u, c, station, it->steps, dist)) return std::nan("");
        if (info.tool >= 0 && c.tool != info.tool) {
          if (c.tool >= 0 && !tool_step(u, c, c.tool, false, it->steps, dist)) return std::nan("");
          if (!tool_step(u, c, info.tool, true, it->steps, dist)) return std::nan("");
        }
        const double start = x + off;
        double charge = 0.0;
        double arrival = 0.0;
        if (!go(u, c, vp, start, uav.battery.reserve, dist, charge, arrival)) return std::nan("");
        need = std::max(need, arrival - off);
        const double rest = task.duration - off;
        double length = rest;
        const bool last = i + 1 == chain.members.size();
        if (!last) {
          double spare = charge - uav.battery.reserve;
          if (!chain.strand[i]) {
            const int back = info.slot_station[static_cast<std::size_t>(chain.slot)];
            if (back < 0) return std::nan("");
            spare -=
                battery_.travel_energy(uav, tt(u, vp, stations_[static_cast<std::size_t>(back)]));
          }
          length = spare > 0.0 ? battery_.work_seconds_for(uav, spare) : 0.0;
          if (length <= check::kTolerance || length < task.min_fragment - kEps) return std::nan("");
          if (length >= rest - kEps) {
            shape_bad = true;  // this member could finish alone: no cut at the converged origin
            length = rest;
          }
        }
        const double end_charge = charge - battery_.work_energy(uav, length);
        if (end_charge < uav.battery.reserve - kEps) return std::nan("");
        model::Step step;
        step.kind = model::StepKind::execute;
        step.task = task.id;
        step.slot = chain.slot;
        step.offset = off;
        step.length = length;
        step.start = start;
        step.end = step.start + length;
        it->steps.push_back(step);
        type_cost += check::fragment_type_cost(problem_, uav, task, length);
        block_end = std::max(block_end, step.end);
        c.pos = vp;
        c.time = step.end;
        c.charge = end_charge;
        c.landed = false;
        c.used = true;
        if (!last && chain.strand[i]) c.exhausted = true;
        if (task.kind == model::TaskKind::deliver && info.tool >= 0 &&
            off + length >= task.duration - check::kTolerance && c.tool == info.tool) {
          c.tool = -1;
        }
        off += length;
        if (shape_bad) break;
      }
    }
    return need;
  };

  double x = task.arrival_time - info.done;
  bool converged = false;
  for (int iter = 0; iter < 400; ++iter) {
    const double need = run(x);
    if (std::isnan(need)) return false;
    if (need <= x + 1e-9) {
      converged = true;
      break;
    }
    x = need;
  }
  if (!converged || shape_bad) return false;

  // Cost increments, mirroring check::evaluate term by term.
  const double completion = block_end;
  double cost = weights_.travel_distance * dist + weights_.type_cost * type_cost;
  cost +=
      weights_.weighted_completion * task.priority * std::max(0.0, completion - task.arrival_time);
  if (task.deadline)
    cost += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
  if (!task.hard_crew) {
    const int unfilled = std::max(0, task.crew_size - static_cast<int>(chains.size()));
    cost += weights_.crew_shortfall * task.priority * unfilled * info.remaining;
  }
  out.task = t;
  out.left_out = false;
  out.mask = 0;
  out.steps.clear();
  out.cursors.clear();
  for (auto& l : locals) {
    const model::UavState& state = *uavs_[l.uav].state;
    if (!cursors_[static_cast<std::size_t>(l.uav)].used && state.current_task &&
        !problem_.state.finished(*state.current_task)) {
      const model::Step& first = l.steps.front();
      const bool continued = first.kind == model::StepKind::execute &&
                             first.task == *state.current_task && first.slot == state.current_slot;
      const model::Task* current = problem_.find_task(*state.current_task);
      if (current && !continued) cost += weights_.interruption * current->priority;
    }
    out.mask |= 1u << l.uav;
    out.cursors.emplace_back(l.uav, l.cursor);
    out.steps.emplace_back(l.uav, std::move(l.steps));
  }
  out.cost = cost;
  out.end = block_end;
  return true;
}

void Search::enumerate_chain(int t, int slot, std::vector<int>& members, std::vector<int>& stations,
                             std::vector<bool>& strand, std::uint32_t blocked,
                             std::vector<Chain>& out) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const int cap =
      info.task->split == model::SplitPolicy::relay ? std::max(1, exact_.max_relay_fragments) : 1;
  if (static_cast<int>(members.size()) >= cap) return;
  for (int u : info.capable) {
    if (blocked & (1u << u)) continue;
    const Cursor& c = cursors_[static_cast<std::size_t>(u)];
    if (c.exhausted) continue;
    if (!members.empty() && members.back() == u) continue;
    const auto seen = std::find(members.begin(), members.end(), u);
    const bool again = seen != members.end();
    if (again) {
      bool stranded = false;
      for (std::size_t i = 0; i < members.size(); ++i)
        stranded = stranded || (members[i] == u && strand[i]);
      if (stranded) continue;
    }
    std::vector<int> options;
    if (again) {
      options.push_back(-2);  // forced recharge at the station nearest the viewpoint
    } else {
      if (!c.emergency) options.push_back(-1);
      const bool full = c.charge >= uavs_[u].uav->battery.capacity - check::kTolerance;
      if (!full || exact_.recharge_when_full || c.emergency) {
        for (std::size_t s = 0; s < stations_.size(); ++s) options.push_back(static_cast<int>(s));
      }
    }
    for (int st : options) {
      // The previous member's cut: "return" always; "strand" when it never reappears.
      const int kinds = members.empty() ? 1 : 2;
      for (int kind = 0; kind < kinds; ++kind) {
        if (!members.empty()) strand.back() = kind == 1;
        members.push_back(u);
        stations.push_back(st);
        strand.push_back(false);
        bool ok = true;
        for (std::size_t i = 0; i + 1 < members.size() && ok; ++i) {
          if (!strand[i]) continue;
          for (std::size_t j = i + 1; j < members.size(); ++j) ok = ok && members[j] != members[i];
        }
        if (ok) {
          out.push_back({slot, members, stations, strand});
          enumerate_chain(t, slot, members, stations, strand, blocked, out);
        }
        members.pop_back();
        stations.pop_back();
        strand.pop_back();
      }
      if (!members.empty()) strand.back() = false;
    }
  }
}

void Search::enumerate_blocks(int t, std::vector<Child>& out) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const int crew = info.task->crew_size;
  std::vector<std::uint32_t> slot_sets;
  if (info.task->hard_crew) {
    slot_sets.push_back((1u << crew) - 1);
  } else {
    for (std::uint32_t m = 1; m < (1u << crew); ++m) slot_sets.push_back(m);
  }
  std::vector<Chain> chosen;
  // Assign chains slot by slot; a UAV serves one slot per task.
  auto assign = [&](auto& self, std::uint32_t slots, int next, std::uint32_t used) -> void {
    while (next < crew && !(slots & (1u << next))) ++next;
    if (next >= crew) {
      std::uint32_t mask = 0;
      for (const auto& ch : chosen) {
        for (int u : ch.members) mask |= 1u << u;
      }
      // Symmetry: among interchangeable UAVs, use the earlier one first.
      for (std::size_t u = 0; u < uavs_.size(); ++u) {
        const int twin = uavs_[u].twin;
        if (twin < 0) continue;
        const bool u_used = cursors_[u].used || (mask & (1u << u));
        const bool twin_used =
            cursors_[static_cast<std::size_t>(twin)].used || (mask & (1u << twin));
        if (u_used && !twin_used) return;
      }
      Child child;
      if (simulate(t, chosen, child)) out.push_back(std::move(child));
      return;
    }
    std::vector<Chain> chains;
    std::vector<int> members;
    std::vector<int> stations;
    std::vector<bool> strand;
    enumerate_chain(t, next, members, stations, strand, used, chains);
    for (auto& ch : chains) {
      std::uint32_t add = 0;
      for (int u : ch.members) add |= 1u << u;
      chosen.push_back(std::move(ch));
      self(self, slots, next + 1, used | add);
      chosen.pop_back();
    }
  };
  for (std::uint32_t slots : slot_sets) assign(assign, slots, 0, 0);
}

void Search::apply(const Child& c, std::vector<Cursor>& saved) {
  saved.clear();
  decided_ |= std::uint64_t{1} << c.task;
  if (c.left_out) {
    left_out_.push_back(c.task);
  } else {
    for (const auto& [u, steps] : c.steps) {
      auto& list = steps_[static_cast<std::size_t>(u)];
      list.insert(list.end(), steps.begin(), steps.end());
    }
    for (const auto& [u, cur] : c.cursors) {
      saved.push_back(cursors_[static_cast<std::size_t>(u)]);
      cursors_[static_cast<std::size_t>(u)] = cur;
    }
  }
  cost_ += c.cost;
  end_ = std::max(end_, c.end);
}

void Search::undo(const Child& c, const std::vector<Cursor>& saved) {
  decided_ &= ~(std::uint64_t{1} << c.task);
  if (c.left_out) {
    left_out_.pop_back();
  } else {
    for (const auto& [u, steps] : c.steps) {
      auto& list = steps_[static_cast<std::size_t>(u)];
      list.resize(list.size() - steps.size());
    }
    for (std::size_t i = 0; i < c.cursors.size(); ++i) {
      cursors_[static_cast<std::size_t>(c.cursors[i].first)] = saved[i];
    }
  }
  cost_ -= c.cost;
}

double Search::bound() const {
  const double ms_now = end_;
  double sum = 0.0;
  double best_m = 0.0;
  double work = 0.0;
  bool avg_ok = true;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const TaskInfo& info = tasks_[t];
    const model::Task& task = *info.task;
    const double a = weights_.unassigned * task.priority;
    double earliest_hard = -kInf;
    double earliest_soft = kInf;
    double travel_hard = 0.0;
    double travel_soft = kInf;
    for (std::size_t k = 0; k < info.slots.size(); ++k) {
      double arrive = kInf;
      double dist = info.slot_min_dist[k];
      for (int u : info.capable) {
        const Cursor& c = cursors_[static_cast<std::size_t>(u)];
        if (c.exhausted) continue;
        arrive = std::min(arrive, c.time + tt(u, c.pos, info.slots[k]));
        dist = std::min(dist, model::distance(c.pos, info.slots[k]));
      }
      earliest_hard = std::max(earliest_hard, arrive);
      earliest_soft = std::min(earliest_soft, arrive);
      travel_hard += dist;
      travel_soft = std::min(travel_soft, dist);
    }
    const bool hard = task.hard_crew;
    const double earliest = hard ? earliest_hard : earliest_soft;
    const double fill = hard ? task.crew_size : 1.0;
    double b = kInf;
    double m = 0.0;
    if (std::isfinite(earliest)) {
      const double completion = std::max(task.arrival_time, earliest) + info.remaining;
      b = weights_.weighted_completion * task.priority *
              std::max(0.0, completion - task.arrival_time) +
          weights_.type_cost * fill * info.min_type_cost *
              std::min(1.0, info.remaining / task.duration) +
          weights_.travel_distance * (hard ? travel_hard : travel_soft);
      if (task.deadline)
        b += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
      m = weights_.makespan * std::max(0.0, completion - ms_now);
    }
    sum += std::min(a, b);
    best_m = std::max(best_m, std::min(m, std::max(0.0, a - b)));
    work += fill * info.remaining;
    if (!(a - b >= weights_.makespan * fill * info.remaining)) avg_ok = false;
  }
  // Averaging bound: the k UAVs that do the remaining work end, on average, after their ready
  // times plus the work; the last of them ends no earlier.
  double avg_term = 0.0;
  if (avg_ok && work > 0.0) {
    std::vector<double> ready;
    for (std::size_t u = 0; u < uavs_.size(); ++u) {
      if (uavs_[u].usable && !cursors_[u].exhausted)
        ready.push_back(std::max(cursors_[u].time, t0_));
    }
    std::sort(ready.begin(), ready.end());
    double prefix = 0.0;
    double best = kInf;
    for (std::size_t k = 0; k < ready.size(); ++k) {
      prefix += ready[k];
      best = std::min(best, (prefix + work) / static_cast<double>(k + 1));
    }
    if (std::isfinite(best)) avg_term = weights_.makespan * std::max(0.0, best - ms_now);
  }
  return cost_ + weights_.makespan * (ms_now - t0_) + sum + std::max(best_m, avg_term);
}

double Search::cut_threshold() const {
  if (!std::isfinite(best_)) return kInf;
  const double scale = std::max(1.0, std::abs(best_));
  return best_ - std::max(1e-9 * scale, options_.gap * std::abs(best_));
}

std::string Search::state_key() const {
  std::string key;
  auto put = [&key](const void* p, std::size_t n) { key.append(static_cast<const char*>(p), n); };
  put(&decided_, sizeof decided_);
  put(&last_task_, sizeof last_task_);
  put(&last_mask_, sizeof last_mask_);
  for (const auto& c : cursors_) {
    put(c.pos.data(), 3 * sizeof(double));
    put(&c.time, sizeof c.time);
    put(&c.charge, sizeof c.charge);
    put(&c.tool, sizeof c.tool);
    const char flags =
        static_cast<char>(c.landed | c.used << 1 | c.exhausted << 2 | c.emergency << 3);
    put(&flags, 1);
  }
  return key;
}

bool Search::out_of_limits() {
  if (options_.node_limit > 0 && nodes_ >= options_.node_limit) return true;
  if (options_.clock && options_.time_limit_seconds > 0.0 &&
      elapsed() >= options_.time_limit_seconds)
    return true;
  return false;
}

double Search::open_bound() const {
  double lb = std::min(best_, gap_bound_);
  for (const auto& [children, index] : stack_) {
    if (index < children->size()) lb = std::min(lb, (*children)[index].bound);
  }
  return lb;
}

void Search::report_progress() {
  if (!options_.progress) return;
  Progress p;
  p.incumbent = best_;
  p.lower_bound = open_bound();
  p.nodes = nodes_;
  p.elapsed_seconds = elapsed();
  options_.progress(p);
}

void Search::leaf() {
  ++stats_.leaves;
  model::Plan plan;
  plan.version = options_.plan_version;
  plan.start_time = t0_;
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!steps_[u].empty()) plan.uavs.push_back({uavs_[u].uav->id, steps_[u]});
  }
  std::vector<int> out = left_out_;
  std::sort(out.begin(), out.end());
  for (int t : out) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
    model::Unassignable entry{info.task->id, info.reason, info.detail};
    if (!info.forced_out) {
      entry.detail =
          "exact: no plan in the searched space places it more cheaply than the unassigned penalty";
    }
    plan.unassignable.push_back(std::move(entry));
  }
  const double value = check::evaluate(problem_, plan, weights_, battery_).total;
  const double mine = cost_ + weights_.makespan * (end_ - t0_);
  if (mine > value + 1e-6 * std::max(1.0, std::abs(value))) ++stats_.bound_violations;
  if (value >= best_ - 1e-9 * std::max(1.0, std::abs(best_))) return;
  if (!check::validate(problem_, plan, battery_).empty()) {
    ++stats_.invalid_leaves;
    return;
  }
  best_ = value;
  best_plan_ = std::move(plan);
  have_plan_ = true;
  best_full_ = static_cast<int>(left_out_.size()) == forced_out_;
}

void Search::dfs() {
  ++nodes_;
  if (out_of_limits()) {
    abort_ = true;
    return;
  }
  if (options_.progress) {
    const double now = options_.clock ? elapsed() : static_cast<double>(nodes_);
    const double every = options_.clock ? 0.25 : 20000.0;
    if (now - last_report_ >= every) {
      last_report_ = now;
      report_progress();
    }
  }
  if (std::popcount(decided_) == static_cast<int>(tasks_.size())) {
    leaf();
    return;
  }
  std::vector<Child> children;
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const std::size_t before = children.size();
    enumerate_blocks(static_cast<int>(t), children);
    Child out;
    out.task = static_cast<int>(t);
    out.left_out = true;
    out.cost = weights_.unassigned * tasks_[t].task->priority;
    children.push_back(std::move(out));
    // Partial-order reduction: blocks on disjoint UAVs commute; keep only ascending task order.
    if (last_task_ > static_cast<int>(t)) {
      children.erase(
          std::remove_if(children.begin() + static_cast<std::ptrdiff_t>(before), children.end(),
                         [this](const Child& c) { return (c.mask & last_mask_) == 0; }),
          children.end());
    }
  }
  std::vector<Cursor> saved;
  const double end_at_node = end_;
  for (auto& c : children) {
    apply(c, saved);
    c.bound = bound();
    undo(c, saved);
    end_ = end_at_node;
  }
  std::stable_sort(children.begin(), children.end(),
                   [](const Child& a, const Child& b) { return a.bound < b.bound; });
  stack_.emplace_back(&children, 0);
  const double end_before = end_;
  const int last_task_before = last_task_;
  const std::uint32_t last_mask_before = last_mask_;
  for (std::size_t i = 0; i < children.size(); ++i) {
    stack_.back().second = i;
    const Child& c = children[i];
    if (abort_) {
      open_bound_ = std::min(open_bound_, c.bound);
      break;
    }
    const double threshold = cut_threshold();
    if (c.bound >= threshold) {
      stats_.pruned_bound += children.size() - i;
      if (c.bound < best_ - 1e-9 * std::max(1.0, std::abs(best_)))
        gap_bound_ = std::min(gap_bound_, c.bound);
      if (left_out_.size() == static_cast<std::size_t>(forced_out_)) cover_pruned_ = true;
      break;
    }
    apply(c, saved);
    last_task_ = c.task;
    last_mask_ = c.mask;
    bool skip = false;
    if (exact_.transposition_table) {
      const std::string key = state_key();
      const double ms = end_;
      auto [it, inserted] = table_.try_emplace(key, cost_, ms);
      if (!inserted) {
        if (it->second.first <= cost_ + 1e-12 && it->second.second <= ms + 1e-12) {
          skip = true;
          ++stats_.pruned_table;
        } else if (cost_ <= it->second.first && ms <= it->second.second) {
          it->second = {cost_, ms};
        }
      }
    }
    if (!skip) dfs();
    undo(c, saved);
    end_ = end_before;
    last_task_ = last_task_before;
    last_mask_ = last_mask_before;
    if (abort_) {
      open_bound_ = std::min(open_bound_, c.bound);
      break;
    }
  }
  stack_.pop_back();
}

PlanResult Search::run() {
  clock_start_ = options_.clock ? options_.clock() : 0.0;
  setup();
  end_ = t0_;

  // The trivial incumbent: every task left out (always valid; claims only true reasons).
  // Tasks no UAV can do are decided once, before the search.
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (!tasks_[t].forced_out) continue;
    Child c;
    c.task = static_cast<int>(t);
    c.left_out = true;
    c.cost = weights_.unassigned * tasks_[t].task->priority;
    std::vector<Cursor> saved;
    apply(c, saved);
    ++forced_out_;
  }
  if (exact_.incumbent) {
    const model::Plan& given = *exact_.incumbent;
    if (check::validate(problem_, given, battery_).empty()) {
      best_ = check::evaluate(problem_, given, weights_, battery_).total;
      best_plan_ = given;
      best_plan_.version = options_.plan_version;
      have_plan_ = true;
      stats_.incumbent_used = true;
      int forced_listed = 0;
      for (const auto& u : given.unassignable) {
        for (const auto& info : tasks_) {
          if (info.task->id == u.task && info.forced_out) ++forced_listed;
        }
      }
      best_full_ = static_cast<int>(given.unassignable.size()) == forced_listed;
    }
  }
  stats_.root_bound = bound();
  dfs();

  PlanResult result;
  if (!have_plan_) {
    // Only possible when a limit stopped the search before its first leaf: leave all out.
    model::Plan plan;
    plan.version = options_.plan_version;
    plan.start_time = t0_;
    for (const auto& info : tasks_) {
      plan.unassignable.push_back(
          {info.task->id, info.forced_out ? info.reason : model::UnassignableReason::other,
           info.forced_out ? info.detail : "exact: stopped by a limit before placing it"});
    }
    best_ = check::evaluate(problem_, plan, weights_, battery_).total;
    best_plan_ = std::move(plan);
    best_full_ = forced_out_ == static_cast<int>(tasks_.size());
  }
  result.plan = std::move(best_plan_);
  auto& s = result.stats;
  s.objective = best_;
  s.nodes = nodes_;
  s.elapsed_seconds = elapsed();
  stats_.limit_hit = abort_;
  s.lower_bound = std::min({best_, gap_bound_, open_bound_});
  if (abort_) {
    s.status = best_full_ ? PlanStatus::feasible_time_limit : PlanStatus::no_solution_in_time;
  } else if (forced_out_ > 0 || (!best_full_ && !cover_pruned_)) {
    s.status = PlanStatus::infeasible;
  } else if (s.lower_bound < best_ - 1e-9 * std::max(1.0, std::abs(best_))) {
    s.status = PlanStatus::feasible_time_limit;  // stopped by the optimality gap
  } else {
    s.status = PlanStatus::optimal;
  }
  report_progress();
  return result;
}

}  // namespace

PlanResult ExactPlanner::plan(const model::Problem& problem, const PlannerOptions& options) {
  stats_ = {};
  if (!options_.incumbent && options_.seed_with_greedy) {
    // The greedy plan is the first incumbent: the search then only has to beat it.
    ExactOptions seeded = options_;
    PlannerOptions greedy_options = options;
    greedy_options.progress = nullptr;
    seeded.incumbent = GreedyPlanner().plan(problem, greedy_options).plan;
    Search search(problem, options, seeded, stats_);
    return search.run();
  }
  Search search(problem, options, options_, stats_);
  return search.run();
}

}  // namespace linecrew::planner
