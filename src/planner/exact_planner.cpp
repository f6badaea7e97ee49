// The exact planner: depth-first branch and bound over "blocks" (one task with its whole crew
// and relay chains) appended in a global order. docs/exact.md defines the searched space.
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/greedy_planner.hpp"

#include <algorithm>
#include <array>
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
  bool emergency = false;  ///< below reserve, or unable to land above it: must recharge first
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

/// One member of a relay chain: the UAV and the recharge before its first piece (−1 none, ≥ 0 a
/// station; a reappearing member always recharges at the station nearest the viewpoint). A
/// member that is not the last works until it has just the charge to land at that station
/// above reserve.
struct Member {
  int uav = -1;
  int station = -1;
};

/// A relay chain in a level's member pool (slot-independent: every slot of a task has the same
/// capable UAVs, so one list serves all slots).
struct ChainRef {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  std::uint32_t mask = 0;  ///< UAVs in the chain
};

/// One slot of a block: which chain (index into the level's chains) serves which slot.
struct Pick {
  int slot = 0;
  std::uint32_t chain = 0;
};

/// A decided task: a compact description (its picks and the resulting UAV cursors live in the
/// level's pools); steps are rebuilt only at improving leaves.
struct Child {
  int task = -1;
  bool left_out = false;
  std::uint32_t mask = 0;
  double cost = 0.0;   ///< increment of the non-makespan terms (weighted)
  double end = -kInf;  ///< latest execute end in the block
  double bound = 0.0;
  std::uint32_t pick_first = 0;
  std::uint32_t pick_count = 0;
  std::uint32_t cursor_first = 0;
  std::uint32_t cursor_count = 0;
};

/// Per-depth buffers, reused across nodes (no allocation per node once warmed up).
struct Level {
  std::vector<Member> members;
  std::vector<ChainRef> chains;
  std::vector<Pick> picks;
  std::vector<std::pair<int, Cursor>> cursors;
  std::vector<Child> children;
  std::vector<Cursor> saved;
  std::size_t index = 0;  ///< child being explored
  void clear() {
    members.clear();
    chains.clear();
    picks.clear();
    cursors.clear();
    children.clear();
    index = 0;
  }
};

/// Result of simulating one block.
struct SimResult {
  int count = 0;
  std::array<int, 32> uav{};
  std::array<Cursor, 32> cursor{};
  double cost = 0.0;
  double end = -kInf;
  std::uint32_t mask = 0;
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 29;
  return h;
}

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
  int fragment_cap(const TaskInfo& info) const {
    return info.task->split == model::SplitPolicy::relay
               ? std::clamp(exact_.max_relay_fragments, 1, 16)
               : 1;
  }
  /// State-independent necessary condition: some `needed` disjoint groups of capable UAVs can
  /// each hold the remaining work in a relay chain, every fragment at most what a full battery
  /// gives above reserve (travel ignored). A task failing it is in no plan of the space.
  bool crew_can_cover(const TaskInfo& info, int needed) const;

  // --- block simulation --------------------------------------------------------------------
  double tt(int u, const Vec3& a, const Vec3& b) const {
    const double speed = uavs_[u].uav->speed;
    return speed > 0.0 ? model::distance(a, b) / speed : 0.0;
  }
  /// check::landing_energy. A step that ends below reserve + this strands the UAV: with
  /// constant rates no continuation can land it.
  double home_energy(int u, const Vec3& at) const {
    return check::landing_energy(*uavs_[u].uav, problem_.scenario.world, at, battery_);
  }
  /// Unused UAVs that start in an emergency fly to their nearest station (the validator asks
  /// it of every plan); appended to steps_.
  void add_forced_recharges();
  bool go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
          double& charge_start, double& arrival) const;
  bool recharge(int u, Cursor& c, int station, std::vector<model::Step>* out, double& dist) const;
  bool tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>* out,
                 double& dist) const;
  /// Simulates task t with the given picks (chains from `level`); with `record`, appends the
  /// steps to steps_ (only once the origin has converged).
  bool simulate(int t, const Pick* picks, int count, const Level& level, SimResult& out,
                bool record);
  void enumerate_chains(int t, Level& level) const;
  void enumerate_chain_rec(int t, std::array<Member, 16>& chain, int size, int cap,
                           Level& level) const;
  void enumerate_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end, Level& level);

  // --- search --------------------------------------------------------------------------------
  void apply(const Child& c, const Level& level, std::vector<Cursor>& saved);
  void undo(const Child& c, const Level& level, const std::vector<Cursor>& saved);
  double earliest_arrival(int u, const TaskInfo& info, int slot) const;
  double bound();
  void dfs(std::size_t depth);
  void leaf(std::size_t depth);
  bool out_of_limits();
  double elapsed() const { return options_.clock ? options_.clock() - clock_start_ : 0.0; }
  double cut_threshold() const;
  std::pair<std::uint64_t, std::uint64_t> state_key() const;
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
  std::vector<std::vector<double>> type_cost_;       ///< [uav][task] J1 table value
  std::vector<int> current_task_;                    ///< task index the UAV is working on, or -1
  std::vector<std::optional<double>> interruption_;  ///< penalty if its work is displaced

  // Mutable search state.
  std::vector<Cursor> cursors_;
  std::vector<Cursor> initial_cursors_;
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
  std::vector<Level> levels_;
  std::size_t active_ = 0;  ///< levels on the current path
  SimResult sim_;
  struct Prefix {
    std::uint64_t generation = 0;
    bool ok = false;
    bool steps = false;
    Cursor cursor;
    double dist = 0.0;
  };
  std::vector<Prefix> prefix_;  ///< [uav][station + 1][tool + 1]
  std::uint64_t generation_ = 0;
  struct Group {
    std::uint32_t mask, begin, end;
  };
  std::vector<Group> groups_;
  bool constant_rate_ = false;
  struct EnergyLimits {
    bool valid = false;
    double min_work_rate = kInf, max_capacity = 0.0, min_fixed = kInf, max_rate = 0.0;
  } energy_;
  static constexpr std::size_t kTableLimit = std::size_t{1} << 22;
  struct Entry {
    std::uint64_t check = 0;
    double cost = 0.0;
    double ms = 0.0;
  };
  std::unordered_map<std::uint64_t, Entry> table_;
  // Bound scratch.
  std::vector<double> ready_;
  struct Job {
    double ratio, p, w, arr;
  };
  std::vector<Job> jobs_;
};

