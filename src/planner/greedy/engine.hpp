#pragma once
// Internal: the greedy engine behind GreedyPlanner and repair (not installed; the public entry
// points are greedy_planner.hpp and replanning.hpp). One shared evaluation core — index-form
// schedules, the arithmetic of one step from a cursor, re-timing of a suffix, the candidate cost
// terms — and one file per construction around it:
//
//   engine.cpp            setup from the problem, the queue, dispatch, commit, output
//   evaluation.cpp        the shared evaluation core (advance, cursors, stations, cost terms)
//   fleet_state.cpp       seeding from the fleet state; loading a previous plan (repair)
//   single_insertion.cpp  one UAV, one piece, at the best position of any schedule
//   crew_block.cpp        crew / relay blocks: members, approaches, strategies
//   relay_chain.cpp       relay cuts inside a block: who relieves whom, when
//   parallel_pieces.cpp   fragment work in pieces on one or several UAVs at once
//   fragment_rounds.cpp   crew fragment tasks in synchronised rounds
//   improvement.cpp       relocate local search
//   unassignable.cpp      the reason and detail of a task left out

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "../deadline.hpp"
#include "direct_memo.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/tolerance.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::planner::greedy {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// One planned step in index form. Derived fields are filled by Engine::advance.
struct Item {
  model::StepKind kind = model::StepKind::wait;
  int task = -1;
  int slot = 0;
  double offset = 0.0;
  double length = 0.0;
  int station = -1;       // recharge; landed wait (-1: airborne wait)
  int tool = -1;          // pick / drop
  bool anchored = false;  // execute with a fixed start (crew / relay blocks)
  double anchor = 0.0;
  double wait_end = 0.0;    // wait: leave no earlier than this
  bool last_piece = false;  // floating execute that completes its task
  bool pinned = false;      // may not be moved or preceded by insertions
  // Derived.
  model::Vec3 place = model::Vec3::Zero();
  double start = 0.0;
  double end = 0.0;
  double charge_start = 0.0;  // on starting it (after the flight there)
  double charge_end = 0.0;
  double dist_cum = 0.0;      // metres flown up to the end of this item
  double max_exec_end = 0.0;  // latest execute end up to this item
  int tool_after = -1;
  bool landed_after = false;
  int near_station = -1;  // station nearest to `place`
  double home = 0.0;      // distance from `place` to that station (0 for station items)
  // A delay of the previous item's end reaches this item's end unchanged (it started as early
  // as the flight allowed, no anchor, no slack of its own, not a recharge whose length depends
  // on the charge); and what each second of delay here costs in weighted completion.
  bool passes_delay = false;
  double delay_weight = 0.0;
  double margin = kInf;  // charge above what its own feasibility check needs (recharge: on
                         // arrival; others: at its end, to reach a station above reserve)
  // How much later than its earliest start this item starts or ends (a wait) — what it absorbs
  // of a delay; for an anchored execute, how much later its earliest start may still be.
  double slack = 0.0;
  bool hovers = false;  // airborne time before or in it, whose energy a delay would change
};

/// Where a UAV is between items.
struct Cursor {
  model::Vec3 pos = model::Vec3::Zero();
  double time = 0.0;
  double charge = 0.0;
  int tool = -1;
  bool landed = false;
  bool emergency = false;
  double dist = 0.0;
  double max_exec_end = 0.0;
  int near_station = -1;  // station nearest to `pos`
};

