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
//   parallel_pieces.cpp   fragment tasks cut into pieces (one UAV after recharges)
//   improvement.cpp       relocate local search
//   unassignable.cpp      the reason and detail of a task left out

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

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
  double charge_end = 0.0;
  double dist_cum = 0.0;      // metres flown up to the end of this item
  double max_exec_end = 0.0;  // latest execute end up to this item
  int tool_after = -1;
  bool landed_after = false;
  int near_station = -1;  // station nearest to `place`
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

/// One UAV's schedule.
struct UavSched {
  const model::Uav* uav = nullptr;
  Cursor initial;
  bool usable = true;
  double current_priority = 0.0;  // priority of a floating in-progress continuation (J3)
  std::vector<Item> items;
};

/// The greedy engine: one planning run over one problem.
class Engine {
 public:
  Engine(const model::Problem& problem, const PlannerOptions& options);

  /// Emergency recharges and continuation of work in progress.
  void seed_state();
  /// Plan the open tasks not yet covered, in queue order.
  void plan_queue();
  /// Relocate local search within the options' budget; never increases the estimated cost.
  void improve();
  /// Repair: load `previous` (steps ending after now), dropping every piece of `drop` tasks.
  /// False when the kept steps no longer fit the new state.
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
  std::set<std::string> banned;  // tasks forced unassignable (validator safety net)

 private:
  struct TaskInfo {
    const model::Task* task = nullptr;
    double done = 0.0;
    int tool = -1;  // index of the required tool, -1 none
    bool open = false;
    bool covered = false;
    std::vector<double> home_dist;  // per slot: distance to the nearest station
    std::vector<int> home_station;  // per slot: that station
  };
  struct Unplaced {
    int task;
    model::UnassignableReason reason;
    std::string detail;
  };
  struct Candidate {
    int uav = -1;
    std::size_t pos = 0;
    std::vector<Item> items;
    double cost = kInf;
  };

  // ---- engine.cpp: setup, dispatch, commit --------------------------------------------------
  int tool_index(const std::string& tool);
  void index_world();
  void index_tasks();
  void build_queue();
  void index_uavs();
  void plan_task(int task);
  void commit(const Candidate& c);

  // ---- evaluation.cpp: the shared evaluation core -------------------------------------------
  /// Arithmetic of one item from a cursor (the timeline's rules, through the battery model);
  /// false when the item cannot be done from there (late, tool, charge).
  bool advance(const UavSched& u, Cursor& c, Item& it) const;
  /// Place, nearest-station distance and nearest station of an item done from `c`.
  bool locate(const Cursor& c, Item& it, double& home) const;
  /// Start of an item reached `earliest`; false when it breaks an anchor or a tool rule.
  bool item_start(const Cursor& c, const Item& it, double earliest, double& start) const;
  Cursor cursor_before(const UavSched& u, std::size_t pos) const;
  bool resimulate(UavSched& u, std::size_t from);
  void refresh_makespan();
  double home_energy(const UavSched& u, double dist) const;
  double nearest_station_dist(const model::Vec3& p, int* station = nullptr) const;
  int best_station(const model::Vec3& a, const model::Vec3& b) const;
  /// The better of the stations nearest to `c` and to the target for a recharge on the way.
  int detour_station(const Cursor& c, int target_station, const model::Vec3& target) const;
  bool capable(const UavSched& u, const TaskInfo& t) const;
  bool tool_prefix(const UavSched& u, int carried, int needed, std::vector<Item>& out) const;
  double completion_cost(const TaskInfo& t, double end) const;
  /// Longest work a UAV starting a piece at `charge_start` can do at slot `slot` of `t`.
  double piece_capacity(const UavSched& u, const TaskInfo& t, int slot, double charge_start) const;

  // ---- fleet_state.cpp: seeding and loading -------------------------------------------------
  bool seed_emergency(UavSched& u);
  void seed_continuation(UavSched& u);
  void seed_held_blocks();
  /// What loading one step of a previous plan gave: an item, nothing (done, dropped, no work
  /// left), or a plan that cannot be loaded (unknown station or tool).
  enum class Loaded { kept, skipped, broken };
  Loaded load_step(const model::Step& step, const std::unordered_map<std::string, int>& task_index,
                   const std::set<std::string>& drop, Item& it);