void Search::setup() {
  for (const auto& st : problem_.scenario.world.stations) {
    stations_.push_back(st.position);
    station_ids_.push_back(st.id);
  }
  constant_rate_ = dynamic_cast<const battery::ConstantRateBattery*>(&battery_) != nullptr;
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
    } else if (!crew_can_cover(info, needed)) {
      info.forced_out = true;
      info.reason = model::UnassignableReason::out_of_range;
      info.detail = "exact: no crew of capable UAVs, even on full batteries, holds the " +
                    std::to_string(info.remaining) + " s of work within " +
                    std::to_string(fragment_cap(info)) + " fragment(s) per slot";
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
  type_cost_.assign(n, std::vector<double>(tasks_.size(), 0.0));
  current_task_.assign(n, -1);
  interruption_.assign(n, std::nullopt);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      type_cost_[i][t] =
          problem_.scenario.type_costs.cost(uavs_[i].uav->type, tasks_[t].task->kind);
    }
    const model::UavState* state = uavs_[i].state;
    if (!state || !state->current_task || problem_.state.finished(*state->current_task)) continue;
    const model::Task* current = problem_.find_task(*state->current_task);
    if (!current) continue;
    interruption_[i] = weights_.interruption * current->priority;
    for (std::size_t t = 0; t < tasks_.size(); ++t) {
      if (tasks_[t].task->id == *state->current_task) current_task_[i] = static_cast<int>(t);
    }
  }
  initial_cursors_ = cursors_;
  for (std::size_t i = 0; i < n; ++i) {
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
  if (tasks_.size() > 64) {
    throw std::invalid_argument("exact planner: at most 64 tasks (this problem has " +
                                std::to_string(tasks_.size()) + "); use the greedy planner");
  }
  if (n > 32) {
    throw std::invalid_argument("exact planner: at most 32 UAVs (this problem has " +
                                std::to_string(n) + "); use the greedy planner");
  }
}

bool Search::crew_can_cover(const TaskInfo& info, int needed) const {
  const std::size_t k = info.capable.size();
  const std::size_t slots = info.slots.size();
  if (needed <= 0 || static_cast<std::size_t>(needed) > slots) return true;
  double leaves = 1.0;
  for (std::size_t i = 0; i < k; ++i) leaves *= static_cast<double>(slots + 1);
  if (leaves > 2e5) return true;  // not worth it: assume coverable
  const int cap = fragment_cap(info);
  // most[i][s]: longest fragment UAV i can work at slot s. Its charge at the viewpoint is at most
  // its initial charge less the direct flight from its start, or (after any recharge) a full
  // battery less the flight from the nearest station (constant-rate travel energy: any detour
  // costs more). Other batteries: the full battery, travel ignored.
  std::vector<std::vector<double>> most(k, std::vector<double>(slots));
  for (std::size_t i = 0; i < k; ++i) {
    const int u = info.capable[i];
    const model::Uav& uav = *uavs_[u].uav;
    const model::UavState& state = *uavs_[u].state;
    for (std::size_t sl = 0; sl < slots; ++sl) {
      const Vec3& vp = info.slots[sl];
      double charge = std::max(uav.battery.capacity, state.charge);
      if (constant_rate_) {
        double from_station = -kInf;
        for (const auto& st : stations_) {
          from_station = std::max(
              from_station, uav.battery.capacity - battery_.travel_energy(uav, tt(u, st, vp)));
        }
        charge = std::max(state.charge - battery_.travel_energy(uav, tt(u, state.position, vp)),
                          from_station);
      }
      most[i][sl] =
          battery_.work_seconds_for(uav, std::max(0.0, charge - uav.battery.reserve) + 1e-6);
    }
  }
  const double need = info.remaining - 1e-6;
  // Per slot, the best two fragment lengths of its group; a chain alternates them.
  std::vector<std::array<double, 2>> top(slots, {-1.0, -1.0});
  auto holds = [&](const std::array<double, 2>& t) {
    if (t[0] < 0.0) return false;
    if (t[1] < 0.0) return t[0] >= need;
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

bool Search::go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
                double& charge_start, double& arrival) const {
  const check::Leg leg =
      check::leg_to(*uavs_[u].uav, c.pos, place, c.time, c.charge, c.landed, start, battery_);
  arrival = c.time + leg.travel_time;  // the earliest arrival: what constrains a block's origin
  charge_start = leg.charge_at_start;
  dist += leg.distance;
  return leg.charge_at_arrival >= floor - kEps && charge_start >= floor - kEps;
}

bool Search::recharge(int u, Cursor& c, int station, std::vector<model::Step>* out,
                      double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  const Vec3& place = stations_[static_cast<std::size_t>(station)];
  const double travel = tt(u, c.pos, place);
  const double start = c.time + travel;
  double charge = 0.0;
  double arrival = 0.0;
  const double floor = c.emergency ? 0.0 : uav.battery.reserve;
  if (!go(u, c, place, start, floor, dist, charge, arrival)) return false;
  const double end = start + battery_.recharge_duration(uav, charge);
  if (out) {
    model::Step step;
    step.kind = model::StepKind::recharge;
    step.station = station_ids_[static_cast<std::size_t>(station)];
    step.start = start;
    step.end = end;
    out->push_back(std::move(step));
  }
  c.pos = place;
  c.time = end;
  c.charge = uav.battery.capacity;
  c.landed = true;
  c.emergency = false;
  return true;
}

bool Search::tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>* out,
                       double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  if (!tool_depot_[tool]) return false;
  const Vec3 place = *tool_depot_[tool];
  const double start = c.time + tt(u, c.pos, place);
  double charge = 0.0;
  double arrival = 0.0;
  if (!go(u, c, place, start, uav.battery.reserve, dist, charge, arrival)) return false;
  const double end = start + problem_.scenario.tool_handling_time;
  const double end_charge = charge - battery_.hover_energy(uav, end - start);
  if (end_charge < uav.battery.reserve + home_energy(u, place) - kEps) return false;
  if (out) {
    model::Step step;
    step.kind = pick ? model::StepKind::pick_tool : model::StepKind::drop_tool;
    step.tool = tools_[static_cast<std::size_t>(tool)];
    step.start = start;
    step.end = end;
    out->push_back(std::move(step));
  }
  c.pos = place;
  c.time = end;
  c.charge = end_charge;
  c.landed = false;
  c.tool = pick ? tool : -1;
  return true;
}