/// A UAV's items, read-only except through edit(): every change goes through it, and it
/// moves version() on to a number never used before, so what is derived from a schedule
/// (InsertionBounds) is reused exactly as long as the schedule is unchanged. Tentative
/// constructions append and are rolled back: restore() then gives the schedule back the version
/// it had, so what was derived from it stays valid.
class Schedule {
 public:
  using const_iterator = std::vector<Item>::const_iterator;
  const std::vector<Item>& view() const { return items_; }
  operator const std::vector<Item>&() const { return items_; }  // NOLINT: read access
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const Item& operator[](std::size_t i) const { return items_[i]; }
  const Item& front() const { return items_.front(); }
  const Item& back() const { return items_.back(); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  /// The items to change: the one way to change them (the version moves on).
  std::vector<Item>& edit() { return edit_from(0); }
  /// The items to change from index `from` on: those before it stay as they are (appending,
  /// truncating to `from` or more, changing the items from `from`).
  std::vector<Item>& edit_from(std::size_t from) {
    version_ = ++last_version_;
    while (!edits_.empty() && edits_.back().from >= from) edits_.pop_back();
    edits_.push_back({version_, from});
    return items_;
  }
  std::uint64_t version() const { return version_; }
  /// Whether no edit since version `since` reached below index `size`.
  bool prefix_unchanged(std::uint64_t since, std::size_t size) const {
    // edits_ is ordered by version with `from` rising: the first edit after `since` left holds
    // the lowest index any edit after it reached.
    for (auto it = edits_.rbegin(); it != edits_.rend() && it->version > since; ++it)
      if (it->from < size) return false;
    return true;
  }
  /// Back to version `v`: only when the items are again exactly what they were then (truncated
  /// to that size with prefix_unchanged, or reassigned a saved copy).
  void restore(std::uint64_t v) { version_ = v; }

 private:
  struct Edit {
    std::uint64_t version;
    std::size_t from;
  };
  std::vector<Item> items_;
  std::vector<Edit> edits_;  // see prefix_unchanged
  std::uint64_t version_ = 0;
  std::uint64_t last_version_ = 0;
};

/// What single insertions at one position of a UAV's schedule are bounded with (one record per
/// position, so that a scan over the positions reads them side by side).
struct PositionBound {
  /// The completion weight of the items a delay there surely reaches, for any insertion
  /// variant and for one without a recharge. A delay times it bounds the cost of the later
  /// work from below.
  double delay_weight_any = 0.0;
  double delay_weight_plain = 0.0;
  /// The least margin of the items whose charge drops by exactly what an insertion there
  /// costs (up to and with the next recharge).
  double energy_margin = kInf;
  /// The most its earliest start may be delayed before a later anchored execute is missed,
  /// for an insertion without a recharge (plain) and for any.
  double delay_tolerance_plain = kInf;
  double delay_tolerance_any = kInf;
  /// How much the cost of the items from there on may drop with an insertion there (any /
  /// without a recharge). Only a recharge can end earlier than before (a higher arrival
  /// charge: after an insertion holding a recharge, or after less hovering), by at most its
  /// length, and every later item by at most the sum of such shortenings; so the drop is at
  /// most the sum over those recharges of length x the steepest completion slope of the items
  /// after it (`slope_sum`). The partial-cost bounds subtract it.
  /// An insertion holding a recharge (or a moved wait) may also shorten the first recharge
  /// ahead: by what the higher arrival charge saves (first_recharge_shortening), at most its
  /// length (gain_any_max: the most of that length bound from a position on, for the break).
  double gain_any_max = 0.0;
  double gain_plain = 0.0;
  double slope_sum = 0.0;  // sum of the completion slopes of the items from there
  /// The slack of the items from there up to the next recharge: the most of a delay they
  /// absorb before it reaches that recharge.
  double slack_to_recharge = 0.0;
  /// The length of a recharge from the charge before the item there (what a variant holding
  /// a recharge there spends at least on it).
  double recharge_before = 0.0;
  /// For a recharge: its length from the charge it starts with (the battery model's, as
  /// first_recharge_shortening compares it with a higher charge).
  double recharge_length = 0.0;
  std::size_t next_recharge = 0;  // the first recharge from there (or n)
  /// Every step from there up to and with the next recharge passes a delay on (so that
  /// recharge starts at least as much later).
  bool reaches_recharge = false;
  /// An airborne wait there or later (it moves with an insertion right before it, which
  /// changes the next flight: a later position may gain more, so no break there).
  bool wait_ahead = false;
  bool clean_recharge = false;  // a recharge with no hovering since the last
  /// The item there hovers in place (Engine::hovers_in_place), kept here so that a scan need
  /// not read the item's first cache line for it.
  bool in_place = false;
};

/// Per position of one UAV's schedule (n + 1 of them, the last for the end): what single
/// insertions there are bounded with (Engine::delay_weights fills them from its `first` on;
/// valid while the schedule's version is `version`).
struct InsertionBounds {
  std::uint64_t version = 0;
  bool valid = false;
  std::vector<PositionBound> at;
  /// Per position: the least work whose delay alone surely misses an anchored execute ahead
  /// (Engine::misses_anchor without its rounding slack; +inf: none), and when the UAV is free
  /// there. A scan reads them first, side by side, and asks misses_anchor only past it.
  struct AnchorTest {
    double least_work = kInf;
    double time = 0.0;
  };
  std::vector<AnchorTest> anchor;
  /// Per position: the direct flight it replaces (from the place before to the item there),
  /// as eval_single_at measures it.
  std::vector<double> old_leg;
  /// A run of up to kRunLength positions [begin, end) before the same next recharge, none
  /// before an airborne wait: the extremes of their bounds and a box around their places, so
  /// that a scan may rule out the whole run by eval_single_at's tests without visiting a
  /// position (Engine::run_loses; insertion_runs.cpp). Built only when the battery model bounds
  /// how fast a recharge shortens (BatteryModel::recharge_seconds_per_charge).
  struct Run {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::size_t next_recharge = 0;
    double first_time = 0.0;  // when the UAV is free at `begin` (the earliest)
    double last_time = 0.0;   // and at end - 1 (the latest)
    // The least of: the recharge before each position, the completion weights a delay there
    // reaches (plain, any), that recharge less the next recharge's shortening when the UAV
    // arrives there with the charge a full battery at the position leaves, and that less the
    // slack up to the next recharge.
    double least_recharge = kInf;
    double least_weight_plain = kInf;
    double least_weight_any = kInf;
    double least_recharge_unshortened = kInf;
    double least_recharge_past_slack = kInf;
    // The most of: the recharge before, the rest's gain without a recharge, the energy
    // margin, the tolerances.
    double most_recharge = 0.0;
    double most_gain_plain = 0.0;
    double most_energy_margin = -kInf;
    double most_tolerance_plain = -kInf;
    double most_tolerance_any = -kInf;
    bool every_reaches_recharge = true;  // (PositionBound::reaches_recharge)
    // The next recharge, when it is clean: its length, and past it the completion slopes, the
    // plain delay weight and tolerance (PositionBound's at next_recharge + 1).
    bool clean_recharge = false;
    double recharge_span = 0.0;
    double slope_after = 0.0;
    double weight_after = 0.0;
    double tolerance_after = kInf;
    model::Vec3 low = model::Vec3::Zero();  // the box of the places the UAV leaves from
    model::Vec3 high = model::Vec3::Zero();
    model::Vec3 leg_low = model::Vec3::Zero();  // and of those and the items' places
    model::Vec3 leg_high = model::Vec3::Zero();
    double longest_leg = 0.0;  // the longest flight an insertion there replaces (old_leg)
  };
  static constexpr std::size_t kRunLength = 4;
  std::vector<Run> runs;  // (built at the kScansBeforeRuns-th scan: Engine::eval_single)
  static constexpr int kScansBeforeRuns = 4;
  int scans = 0;  // scans of the schedule with these bounds
};

/// One UAV's schedule.
struct UavSched {
  const model::Uav* uav = nullptr;
  const model::UavState* state = nullptr;  // its entry in the fleet state (nullptr: none)
  std::vector<char> has_capability;        // per capability the tasks name (Engine's index)
  /// The J1 table's entry for the UAV's type, per task kind (inspect, monitor, deliver; looked
  /// up once: the table is keyed by strings).
  std::array<double, 3> type_cost{};
  Cursor initial;
  bool usable = true;
  double current_priority = 0.0;  // priority of a floating in-progress continuation (J3)
  Schedule items;
  InsertionBounds bounds;          // single-insertion bounds of `items` (a cache: see Schedule)
  InsertionBounds earlier_bounds;  // the ones before (a relocation tried and undone: its items)
};

/// The greedy engine: one planning run over one problem.
class Engine {
 public:
  Engine(const model::Problem& problem, const PlannerOptions& options);