  // ---- single_insertion.cpp -----------------------------------------------------------------
  bool plan_single(int task);
  void eval_single(int task, int uav, Candidate& best, bool allow_middle);
  /// Evaluates the insertion variants at position `p` of `u`'s schedule into `best`; false when
  /// the position's lower bound already loses (later positions only cost more).
  bool eval_single_at(int task, int ui, std::size_t p, double type_cost, Candidate& best);
  /// Builds the items of insertion variant `option` from cursor `c`; false: not applicable;
  /// `stop` is set when no further variant can apply.
  bool single_variant(const UavSched& u, const TaskInfo& info, const Cursor& c, int option,
                      const Item& ex, std::vector<Item>& ins, bool& stop) const;
  /// Estimated cost of inserting `ins` (ending at cursor `w`) before item `p`; inf when a later
  /// item no longer fits or the partial cost already reaches `bar`.
  double suffix_cost(const UavSched& u, std::size_t p, Cursor w, double cost, double floor,
                     double bar) const;

  // ---- crew_block.cpp -----------------------------------------------------------------------
  struct Approach {
    std::vector<Item> items;  // prefix + the anchored execute (length to be set)
    double charge_start = -kInf;
    double distance = 0.0;
  };
  /// State of one tentative block build (members per slot, cut times, work reached).
  struct BlockBuild {
    int task = -1;
    int slots = 0;
    bool continuation = false;
    bool relay = false;
    std::vector<int> member;
    std::vector<double> cut;
    std::vector<double> reached;
    double start = 0.0;
    double extra_dist = 0.0;
    double type_cost = 0.0;
    double lateness = kInf;  // how much later the block must start for a relay to make it
  };
  bool plan_block(int task, int slots, bool continuation);
  double build_block(BlockBuild& b, int strategy, double delay, double saved_makespan);
  bool choose_continuing_members(BlockBuild& b);
  bool choose_members(BlockBuild& b, int strategy);
  bool place_first_pieces(BlockBuild& b);
  /// Appends an anchored piece for `ui` at slot k from `at`; false when it cannot work at all.
  bool place_piece(BlockBuild& b, int ui, int k, double at, double offset, const Approach* app);
  double earliest_arrival(const UavSched& u, const TaskInfo& t, int slot, bool recharge_first,
                          double* dist) const;
  Approach best_approach(const UavSched& u, int task, int slot, double start, double offset) const;
  /// best_approach's last touch: a UAV idle on the ground gets an explicit landed wait.
  void add_landed_wait(const UavSched& u, const Cursor& c0, const model::Vec3& place, double start,
                       Approach& best) const;

  // ---- relay_chain.cpp ----------------------------------------------------------------------
  /// Relays, in time order of the cuts; false when a cut finds no relief.
  bool run_relays(BlockBuild& b);
  /// The capable UAV (not `leaving`) that can be at slot k by `at` and work longest there.
  int best_relief(const BlockBuild& b, int k, double at, double offset, int leaving, Approach& app);
  /// The relieved member flies to recharge at the station nearest its viewpoint.
  void send_to_recharge(BlockBuild& b, int leaving, int k);

  // ---- parallel_pieces.cpp ------------------------------------------------------------------
  bool plan_fragmented(int task);
  /// The pieces of `task` on UAV `ui` appended after its schedule, separated by recharges.
  bool pieces_on(int task, int ui, Candidate& best);

  // ---- unassignable.cpp ---------------------------------------------------------------------
  void fail(int task);

  // ---- improvement.cpp ----------------------------------------------------------------------
  double relocatable_cost(const UavSched& u) const;
  /// Tries to relocate item `i` of UAV `ui`; true when it moved.
  bool try_relocate(std::size_t ui, std::size_t i);

  const model::Problem& problem_;
  const PlannerOptions& options_;
  const battery::BatteryModel& battery_;
  model::ObjectiveWeights weights_;
  double now_ = 0.0;
  double makespan_ = 0.0;
  std::vector<model::Vec3> stations_;
  std::vector<std::string> station_ids_;
  std::vector<std::string> tool_ids_;
  std::vector<int> tool_depot_;  // per tool: depot index or -1
  std::vector<model::Vec3> depot_pos_;
  std::vector<double> depot_home_;
  std::vector<int> depot_station_;
  std::vector<TaskInfo> tasks_;
  std::vector<int> queue_;
  std::vector<UavSched> uavs_;
  std::vector<Unplaced> unplaced_;
  int failures_ = 0;
  std::vector<Item> insertion_scratch_;  // eval_single_at's variant, reused across positions
};

/// Planning margin inside every limit (check/tolerance.hpp): tighter than the validator's slack
/// so that accumulated rounding never crosses it.
inline constexpr double kEps = check::kPlanningMargin;

}  // namespace linecrew::planner::greedy