bool Search::simulate(int t, const Pick* picks, int count, const Level& level, SimResult& out,
                      bool record) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const model::Task& task = *info.task;
  std::array<int, 32> local_of;
  local_of.fill(-1);
  std::array<int, 32> first_state{};  // per local: 0 no step yet, 1 continues its task, 2 other
  out.count = 0;
  double dist = 0.0;
  double type_cost = 0.0;
  double block_end = -kInf;
  bool shape_bad = false;

  // Runs the block with origin x; returns the least origin its arrivals allow (or NaN: infeasible).
  auto run = [&](double x, bool rec) -> double {
    for (int i = 0; i < out.count; ++i) local_of[static_cast<std::size_t>(out.uav[i])] = -1;
    out.count = 0;
    dist = 0.0;
    type_cost = 0.0;
    block_end = -kInf;
    shape_bad = false;
    double need = x;
    for (int p = 0; p < count; ++p) {
      const ChainRef& chain = level.chains[picks[p].chain];
      const int slot = picks[p].slot;
      const Vec3& vp = info.slots[static_cast<std::size_t>(slot)];
      double off = info.done;
      for (std::uint32_t i = 0; i < chain.count; ++i) {
        const Member& member = level.members[chain.first + i];
        const int u = member.uav;
        const model::Uav& uav = *uavs_[u].uav;
        const bool again = local_of[static_cast<std::size_t>(u)] >= 0;
        if (!again) {
          local_of[static_cast<std::size_t>(u)] = out.count;
          out.uav[static_cast<std::size_t>(out.count)] = u;
          out.cursor[static_cast<std::size_t>(out.count)] = cursors_[static_cast<std::size_t>(u)];
          first_state[static_cast<std::size_t>(out.count)] = 0;
          ++out.count;
        }
        const auto li = static_cast<std::size_t>(local_of[static_cast<std::size_t>(u)]);
        Cursor& c = out.cursor[li];
        std::vector<model::Step>* steps = rec ? &steps_[static_cast<std::size_t>(u)] : nullptr;
        const int station =
            again ? info.slot_station[static_cast<std::size_t>(slot)] : member.station;
        // A first member's steps before the viewpoint do not depend on the origin: cached per
        // node (cursors_ are fixed while a node's children are generated).
        Prefix* cached = nullptr;
        if (!again && !rec && station >= -1) {
          cached = &prefix_[(static_cast<std::size_t>(u) * (stations_.size() + 1) +
                             static_cast<std::size_t>(station + 1)) *
                                (tools_.size() + 1) +
                            static_cast<std::size_t>(info.tool + 1)];
        }
        if (cached && cached->generation == generation_) {
          if (!cached->ok) return std::nan("");
          c = cached->cursor;
          dist += cached->dist;
          if (cached->steps) first_state[li] = 2;
        } else {
          double pre = 0.0;  // from zero, so a cached and a fresh prefix add the same value
          bool ok = true;
          bool any = false;
          if (station >= 0) {
            any = true;
            ok = recharge(u, c, station, steps, pre);
          }
          if (ok && info.tool >= 0 && c.tool != info.tool) {
            any = true;
            if (c.tool >= 0) ok = tool_step(u, c, c.tool, false, steps, pre);
            if (ok) ok = tool_step(u, c, info.tool, true, steps, pre);
          }
          if (cached) *cached = {generation_, ok, any, c, pre};
          if (!ok) return std::nan("");
          dist += pre;
          if (any && first_state[li] == 0) first_state[li] = 2;
        }
        if (first_state[li] == 0) {
          first_state[li] = (current_task_[static_cast<std::size_t>(u)] == t &&
                             uavs_[u].state->current_slot == slot)
                                ? 1
                                : 2;
        }
        const double start = x + off;
        double charge = 0.0;
        double arrival = 0.0;
        if (!go(u, c, vp, start, uav.battery.reserve, dist, charge, arrival)) return std::nan("");
        need = std::max(need, arrival - off);
        const double rest = task.duration - off;
        double length = rest;
        const bool last = i + 1 == chain.count;
        if (!last) {
          double spare = charge - uav.battery.reserve;
          if (info.slot_station[static_cast<std::size_t>(slot)] < 0) return std::nan("");
          spare -= home_energy(u, vp);
          length = spare > 0.0 ? battery_.work_seconds_for(uav, spare) : 0.0;
          if (length <= check::kTolerance || length < task.min_fragment - kEps) return std::nan("");
          if (length >= rest - kEps) {
            shape_bad = true;  // this member could finish alone: no cut at the converged origin
            length = rest;
          }
        }
        const double end_charge = charge - battery_.work_energy(uav, length);
        if (end_charge < uav.battery.reserve + home_energy(u, vp) - kEps) return std::nan("");
        if (steps) {
          model::Step step;
          step.kind = model::StepKind::execute;
          step.task = task.id;
          step.slot = slot;
          step.offset = off;
          step.length = length;
          step.start = start;
          step.end = step.start + length;
          steps->push_back(std::move(step));
        }
        if (task.duration > 0.0) {
          type_cost += type_cost_[static_cast<std::size_t>(u)][static_cast<std::size_t>(t)] *
                       std::min(1.0, length / task.duration);
        }
        block_end = std::max(block_end, start + length);
        c.pos = vp;
        c.time = start + length;
        c.charge = end_charge;
        c.landed = false;
        c.used = true;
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
    const double need = run(x, false);
    if (std::isnan(need)) return false;
    if (need <= x + 1e-9) {
      converged = true;
      break;
    }
    x = need;
  }
  if (!converged || shape_bad) return false;
  if (record) run(x, true);

  // Cost increments, mirroring check::evaluate term by term.
  const double completion = block_end;
  double cost = weights_.travel_distance * dist + weights_.type_cost * type_cost;
  cost +=
      weights_.weighted_completion * task.priority * std::max(0.0, completion - task.arrival_time);
  if (task.deadline)
    cost += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
  if (!task.hard_crew) {
    const int unfilled = std::max(0, task.crew_size - count);
    cost += weights_.crew_shortfall * task.priority * unfilled * info.remaining;
  }
  out.mask = 0;
  for (int i = 0; i < out.count; ++i) {
    const int u = out.uav[static_cast<std::size_t>(i)];
    if (!cursors_[static_cast<std::size_t>(u)].used && interruption_[static_cast<std::size_t>(u)] &&
        first_state[static_cast<std::size_t>(i)] != 1)
      cost += *interruption_[static_cast<std::size_t>(u)];
    out.mask |= 1u << u;
  }
  out.cost = cost;
  out.end = block_end;
  return true;
}

void Search::enumerate_chain_rec(int t, std::array<Member, 16>& chain, int size, int cap,
                                 Level& level) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  if (size >= cap) return;
  for (int u : info.capable) {
    const Cursor& c = cursors_[static_cast<std::size_t>(u)];
    if (size > 0 && chain[static_cast<std::size_t>(size - 1)].uav == u) continue;
    bool again = false;
    for (int i = 0; i < size; ++i) again = again || chain[static_cast<std::size_t>(i)].uav == u;
    std::array<int, 34> options{};
    int n_options = 0;
    if (again) {
      options[static_cast<std::size_t>(n_options++)] = -2;  // forced recharge, nearest station
    } else {
      if (!c.emergency) options[static_cast<std::size_t>(n_options++)] = -1;
      const bool full = c.charge >= uavs_[u].uav->battery.capacity - check::kTolerance;
      if (!full || exact_.recharge_when_full || c.emergency) {
        for (std::size_t s = 0; s < stations_.size() && n_options < 34; ++s)
          options[static_cast<std::size_t>(n_options++)] = static_cast<int>(s);
      }
    }
    for (int o = 0; o < n_options; ++o) {
      chain[static_cast<std::size_t>(size)] = {u, options[static_cast<std::size_t>(o)]};
      ChainRef ref;
      ref.first = static_cast<std::uint32_t>(level.members.size());
      ref.count = static_cast<std::uint32_t>(size + 1);
      for (int i = 0; i <= size; ++i) {
        level.members.push_back(chain[static_cast<std::size_t>(i)]);
        ref.mask |= 1u << chain[static_cast<std::size_t>(i)].uav;
      }
      level.chains.push_back(ref);
      enumerate_chain_rec(t, chain, size + 1, cap, level);
    }
  }
}