  /// Emergency recharges and continuation of work in progress.
  void seed_state();
  /// Plan the open tasks not yet covered, in queue order. Once `deadline` has passed (checked
  /// before each task), every task left is listed unassignable with reason time_limit.
  void plan_queue();
  /// Relocate local search within the options' budget and `deadline`; never increases the
  /// estimated cost.
  void improve();
  /// Whether `deadline` stopped construction before every task was tried.
  bool stopped_for_time() const { return stopped_for_time_; }
  /// Repair: load `previous` (steps ending after now), dropping every piece of `drop` tasks,
  /// and of a task whose step the re-timed schedule no longer fits (up to kMostUnfitTasks of
  /// them; not one a UAV reports working on). False when the kept steps no longer fit the new
  /// state.
  bool load(const model::Plan& previous, const std::set<std::string>& drop);
  /// Tasks that could not be placed since construction.
  int failures() const { return failures_; }
  /// The open tasks (indices) in queue order: priority, arrival, declaration.
  const std::vector<int>& queue() const { return queue_; }
  /// Replace the queue order (call before seed_state). `order` must be a permutation of queue().
  void set_queue(std::vector<int> order) { queue_ = std::move(order); }
  /// Whether an open task has been placed (covered) so far.
  bool covered(int task) const { return tasks_[static_cast<std::size_t>(task)].covered; }
  /// Whether a task needs a block (crew of several, or relay).
  bool block_task(int task) const {
    const auto& t = *tasks_[static_cast<std::size_t>(task)].task;
    return t.crew_size > 1 || t.split == model::SplitPolicy::relay;
  }
  /// The plan with string ids, unassignable list included.
  model::Plan build_plan() const;

  std::uint64_t nodes = 0;
  std::uint64_t moves = 0;
  /// Single-insertion positions ruled out a run at a time (run_loses), never visited.
  std::uint64_t positions_skipped = 0;
  std::set<std::string> banned;  // tasks forced unassignable (validator safety net)
  /// Treats these (task id, UAV id) pairs as incapable: the small-problem passes that take a
  /// task away from a UAV the first plan gave it to (GreedyPlanner; docs/planner.md). Ids the
  /// problem does not hold are ignored.
  void exclude(const std::set<std::pair<std::string, std::string>>& pairs);
  /// Fragment work begins with the charge a UAV has: the "recharged first" ways to begin a
  /// piece or a round are not tried where the "as it is" way exists. A small-problem pass
  /// (GreedyPlanner): the construction picks per task, and the charge a recharge-first piece
  /// leaves unused can cost a recharge later that no single insertion sees.
  bool leftover_first = false;
  Deadline deadline;  // the whole run's time limit; default: none
  /// Single-insertion pruning (cost and delay bounds, charge margins, early suffix aborts, the
  /// stop once re-timing is back in the old state), the relief search's arrival and work
  /// bounds and the crew blocks' lower bound (block_loses). A test hook: false costs every
  /// position, variant, relief and block in full, which must give the same plan byte for byte,
  /// only slower.
  bool prune_insertions = true;
  /// Crew-block approaches and arrivals remembered within one task's proposals
  /// (approach_cache_, arrival_cache_). A test hook: false computes each afresh, which must
  /// give the same plan byte for byte.
  bool cache_approaches = true;
  /// A crew block of the same members and start as one built before in the same search
  /// (strategies and delays) is not built again (built_blocks_), and each strategy's members
  /// are ranked once per search (chosen_members). A test hook: false builds and ranks each
  /// time, which must give the same plan byte for byte (with more nodes).
  bool remember_blocks = true;

 private:
  struct TaskInfo {
    const model::Task* task = nullptr;
    double done = 0.0;
    int tool = -1;        // index of the required tool, -1 none
    int capability = -1;  // index into capability_names_
    bool open = false;
    bool covered = false;
    std::vector<double> home_dist;  // per slot: distance to the nearest station
    std::vector<int> home_station;  // per slot: that station
    double slope = 0.0;  // steepest completion cost per second (with a soft deadline passed)
    std::vector<int> excluded_uavs;  // sorted: UAVs exclude() made incapable of it
  };
  struct Unplaced {
    int task;
    model::UnassignableReason reason;
    std::string detail;
  };
  /// A single-UAV insertion: `items` go before position `pos` of UAV `uav`.
  struct Candidate {
    int uav = -1;
    std::size_t pos = 0;
    std::vector<Item> items;
    double cost = kInf;
    double busy = 0.0;  // how much later the UAV's schedule ends
  };
  /// Schedule lengths, versions and makespan before a tentative construction (append-only
  /// ones; see rollback).
  struct Snapshot {
    std::vector<std::size_t> sizes;
    std::vector<std::uint64_t> versions;
    double makespan = 0.0;
  };
  /// One way to place a task, costed and not yet applied: a single-UAV insertion, or items
  /// appended to some UAVs' schedules (blocks, relay chains, rounds, pieces).
  struct Proposal {
    double cost = kInf;  // estimated objective increase with the weights in use
    double busy = 0.0;   // Σ how much later each touched schedule ends (tie-break: less)
    Candidate single;    // used when single.uav >= 0
    std::vector<std::pair<int, std::vector<Item>>> tails;  // UAV, items appended
    bool valid() const { return cost < kInf; }
  };

  // ---- engine.cpp: setup, dispatch, commit --------------------------------------------------
  int tool_index(const std::string& tool);
  void index_world();
  void index_tasks();
  void build_queue();
  void index_uavs();
  void plan_task(int task);
  /// Every construction that applies to `task`, costed; the cheapest (then least busy).
  Proposal propose(int task);
  /// Soft crew sizes worth costing, from `most` down (all of them for small crews).
  std::vector<int> crew_sizes(const model::Task& task) const;
  static bool better(const Proposal& a, const Proposal& b);
  Snapshot snapshot() const;
  void rollback(const Snapshot& s);
  /// The items appended since `s` as a proposal of `cost` (the schedules are left as they are).
  Proposal capture(const Snapshot& s, double cost) const;
  /// Keeps the items appended since `s` for `task` in `best` when they beat it (copied only
  /// then); J3 of holders the tentative schedules do not continue is added to `cost`.
  void keep_if_better(const Snapshot& s, int task, double cost, Proposal& best) const;
  void apply(const Proposal& p, int task);
  void commit(const Candidate& c);
  /// Shortfall cost of a soft crew filled with `slots` members.
  double shortfall_cost(const TaskInfo& info, int slots) const;
  /// Whether UAV `u` holds `task` (slot `slot`) as work in progress and has nothing planned yet.
  bool holds(const UavSched& u, const TaskInfo& info, int slot) const;
  /// J3 of `p`: work in progress on `task` that p does not continue as the holder's first step.
  double interruption_cost(const Proposal& p, int task) const;