void Search::enumerate_chains(int t, Level& level) const {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const int cap = info.task->split == model::SplitPolicy::relay
                      ? std::clamp(exact_.max_relay_fragments, 1, 16)
                      : 1;
  std::array<Member, 16> chain{};
  enumerate_chain_rec(t, chain, 0, cap, level);
}

void Search::enumerate_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                              Level& level) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const int crew = info.task->crew_size;
  const bool must_share = last_task_ > t;  // partial-order reduction
  // Chains grouped by their UAV set, so each slot only visits groups disjoint from the UAVs
  // already chosen (the order of chains within a group is kept).
  std::stable_sort(level.chains.begin() + chain_begin, level.chains.begin() + chain_end,
                   [](const ChainRef& a, const ChainRef& b) { return a.mask < b.mask; });
  groups_.clear();
  for (std::uint32_t ch = chain_begin; ch < chain_end; ++ch) {
    if (groups_.empty() || groups_.back().mask != level.chains[ch].mask)
      groups_.push_back({level.chains[ch].mask, ch, ch});
    groups_.back().end = ch + 1;
  }
  std::array<Pick, 32> picks{};
  auto assign = [&](auto& self, std::uint32_t slots, int next, int count,
                    std::uint32_t used) -> void {
    while (next < crew && !(slots & (1u << next))) ++next;
    if (next >= crew) {
      if (must_share && (used & last_mask_) == 0) return;
      // Symmetry: among interchangeable UAVs, use the earlier one first.
      for (std::size_t u = 0; u < uavs_.size(); ++u) {
        const int twin = uavs_[u].twin;
        if (twin < 0) continue;
        const bool u_used = cursors_[u].used || (used & (1u << u));
        const bool twin_used =
            cursors_[static_cast<std::size_t>(twin)].used || (used & (1u << twin));
        if (u_used && !twin_used) return;
      }
      ++stats_.blocks_simulated;
      if (!simulate(t, picks.data(), count, level, sim_, false)) return;
      Child child;
      child.task = t;
      child.left_out = false;
      child.mask = sim_.mask;
      child.cost = sim_.cost;
      child.end = sim_.end;
      child.pick_first = static_cast<std::uint32_t>(level.picks.size());
      child.pick_count = static_cast<std::uint32_t>(count);
      level.picks.insert(level.picks.end(), picks.begin(), picks.begin() + count);
      child.cursor_first = static_cast<std::uint32_t>(level.cursors.size());
      child.cursor_count = static_cast<std::uint32_t>(sim_.count);
      for (int i = 0; i < sim_.count; ++i)
        level.cursors.emplace_back(sim_.uav[static_cast<std::size_t>(i)],
                                   sim_.cursor[static_cast<std::size_t>(i)]);
      level.children.push_back(child);
      return;
    }
    for (const Group& group : groups_) {
      if (used & group.mask) continue;
      for (std::uint32_t ch = group.begin; ch < group.end; ++ch) {
        picks[static_cast<std::size_t>(count)] = {next, ch};
        self(self, slots, next + 1, count + 1, used | group.mask);
      }
    }
  };
  if (crew <= 0 || crew > 31) return;
  if (info.task->hard_crew) {
    assign(assign, (1u << crew) - 1, 0, 0, 0u);
  } else {
    for (std::uint32_t m = 1; m < (1u << crew); ++m) assign(assign, m, 0, 0, 0u);
  }
}