  // ---- evaluation.cpp: the shared evaluation core -------------------------------------------
  /// Arithmetic of one item from a cursor (the timeline's rules, through the battery model);
  /// false when the item cannot be done from there (late, tool, charge).
  bool advance(const UavSched& u, Cursor& c, Item& it) const;
  /// advance() for an item whose place, nearest station and `home` are already derived (the
  /// same item re-timed later in its schedule): the time and battery arithmetic only.
  bool advance_located(const UavSched& u, Cursor& c, Item& it) const;
  /// When an item started at `start` with `charge_start` ends, and with what charge.
  struct ItemEnd {
    double time = 0.0;
    double charge = 0.0;
  };
  ItemEnd item_end(const model::Uav& v, const Item& it, double start, double charge_start) const;
  /// advance_located's bookkeeping once item `it` is timed (`d`: the flight to it, `earliest`:
  /// when it could start, `hover`: the leg's hovering): its slack, delay weight, hover and
  /// cumulative fields, and the cursor moved past it.
  void pass_item(Cursor& c, Item& it, double d, double earliest, double hover) const;
  /// Place, nearest-station distance and nearest station of an item done from `c`.
  bool locate(const Cursor& c, Item& it, double& home) const;
  /// Start of an item reached `earliest`; false when it breaks an anchor or a tool rule.
  bool item_start(const Cursor& c, const Item& it, double earliest, double& start) const;
  /// Where `u` is before item `pos` (inline: asked at every position of every insertion scan).
  Cursor cursor_before(const UavSched& u, std::size_t pos) const {
    if (pos == 0) return u.initial;
    const Item& it = u.items[pos - 1];
    Cursor c;
    c.pos = it.place;
    c.time = it.end;
    c.charge = it.charge_end;
    c.tool = it.tool_after;
    c.landed = it.landed_after;
    c.emergency = false;
    c.dist = it.dist_cum;
    c.max_exec_end = it.max_exec_end;
    c.near_station = it.near_station;
    return c;
  }
  Cursor end_cursor(const UavSched& u) const { return cursor_before(u, u.items.size()); }
  bool resimulate(UavSched& u, std::size_t from);
  /// resimulate's loop: the index of the first item from `from` that does not fit (the items
  /// before it re-timed), or the item count when all fit.
  std::size_t first_unfit(UavSched& u, std::size_t from);
  void refresh_makespan();
  double home_energy(const UavSched& u, double dist) const;
  double nearest_station_dist(const model::Vec3& p, int* station = nullptr) const;
  int best_station(const model::Vec3& a, const model::Vec3& b) const;
  /// The better of the stations nearest to `c` and to the target for a recharge on the way.
  int detour_station(const Cursor& c, int target_station, const model::Vec3& target) const;
  bool capable(const UavSched& u, const TaskInfo& t) const;
  /// check::fragment_type_cost of a fragment `length` long of `task` done by `u`.
  static double type_cost_of(const UavSched& u, const model::Task& task, double length) {
    return check::fragment_type_cost(u.type_cost[static_cast<std::size_t>(task.kind)], task,
                                     length);
  }
  /// The indices of the UAVs capable of task `t`, ascending: the relief searches ask at every
  /// cut. Worked out again for another task (and by propose(), for each new proposal).
  const std::vector<int>& capable_uavs(int t);
  bool tool_prefix(const UavSched& u, int carried, int needed, std::vector<Item>& out) const;
  /// The completion terms of `t` ending at `end` (inline, as cursor_before).
  double completion_cost(const TaskInfo& t, double end) const {
    const auto& task = *t.task;
    double cost =
        weights_.weighted_completion * task.priority * std::max(0.0, end - task.arrival_time);
    if (task.deadline)
      cost += weights_.deadline_excess * task.priority * std::max(0.0, end - *task.deadline);
    return cost;
  }
  /// Longest work a UAV starting a piece at `charge_start` can do at slot `slot` of `t`.
  double piece_capacity(const UavSched& u, const TaskInfo& t, int slot, double charge_start) const;
  /// An execute item of `task` at `slot` (length 0: to be set).
  Item execute_item(int task, int slot, double offset) const;

  // ---- fleet_state.cpp: seeding and loading -------------------------------------------------
  bool seed_emergency(UavSched& u);
  void seed_continuation(UavSched& u);
  void seed_held_work();
  /// What loading one step of a previous plan gave: an item, nothing (done, dropped, no work
  /// left), or a plan that cannot be loaded (unknown station or tool).
  enum class Loaded { kept, skipped, broken };
  Loaded load_step(const model::Step& step, const std::unordered_map<std::string, int>& task_index,
                   const std::set<std::string>& drop, Item& it);
  /// Pieces of fragment tasks in progress at another offset than the work done so far: the
  /// fleet state cannot tell how far they got, so such a plan is not loaded (full replan).
  bool parallel_work_in_progress(const model::Plan& previous) const;
  /// One load of `previous` less `drop`; when a task's step no longer fits, `unfit` names that
  /// task.
  bool load_kept(const model::Plan& previous,
                 const std::unordered_map<std::string, int>& task_index,
                 const std::set<std::string>& drop, std::string& unfit);
  /// Whether a usable UAV reports working on `task` now (its state's current task).
  bool in_progress(const std::string& task) const;
  /// Tasks that no longer fit which a repair drops and inserts again before it gives up.
  static constexpr int kMostUnfitTasks = 8;