void Search::apply(const Child& c, const Level& level, std::vector<Cursor>& saved) {
  saved.clear();
  decided_ |= std::uint64_t{1} << c.task;
  if (c.left_out) {
    left_out_.push_back(c.task);
  } else {
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      const auto& [u, cur] = level.cursors[c.cursor_first + i];
      saved.push_back(cursors_[static_cast<std::size_t>(u)]);
      cursors_[static_cast<std::size_t>(u)] = cur;
    }
  }
  cost_ += c.cost;
  end_ = std::max(end_, c.end);
}

void Search::undo(const Child& c, const Level& level, const std::vector<Cursor>& saved) {
  decided_ &= ~(std::uint64_t{1} << c.task);
  if (c.left_out) {
    left_out_.pop_back();
  } else {
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      cursors_[static_cast<std::size_t>(level.cursors[c.cursor_first + i].first)] = saved[i];
    }
  }
  cost_ -= c.cost;
}

double Search::earliest_arrival(int u, const TaskInfo& info, int slot) const {
  // The first member of a slot's chain reaches the viewpoint exactly as simulate() moves it:
  // optional recharge, tool drop / pick, then the flight; none of this depends on the origin.
  const Cursor& c0 = cursors_[static_cast<std::size_t>(u)];
  const model::Uav& uav = *uavs_[u].uav;
  const Vec3& vp = info.slots[static_cast<std::size_t>(slot)];
  double best = kInf;
  const bool full = c0.charge >= uav.battery.capacity - check::kTolerance;
  const bool stations = !full || exact_.recharge_when_full || c0.emergency;
  const int n = stations ? static_cast<int>(stations_.size()) : 0;
  for (int s = c0.emergency ? 0 : -1; s < n; ++s) {
    Cursor c = c0;
    double dist = 0.0;
    if (s >= 0 && !recharge(u, c, s, nullptr, dist)) continue;
    if (info.tool >= 0 && c.tool != info.tool) {
      if (c.tool >= 0 && !tool_step(u, c, c.tool, false, nullptr, dist)) continue;
      if (!tool_step(u, c, info.tool, true, nullptr, dist)) continue;
    }
    const double travel = tt(u, c.pos, vp);
    if (c.charge - battery_.travel_energy(uav, travel) < uav.battery.reserve - kEps) continue;
    best = std::min(best, c.time + travel);
  }
  return best;
}