  // ---- single_insertion.cpp -----------------------------------------------------------------
  /// The least-cost insertion of the whole remaining work as one piece (soft crews: one slot).
  Proposal propose_single(int task);
  void eval_single(int task, int uav, Candidate& best, bool allow_middle);
  /// An airborne wait: it hovers wherever the UAV is when it starts.
  static bool hovers_in_place(const Item& it) {
    return it.kind == model::StepKind::wait && it.station < 0;
  }
  /// Fills the delay weights, tolerances and energy margins of `u.bounds` from `first` on
  /// (unless they are still those of `u`'s schedule as it is).
  void delay_weights(UavSched& u, std::size_t first);
  /// delay_weights' last part: each position's InsertionBounds::AnchorTest and old leg, from
  /// its bounds (filled from `first` on).
  void anchor_tests(UavSched& u, std::size_t first);
  /// Distances of an insertion at a position: in (to the task), out (task to the next item),
  /// old (the direct flight it replaces).
  struct Legs {
    double in = 0.0;
    double out = 0.0;
    double old = 0.0;
  };
  /// Whether the delay bounds hold at position `p`: not at the end, nor before an airborne
  /// wait (it hovers where the UAV will be, so it moves with the insertion: the flights after
  /// it change).
  /// (Read from the bounds: asked only in a scan, where they are those of the schedule.)
  static bool bounded_at(const UavSched& u, std::size_t p) {
    return p < u.items.size() && !u.bounds.at[p].in_place;
  }
  /// Builds u.bounds.runs from the position bounds (see InsertionBounds::Run).
  void position_runs(UavSched& u, std::size_t first);
  /// Adds position `j` (the UAV there as `before`) to run `r` of u.bounds.runs, or ends `r`
  /// there (pushed onto u.bounds.runs) and starts the next (see InsertionBounds::Run).
  void extend_run(UavSched& u, std::size_t j, const Cursor& before, InsertionBounds::Run& r);
  /// What run_loses asks of one task on one UAV, worked out once per scan.
  struct RunScan {
    const TaskInfo* info = nullptr;
    double work = 0.0;                 // seconds
    double work_energy = 0.0;          // the battery model's energy for them
    double seconds_per_charge = kInf;  // BatteryModel::recharge_seconds_per_charge
    double type_cost = 0.0;            // weighted
  };
  /// Whether every variant at every position of run `r` surely loses to `bar`: the tests of
  /// plain_bound and recharged_loses with the extremes of the run's bounds, first with every
  /// distance taken as 0, then with the least the run's box allows (the flight whose energy
  /// may shorten the next recharge taken as the farthest the box allows).
  bool run_loses(const UavSched& u, const RunScan& scan, const InsertionBounds::Run& r,
                 double bar) const;
  /// run_loses' tests with the detour and the flight into the insertion at least `detour` and
  /// `flight_in` metres, and the next recharge shortened by up to `credit` seconds more (the
  /// flight's share: worked out into it when first needed, negative until then).
  bool run_loses_by(const UavSched& u, const RunScan& scan, const InsertionBounds::Run& r,
                    double bar, double& credit, double detour, double flight_in) const;
  /// Whether every variant at position `p` (the UAV there at `time`) surely misses an
  /// anchored execute ahead, from the delay of `work` alone (no distance is needed). Only
  /// where bounded_at holds (a finite InsertionBounds::AnchorTest::least_work).
  bool misses_anchor(const UavSched& u, std::size_t p, double time, double work) const;
  /// The delay and energy bounds at position `p` (cursor `c`) on top of the cost bound `lb`:
  /// false when no variant can fit the time; `plain_loses` when the plain one (no recharge)
  /// cannot fit or beat `bar`.
  bool plain_bound(const UavSched& u, const TaskInfo& info, const Cursor& c, std::size_t p,
                   double lb, const Legs& legs, double bar, bool& plain_loses) const;
  /// Whether no variant holding a recharge at position `p` can fit or beat `bar`: the
  /// recharge's time delays the task and the items after it, up to and past the next recharge
  /// (by what that one's shortening does not make up for).
  /// `shortening`: recharged_shortening's memo for this position.
  bool recharged_loses(const UavSched& u, const TaskInfo& info, const Cursor& c, std::size_t p,
                       double lb, const Legs& legs, double bar, double& shortening) const;
  /// recharged_loses' two cost tests with the rest's gain and the residual past the next
  /// recharge bounded without the battery model (a sufficient condition for either): whether
  /// the cost bound `bound` (the delay `late` reaching that recharge) surely loses to `bar`.
  /// Only where bounded_at holds.
  bool cost_surely_loses(const UavSched& u, std::size_t p, double bound, double late,
                         double bar) const;
  /// Whether a delay of `delay` at position `p` from a variant holding a recharge surely
  /// misses an anchored execute past the next recharge of the schedule (`slack`: rounding).
  /// `shortening`: recharged_shortening's memo.
  bool past_recharge_missed(const UavSched& u, const Cursor& c, std::size_t p, const Legs& legs,
                            double work, double delay, double slack, double& shortening) const;
  /// How much sooner the schedule's next recharge from `p` may end after a variant holding a
  /// recharge (first_recharge_shortening with what such a variant may leave above the charge
  /// at `c`, with a first flight `d_in` long and `work` seconds of work after its recharge);
  /// worked out once into `memo` (negative: not yet).
  double recharged_shortening(const UavSched& u, const Cursor& c, std::size_t p, double d_in,
                              double work, double& memo) const;
  /// After building a variant (ending at cursor `w`): whether its exact extra energy and delay
  /// still fit the margins and tolerances of position `p`.
  bool variant_fits(const UavSched& u, const Cursor& c, const Cursor& w, std::size_t p, int option,
                    const Legs& legs) const;
  /// The steepest completion cost per second of item `x` (0: not a completed task's end).
  double completion_slope(const Item& x) const {
    if (x.kind != model::StepKind::execute || !x.last_piece || x.anchored) return 0.0;
    return tasks_[static_cast<std::size_t>(x.task)].slope;
  }
  /// How much the cost of `u`'s items from `p` on may drop with an insertion at `p` (any
  /// variant, or one without a recharge; `d_in`: the flight into the insertion from cursor `c`,
  /// `work`: the task's). `late`: how much later the first recharge ahead surely starts;
  /// `shortening`: recharged_shortening's memo for this position.
  double rest_gain(const UavSched& u, const Cursor& c, std::size_t p, bool any, double d_in,
                   double work, double late, double& shortening) const;
  /// How much the cost of the items after the first recharge from `j` on may drop when that
  /// recharge ends `sooner` seconds earlier (nothing when it does not).
  double first_recharge_gain(const UavSched& u, std::size_t j, double sooner) const;
  /// How much sooner (seconds) that recharge may end when it is clean and the UAV arrives there
  /// with up to `delta` more charge than before, at most its length.
  double first_recharge_shortening(const UavSched& u, std::size_t j, double delta) const;
  /// Whether the lower bound `bound`, less what the rest may gain, reaches `bar`.
  static bool loses(double bound, double gain, double bar) {
    if (gain == 0.0) return bound >= bar;
    return bound - gain - 1e-9 * std::max(1.0, std::abs(bar)) >= bar;
  }
  /// Evaluates the insertion variants at position `p` of `u`'s schedule into `best`; false when
  /// the position's lower bound already loses (later positions only cost more).
  /// `flight_in`: in, the flight from the place before `p` to the task if known (else < 0);
  /// out, the flight from the task to item p when measured (the next position's flight in).
  bool eval_single_at(int task, int ui, std::size_t p, double type_cost, Candidate& best,
                      double& flight_in);
  /// What eval_single_at's bounds leave of a position for cost_single_variants.
  struct PositionOpen {
    double fixed_cost = 0.0;   // type and interruption cost
    double travel_cost = 0.0;  // of the direct detour
    Legs legs;
    double bound = 0.0;  // the cost bound with the direct flight in (recharged_loses' lb)
    bool plain_loses = false;
    bool recharged_known = false;  // whether recharged_loses was asked already
    double shortening = -1.0;      // recharged_shortening's memo
  };
  /// Builds and costs the variants of a single insertion at position `p` (cursor `c`) that
  /// `open` leaves, into `best`.
  void cost_single_variants(int task, int ui, std::size_t p, const Cursor& c, PositionOpen& open,
                            Candidate& best);
  /// Builds the items of insertion variant `option` from cursor `c`; false: not applicable;
  /// `stop` is set when no further variant can apply.
  bool single_variant(const UavSched& u, const TaskInfo& info, const Cursor& c, int option,
                      const Item& ex, std::vector<Item>& ins, bool& stop) const;
  /// Estimated cost of inserting `ins` (ending at cursor `w`) before item `p`; inf when a later
  /// item no longer fits or the partial cost (with the delay bound of delay_weights) already
  /// reaches `bar`; `recharged`: the insertion holds a recharge. `end` gets the new end of the
  /// schedule.
  double suffix_cost(const UavSched& u, std::size_t p, Cursor w, double cost, double floor,
                     double bar, bool recharged, double& end) const;

  // ---- crew_block.cpp -----------------------------------------------------------------------
  /// earliest_arrival's answer: arrival time and distance flown.
  struct Arrival {
    double time = kInf;
    double dist = 0.0;
  };
  struct Approach {
    std::vector<Item> items;  // prefix + the anchored execute (length to be set)
    double charge_start = -kInf;
    double distance = 0.0;
    /// Back to none found, keeping the items' buffer.
    void reset() {
      items.clear();
      charge_start = -kInf;
      distance = 0.0;
    }
  };
  /// How relay members are cut: at their battery limit only (delta 0), or on a rotation that
  /// staggers the cuts `delta` seconds apart (first stints delta, 2·delta, ... per slot, later
  /// stints slots·delta) so that relieved members are back before they are needed again.
  struct CutPolicy {
    double delta = 0.0;
    /// Fitted first cuts: the first at `phase` (BlockBuild), the next `spacing` or more apart,
    /// with `phase` the latest that lets each first member work its whole first stint (at most
    /// delta). A spare that arrives or rests before the block can then take the first turn.
    bool fitted = false;
    /// Fitted: the least time from one cut to the next that its relief makes, i.e. the time
    /// a relieved member is away over the number of spares (it is back s cuts later).
    double spacing = 0.0;
  };
  /// State of one tentative block build (members per slot, cut times, work reached).
  struct BlockBuild {
    int task = -1;
    int slots = 0;
    bool continuation = false;
    bool relay = false;
    CutPolicy policy;
    std::vector<int> member;
    std::vector<double> cut;
    std::vector<double> reached;
    std::vector<double> forced;  // latest cut the current member's charge allows
    double phase = 0.0;          // the first cut after the start (a fitted rotation)
    double start = 0.0;
    double extra_dist = 0.0;
    double type_cost = 0.0;
    double lateness = kInf;  // how much later the block must start for a relay to make it
    bool repeated = false;   // the members and start of a block built before (built_blocks_)
    /// choose_members' answer per strategy, kept for the whole search (chosen_members).
    struct Chosen {
      bool known = false;
      bool ok = false;
      std::vector<int> member;
      double latest_arrival = 0.0;
    };
    std::array<Chosen, 4> chosen;
  };
  /// The cheapest block of `slots` members (strategies, delays, cut policies).
  Proposal propose_block(int task, int slots, bool continuation);
  /// Tries the strategies and delays with `policy`; keeps the cheapest in `best`. True when one
  /// succeeded at the task's earliest start (no delay). `all_free`: one try per strategy,
  /// started once every capable UAV has finished its schedule (propose_block's last resort).
  bool try_block_strategies(BlockBuild& b, const Snapshot& snap, Proposal& best,
                            bool all_free = false);
  double build_block(BlockBuild& b, int strategy, double delay, double saved_makespan);
  /// build_block once the members and the start are chosen.
  double build_chosen_block(BlockBuild& b, double saved_makespan);
  /// A block built in the current try_block_strategies: what it cost, how late its relief was.
  struct BuiltBlock {
    std::vector<int> member;
    double start;
    double cost;
    double lateness;
  };
  std::vector<BuiltBlock> built_blocks_;
  /// When every UAV capable of task `t` has finished its schedule (and not before now).
  double capable_free_time(int t);
  /// True when a block started `delay` late cannot beat `best` nor the best proposal of the
  /// task so far (proposal_bar_): a lower bound on build_block's cost plus the interruptions.
  bool block_loses(const BlockBuild& b, double delay, double saved_makespan,
                   const Proposal& best) const;
  /// The start a block asks for when started `delay` late (a continuation starts now); its
  /// members' arrivals may make it later.
  double block_start(const BlockBuild& b, double delay) const;
  bool choose_continuing_members(BlockBuild& b);
  bool choose_members(BlockBuild& b, int strategy);
  /// choose_members, asked once per strategy and search (remember_blocks).
  bool chosen_members(BlockBuild& b, int strategy);
  bool place_first_pieces(BlockBuild& b);
  /// Appends an anchored piece for `ui` at slot k from `at` of at most `stint` seconds (0: no
  /// limit but the battery); false when it cannot work at all.
  bool place_piece(BlockBuild& b, int ui, int k, double at, double offset, const Approach* app,
                   double stint = 0.0);
  /// When `u` can be at `slot` of the task at the earliest after its schedule (a recharge and
  /// the tool first as asked or needed), and the distance flown (`dist`); inf when it cannot.
  /// Reused from arrival_cache_ like best_approach's answers.
  double earliest_arrival(const UavSched& u, const TaskInfo& t, int slot, bool recharge_first,
                          double* dist) const;
  Arrival compute_arrival(const UavSched& u, const TaskInfo& t, int slot,
                          bool recharge_first) const;
  /// The approach to slot `slot` of `task` anchored at `start` that leaves the most charge
  /// (then the least distance), appended after `u`'s schedule; empty when none fits. Reused
  /// from approach_cache_ when asked again for the same UAV, end cursor and arguments. The
  /// reference is valid until the next call (the memo may reuse its way).
  const Approach& best_approach(const UavSched& u, int task, int slot, double start,
                                double offset) const;
  /// best_approach without the cache, into `best` (its buffers reused): a function of `u`'s
  /// UAV and end cursor and the arguments.
  void compute_approach(const UavSched& u, int task, int slot, double start, double offset,
                        Approach& best) const;
  /// best_approach's last touch: a UAV idle on the ground gets an explicit landed wait.
  void add_landed_wait(const UavSched& u, const Cursor& c0, const model::Vec3& place, double start,
                       Approach& best) const;