double Search::bound() {
  const double ms_now = end_;
  const double base = cost_ + weights_.makespan * (ms_now - t0_);
  double sum = 0.0;
  double best_m = 0.0;
  double work = 0.0;
  double wc_single = 0.0;  // Σ over must-do tasks of their weighted-completion lower bounds
  double must_work = 0.0;
  jobs_.clear();
  std::array<double, 32> arrive_u{};
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const TaskInfo& info = tasks_[t];
    const model::Task& task = *info.task;
    const double a = weights_.unassigned * task.priority;
    // A task whose omission alone reaches the incumbent is done in every improving completion.
    const bool must = base + a >= best_;
    const bool hard = task.hard_crew;
    const std::size_t nslots = info.slots.size();
    double earliest = hard ? -kInf : kInf;
    double travel_hard = 0.0;
    double travel_soft = kInf;
    // arrival[k][i]: earliest arrival of capable UAV i at slot k as a chain's first member.
    std::array<std::array<double, 8>, 8> arrival{};
    const std::size_t ncap = info.capable.size();
    const bool assign = hard && nslots > 1 && nslots <= 4 && ncap <= 8;
    for (std::size_t k = 0; k < nslots; ++k) {
      double arrive = kInf;
      double dist = info.slot_min_dist[k];
      for (std::size_t i = 0; i < ncap; ++i) {
        const int u = info.capable[i];
        const Cursor& c = cursors_[static_cast<std::size_t>(u)];
        arrive_u[i] = earliest_arrival(u, info, static_cast<int>(k));
        dist = std::min(dist, model::distance(c.pos, info.slots[k]));
        arrive = std::min(arrive, arrive_u[i]);
        if (assign) arrival[k][i] = arrive_u[i];
      }
      earliest = hard ? std::max(earliest, arrive) : std::min(earliest, arrive);
      travel_hard += dist;
      travel_soft = std::min(travel_soft, dist);
    }
    if (assign && std::isfinite(earliest)) {
      // Hard crew: distinct first members; the start waits for the slowest of them (bottleneck
      // assignment, by enumeration: at most 4 slots × 8 UAVs).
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
      earliest = best_assign;
    }
    const double fill = hard ? task.crew_size : 1.0;
    double b = kInf;
    double m = 0.0;
    double wc = 0.0;
    if (std::isfinite(earliest)) {
      const double completion = std::max(task.arrival_time, earliest) + info.remaining;
      wc = weights_.weighted_completion * task.priority *
           std::max(0.0, completion - task.arrival_time);
      b = wc +
          weights_.type_cost * fill * info.min_type_cost *
              std::min(1.0, info.remaining / task.duration) +
          weights_.travel_distance * (hard ? travel_hard : travel_soft);
      if (task.deadline)
        b += weights_.deadline_excess * task.priority * std::max(0.0, completion - *task.deadline);
      m = weights_.makespan * std::max(0.0, completion - ms_now);
    }
    if (must) {
      if (!std::isfinite(b)) return kInf;  // must be done and cannot be
      sum += b;
      best_m = std::max(best_m, m);
      work += fill * info.remaining;
      must_work += fill * info.remaining;
      wc_single += wc;
      const double w = weights_.weighted_completion * task.priority / fill;
      for (int k = 0; k < static_cast<int>(fill); ++k) {
        jobs_.push_back({info.remaining > 0.0 ? w / info.remaining : kInf, info.remaining, w,
                         task.arrival_time});
      }
    } else {
      sum += std::min(a, b);
      best_m = std::max(best_m, std::min(m, std::max(0.0, a - b)));
      // Tasks that may be left out enter the averaging bound only when leaving them out cannot
      // pay for the makespan their work adds.
      if (a - b >= weights_.makespan * fill * info.remaining) work += fill * info.remaining;
    }
  }
  // Capacity of the fleet: G(W) = earliest instant by which the UAVs, each from its ready time,
  // can have done W seconds of work (a concave, increasing function of W).
  ready_.clear();
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (uavs_[u].usable) ready_.push_back(std::max(cursors_[u].time, t0_));
  }
  std::sort(ready_.begin(), ready_.end());
  auto capacity_inverse = [this](double w) {
    double prefix = 0.0;
    double best = kInf;
    for (std::size_t k = 0; k < ready_.size(); ++k) {
      prefix += ready_[k];
      best = std::min(best, (prefix + w) / static_cast<double>(k + 1));
    }
    return best;
  };
  // Energy: work the fleet's charge above reserve cannot pay for needs recharges, and recharge
  // time occupies UAVs before that work ends (constant-rate batteries: each recharge takes at
  // least the fixed time, and the missing energy at the fastest rate).
  double recharge_time = 0.0;
  if (constant_rate_ && must_work > 0.0 && energy_.valid) {
    double avail = 0.0;
    for (std::size_t u = 0; u < uavs_.size(); ++u) {
      if (!uavs_[u].usable) continue;
      avail += std::max(0.0, cursors_[u].charge - uavs_[u].uav->battery.reserve);
    }
    const double deficit = must_work * energy_.min_work_rate - avail;
    if (deficit > 1e-9) {
      const double recharges = std::ceil(deficit / energy_.max_capacity - 1e-12);
      recharge_time = std::max(1.0, recharges) * energy_.min_fixed + deficit / energy_.max_rate;
    }
  }
  // Averaging bound: the last of the UAVs doing the remaining work ends no earlier than G(work).
  double avg_term = 0.0;
  if (work > 0.0) {
    const double g = capacity_inverse(work + recharge_time);
    if (std::isfinite(g)) avg_term = weights_.makespan * std::max(0.0, g - ms_now);
  }
  // Weighted completion of the must-do tasks, as slot jobs (weight shared by the slots of a hard
  // crew): ordering them by completion, job j completes no earlier than G(work of the jobs
  // completed by then) ≥ the chord of G over [0, total]; Smith's rule minimises the linearised sum.
  double wc_extra = 0.0;
  if (!jobs_.empty() && !ready_.empty()) {
    double total = 0.0;
    for (const Job& j : jobs_) total += j.p;
    const double g0 = ready_.front();
    const double g1 = capacity_inverse(total);
    if (total > 0.0 && std::isfinite(g1)) {
      const double slope = (g1 - g0) / total;
      std::sort(jobs_.begin(), jobs_.end(),
                [](const Job& x, const Job& y) { return x.ratio > y.ratio; });
      double cumulative = 0.0;
      double wspt = 0.0;
      for (const Job& j : jobs_) {
        cumulative += j.p;
        wspt += j.w * (g0 + slope * cumulative - j.arr);
      }
      wc_extra = std::max(0.0, wspt - wc_single);
    }
  }
  return base + sum + wc_extra + std::max(best_m, avg_term);
}