  // ---- relay_chain.cpp ----------------------------------------------------------------------
  /// Relays, in time order of the cuts; false when a cut finds no relief.
  bool run_relays(BlockBuild& b);
  /// The capable UAV (not `leaving`) that can be at slot k by `at` and work longest there.
  int best_relief(const BlockBuild& b, int k, double at, double offset, int leaving, Approach& app);
  /// The most charge an approach from `c0` (the UAV's end) can start slot work with at `at`,
  /// `direct` away: a bound for the relief search.
  double approach_charge_bound(const UavSched& u, const TaskInfo& info, const Cursor& c0,
                               double direct, double at) const;
  /// The relieved member flies to recharge at the station nearest its viewpoint.
  void send_to_recharge(BlockBuild& b, int leaving, int k);
  /// A planned cut found no relief: keep the member on until the earliest relief can be there
  /// (within its battery). False when no relief comes in time.
  bool postpone_cut(BlockBuild& b, int k, int leaving);
  /// The first-stint length of slot k under the policy (its rank among the members' limits).
  double first_stint(const BlockBuild& b, int k, const std::vector<double>& limits) const;
  /// A fitted rotation's phase (the first cut after the start) for the first members' limits;
  /// false when not even the shortest stint fits.
  bool fit_phase(BlockBuild& b, const std::vector<double>& limits) const;
  /// Rotation cut spacings worth trying for a relay of `slots` members, largest first; `away`
  /// is rotation_away(task).
  std::vector<double> rotation_deltas(int task, int slots, double away) const;
  /// The longest time a capable UAV of task `t` needs to fly from it to recharge and back.
  double rotation_away(int t) const;

  // ---- parallel_pieces.cpp: fragment work in pieces, several crews at once ------------------
  /// One possible piece (or round) of a crew: earliest start and longest length.
  struct PieceSlot {
    double start = 0.0;
    double cap = 0.0;
  };
  /// A crew that can work on a fragment task: one UAV (pieces) or `slots` UAVs (rounds), with
  /// up to two ways to begin (as it is; recharged first), each a list of pieces at full length.
  struct Crew {
    std::vector<int> uavs;  // member per slot
    std::vector<int> slots;
    bool in_place = false;  // the members hold the task now: the first piece continues it
    std::vector<std::vector<PieceSlot>> variants;
    int chosen = 0;                           // the variant used (balance() picks it)
    std::vector<std::vector<Item>> prefixes;  // pieces: the items before the first piece
  };
  /// A piece as placed: crew, variant, start, length and offset.
  struct PlacedPiece {
    int crew = -1;
    double start = 0.0;
    double length = 0.0;
    double offset = 0.0;
  };
  /// Crew-1 fragment task (or a soft crew shrunk to one slot): pieces on one or several UAVs
  /// at once, balanced so that they end together; the cheapest number of UAVs wins.
  Proposal propose_pieces(int task, int slot);
  /// The pieces UAV `ui` could do, one list per way to begin.
  Crew single_crew(int task, int slot, int ui);
  /// Pieces at full length from cursor `c` (after `prefix`), until `work` is covered.
  std::vector<PieceSlot> piece_list(int task, int slot, int ui, Cursor c,
                                    std::vector<Item> prefix) const;
  /// Effective work of a piece `length` long (overhead and minimum fragment applied).
  double piece_work(const model::Task& task, double length) const;
  /// Work one list of pieces does with pieces cut at `t`.
  double work_by(const model::Task& task, const std::vector<PieceSlot>& list, double t) const;
  /// The earliest end time by which the chosen variants of `crews` together cover `work`
  /// (a sweep over the pieces' start and end times: the work done by t is piecewise linear);
  /// inf when they cannot.
  double balanced_end(const model::Task& task, const std::vector<Crew>& crews, double work) const;
  /// Chooses each crew's variant (the one doing most by the common end) and returns that end.
  double balance(const model::Task& task, std::vector<Crew>& crews, double work) const;
  /// The pieces of `crews` truncated at `end`, with offsets, covering the remaining work.
  std::vector<PlacedPiece> place_pieces(const TaskInfo& info, const std::vector<Crew>& crews,
                                        double end) const;
  /// Appends the pieces of single-UAV crews to their schedules; inf when one does not fit.
  double build_pieces(int task, int slot, const std::vector<Crew>& crews,
                      const std::vector<PlacedPiece>& pieces);

  // ---- fragment_rounds.cpp: synchronised rounds of a crew fragment task ---------------------
  /// Crew fragment task with `slots` members: rounds in which every member works the same
  /// interval, recharges, and the next round starts; several crews may run rounds at once.
  Proposal propose_rounds(int task, int slots);
  /// Crews of `slots` members each (work-in-progress holders first), by earliest availability.
  std::vector<Crew> round_crews(int task, int slots);
  /// The rounds a crew could do at full length (tentatively appended, then rolled back).
  std::vector<PieceSlot> round_list(int task, const Crew& crew, bool recharged);
  /// Appends one round for every member of `crew`; false when a member cannot make it.
  bool append_round(int task, const Crew& crew, double start, double length, double offset,
                    bool recharge_after, bool first_in_place);
  /// Appends the rounds to the members' schedules; inf when one does not fit.
  double build_rounds(int task, const std::vector<Crew>& crews,
                      const std::vector<PlacedPiece>& pieces);

  // ---- unassignable.cpp ---------------------------------------------------------------------
  void fail(int task);
  /// Lists an open task the deadline kept construction from trying (reason time_limit).
  void out_of_time(int task);
  /// A proof that no plan of the model can hold the task (reason out_of_range), or empty.
  std::string impossibility(const TaskInfo& info) const;
  /// Search nodes left for the relay proofs of this run (unassignable.cpp, turns_verdict): a
  /// bound on what proving costs however many tasks fail (spent: no proof, reason `other`).
  mutable long turns_budget_ = 2000000;
  /// impossibility()'s quick way out: `crew` capable UAVs can each do all of the (tool-less)
  /// work in one visit from a full battery at the nearest station.
  bool whole_visits_suffice(const TaskInfo& info, double work, int crew) const;
  /// The most work any capable UAV can do in one visit at slot 0 of the task (an upper bound:
  /// from a full battery at the nearest station or from its state, straight there, no hover).
  double longest_visit(const TaskInfo& info) const;
  /// What was tried, for a task left out for lack of a construction (reason other).
  std::string tried(const TaskInfo& info) const;

  // ---- improvement.cpp ----------------------------------------------------------------------
  double relocatable_cost(const UavSched& u) const;
  /// Tries to relocate item `i` of UAV `ui`; true when it moved.
  bool try_relocate(std::size_t ui, std::size_t i);
  /// What the last failed relocation of a task saw: the move count then and the makespan. A
  /// UAV not changed since (changed_at_ <= moves_at) cannot offer anything better now.
  struct FailedRelocation {
    std::uint64_t moves_at = 0;
    double makespan = 0.0;
    bool valid = false;
  };
  std::vector<FailedRelocation> failed_relocation_;  // per task
  std::vector<std::uint64_t> changed_at_;            // per UAV: move count of its last change
  std::uint64_t move_count_ = 0;

  const model::Problem& problem_;
  const PlannerOptions& options_;
  const battery::BatteryModel& battery_;
  model::ObjectiveWeights weights_;
  double now_ = 0.0;
  double makespan_ = 0.0;
  std::vector<model::Vec3> stations_;
  std::vector<std::string> station_ids_;
  std::vector<std::string> tool_ids_;
  std::vector<std::string> capability_names_;  // the tasks' capabilities, each once
  std::vector<int> tool_depot_;                // per tool: depot index or -1
  std::vector<model::Vec3> depot_pos_;
  std::vector<double> depot_home_;
  std::vector<int> depot_station_;
  std::vector<TaskInfo> tasks_;
  std::vector<int> queue_;
  std::vector<UavSched> uavs_;
  std::vector<Unplaced> unplaced_;
  int failures_ = 0;
  bool stopped_for_time_ = false;
  std::string time_limit_detail_;              // out_of_time()'s detail, formatted once
  std::vector<Item> insertion_scratch_;        // eval_single_at's variant, reused across positions
  mutable std::vector<Item> arrival_scratch_;  // earliest_arrival's prefix (no state: scratch)
  /// What a question about the end of a UAV's schedule depends on, bit for bit: the UAV, its
  /// end cursor, task, slot and two arguments (the relay search asks the same ones again for
  /// every strategy, delay and rotation, after rolling the tentative block back).
  struct EndKey {
    std::array<std::uint64_t, 12> words{};
    bool operator==(const EndKey& o) const {
      // Inline, the cursor's time and charge first: they differ most often (a call to memcmp
      // cost more than the compare).
      for (std::size_t i = 0; i < words.size(); ++i) {
        const std::size_t w = (i + 6) % words.size();
        if (words[w] != o.words[w]) return false;
      }
      return true;
    }
  };
  static EndKey end_key(int uav, const Cursor& c, int task, int slot, double a, double b);
  // Both emptied by propose() (one task's proposals). Approaches: 8 sets per UAV and slot, the
  // set chosen by the start and offset asked.
  static constexpr std::size_t kApproachSets = 8;
  mutable DirectMemo<EndKey, Approach> approach_cache_;
  mutable Approach approach_scratch_;                   // best_approach's answer when not memoised
  mutable std::vector<Item> approach_variant_scratch_;  // compute_approach's variant buffer
  std::vector<Approach> first_approaches_scratch_;      // place_first_pieces' approaches
  std::vector<double> first_limits_scratch_;            // and their pieces' limits
  // Arrivals are asked ~10^6 times per small mission (every relay cut, every capable UAV), often
  // again for an unchanged UAV: a memo per UAV, slot and variant (direct_memo.hpp).
  mutable DirectMemo<EndKey, Arrival> arrival_cache_;
  std::size_t memo_slots_ = 1;  // the slots of the task whose proposals the memos hold
  int capable_task_ = -1;       // the task capable_uavs_ is of (-1: none)
  std::vector<int> capable_uavs_;
  std::vector<std::tuple<double, int, double>> ranked_members_scratch_;  // (choose_members)
  // The cost of propose()'s best proposal so far (block_loses; crew blocks are only proposed
  // from propose(), which resets it).
  double proposal_bar_ = kInf;
  static constexpr std::size_t kNoMemo = static_cast<std::size_t>(-1);
  /// Where (UAV ui, slot, `way` of `per_slot`) stands in a memo of `size` entries, or kNoMemo.
  std::size_t memo_index(int ui, int slot, std::size_t per_slot, std::size_t way,
                         std::size_t size) const;
};

/// Planning margin inside every limit (check/tolerance.hpp): tighter than the validator's slack
/// so that accumulated rounding never crosses it.
inline constexpr double kEps = check::kPlanningMargin;

}  // namespace linecrew::planner::greedy