double Search::cut_threshold() const {
  if (!std::isfinite(best_)) return kInf;
  const double scale = std::max(1.0, std::abs(best_));
  return best_ - std::max(1e-9 * scale, options_.gap * std::abs(best_));
}

std::pair<std::uint64_t, std::uint64_t> Search::state_key() const {
  // Two independent 64-bit hashes of the exact state: the first indexes the table, the second
  // confirms the match (a false match needs both to collide).
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  std::uint64_t g = 0x13198a2e03707344ULL;
  auto put = [&](std::uint64_t v) {
    h = mix(h, v);
    g = mix(g ^ 0x5bd1e995ULL, v);
  };
  put(decided_);
  put(static_cast<std::uint64_t>(static_cast<std::int64_t>(last_task_)));
  put(last_mask_);
  for (const auto& c : cursors_) {
    put(std::bit_cast<std::uint64_t>(c.pos.x()));
    put(std::bit_cast<std::uint64_t>(c.pos.y()));
    put(std::bit_cast<std::uint64_t>(c.pos.z()));
    put(std::bit_cast<std::uint64_t>(c.time));
    put(std::bit_cast<std::uint64_t>(c.charge));
    put(static_cast<std::uint64_t>(static_cast<std::int64_t>(c.tool)) << 8 |
        static_cast<std::uint64_t>(c.landed | c.used << 1 | c.emergency << 2));
  }
  return {h, g};
}

bool Search::out_of_limits() {
  if (options_.node_limit > 0 && nodes_ >= options_.node_limit) return true;
  if (options_.clock && options_.time_limit_seconds > 0.0 && (nodes_ & 15) == 0 &&
      elapsed() >= options_.time_limit_seconds)
    return true;
  return false;
}

double Search::open_bound() const {
  double lb = std::min(best_, gap_bound_);
  for (std::size_t d = 0; d < active_; ++d) {
    const Level& level = levels_[d];
    if (level.index < level.children.size()) lb = std::min(lb, level.children[level.index].bound);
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

void Search::add_forced_recharges() {
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!uavs_[u].usable || !steps_[u].empty() || !initial_cursors_[u].emergency) continue;
    const int ui = static_cast<int>(u);
    Cursor c = initial_cursors_[u];
    const auto& world = problem_.scenario.world;
    const model::Station* nearest = world.nearest_station(c.pos);
    double dist = 0.0;
    // stations_ lists world.stations in order. The recharge fails only for a doomed UAV.
    if (nearest)
      recharge(ui, c, static_cast<int>(nearest - world.stations.data()), &steps_[u], dist);
  }
}

void Search::leaf(std::size_t depth) {
  ++stats_.leaves;
  const double mine = cost_ + weights_.makespan * (end_ - t0_);
  const double tol = 1e-9 * std::max(1.0, std::abs(best_));
  // The own cost never exceeds evaluate() (checked below whenever a leaf is evaluated), so a
  // leaf whose own cost does not beat the incumbent cannot either.
  if (!exact_.evaluate_every_leaf && mine >= best_ - tol) return;
  // Rebuild the steps by replaying the blocks on the path (deterministic: same cursors, same
  // floating-point operations as when the children were generated).
  const std::vector<Cursor> keep = cursors_;
  cursors_ = initial_cursors_;
  for (auto& list : steps_) list.clear();
  SimResult replay;
  for (std::size_t d = 0; d < depth; ++d) {
    const Level& level = levels_[d];
    const Child& c = level.children[level.index];
    if (c.left_out) continue;
    ++generation_;  // replayed cursors differ from the node's: no cached prefixes
    simulate(c.task, level.picks.data() + c.pick_first, static_cast<int>(c.pick_count), level,
             replay, true);
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      const auto& [u, cur] = level.cursors[c.cursor_first + i];
      cursors_[static_cast<std::size_t>(u)] = cur;
    }
  }
  cursors_ = keep;
  ++generation_;
  add_forced_recharges();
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
  ++stats_.leaves_evaluated;
  const double value = check::evaluate(problem_, plan, weights_, battery_).total;
  if (mine > value + 1e-6 * std::max(1.0, std::abs(value))) ++stats_.bound_violations;
  if (value >= best_ - tol) return;
  if (!check::validate(problem_, plan, battery_).empty()) {
    ++stats_.invalid_leaves;
    return;
  }
  best_ = value;
  best_plan_ = std::move(plan);
  have_plan_ = true;
  best_full_ = static_cast<int>(left_out_.size()) == forced_out_;
}

void Search::dfs(std::size_t depth) {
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
    leaf(depth);
    return;
  }
  Level& level = levels_[depth];
  level.clear();
  ++generation_;  // the prefix cache is valid for this node's cursors only
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const auto chain_begin = static_cast<std::uint32_t>(level.chains.size());
    enumerate_chains(static_cast<int>(t), level);
    enumerate_blocks(static_cast<int>(t), chain_begin,
                     static_cast<std::uint32_t>(level.chains.size()), level);
    // Partial-order reduction: blocks on disjoint UAVs commute; keep only ascending task order
    // (a left-out block shares no UAV).
    if (last_task_ > static_cast<int>(t)) continue;
    Child out;
    out.task = static_cast<int>(t);
    out.left_out = true;
    out.cost = weights_.unassigned * tasks_[t].task->priority;
    level.children.push_back(out);
  }
  const double end_at_node = end_;
  for (auto& c : level.children) {
    apply(c, level, level.saved);
    c.bound = bound();
    undo(c, level, level.saved);
    end_ = end_at_node;
  }
  std::stable_sort(level.children.begin(), level.children.end(),
                   [](const Child& a, const Child& b) { return a.bound < b.bound; });
  active_ = depth + 1;
  const int last_task_before = last_task_;
  const std::uint32_t last_mask_before = last_mask_;
  const std::size_t n = level.children.size();
  for (std::size_t i = 0; i < n; ++i) {
    level.index = i;
    const Child& c = level.children[i];
    if (abort_) {
      open_bound_ = std::min(open_bound_, c.bound);
      break;
    }
    const double threshold = cut_threshold();
    if (c.bound >= threshold) {
      stats_.pruned_bound += n - i;
      if (c.bound < best_ - 1e-9 * std::max(1.0, std::abs(best_)))
        gap_bound_ = std::min(gap_bound_, c.bound);
      if (left_out_.size() == static_cast<std::size_t>(forced_out_)) cover_pruned_ = true;
      break;
    }
    apply(c, level, level.saved);
    last_task_ = c.task;
    last_mask_ = c.mask;
    bool skip = false;
    if (exact_.transposition_table) {
      const auto [key, check] = state_key();
      const double ms = end_;
      auto it = table_.find(key);
      if (it == table_.end()) {
        if (table_.size() < kTableLimit) table_.emplace(key, Entry{check, cost_, ms});
      } else if (it->second.check != check) {
        it->second = {check, cost_, ms};  // a different state with the same index: replace
      } else if (it->second.cost <= cost_ + 1e-12 && it->second.ms <= ms + 1e-12) {
        skip = true;
        ++stats_.pruned_table;
      } else if (cost_ <= it->second.cost && ms <= it->second.ms) {
        it->second.cost = cost_;
        it->second.ms = ms;
      }
    }
    if (!skip) {
      dfs(depth + 1);
      active_ = depth + 1;
    }
    undo(c, level, level.saved);
    end_ = end_at_node;
    last_task_ = last_task_before;
    last_mask_ = last_mask_before;
    if (abort_) {
      open_bound_ = std::min(open_bound_, c.bound);
      break;
    }
  }
  level.index = n;
  active_ = depth;
}

PlanResult Search::run() {
  clock_start_ = options_.clock ? options_.clock() : 0.0;
  setup();
  end_ = t0_;

  // The trivial incumbent: every task left out (always valid; claims only true reasons).
  // Tasks no UAV can do are decided once, before the search.
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (!tasks_[t].forced_out) continue;
    decided_ |= std::uint64_t{1} << t;
    left_out_.push_back(static_cast<int>(t));
    cost_ += weights_.unassigned * tasks_[t].task->priority;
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
  levels_.resize(tasks_.size() + 1);
  prefix_.assign(uavs_.size() * (stations_.size() + 1) * (tools_.size() + 1), Prefix{});
  stats_.root_bound = bound();
  dfs(0);

  PlanResult result;
  if (!have_plan_) {
    // Only possible when a limit stopped the search before its first leaf: leave all out.
    model::Plan plan;
    plan.version = options_.plan_version;
    plan.start_time = t0_;
    for (auto& list : steps_) list.clear();
    add_forced_recharges();
    for (std::size_t u = 0; u < uavs_.size(); ++u) {
      if (!steps_[u].empty()) plan.uavs.push_back({uavs_[u].uav->id, steps_[u]});
    }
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
