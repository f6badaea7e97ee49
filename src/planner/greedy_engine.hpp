#pragma once
// Internal: the index-form schedules and insertion machinery behind GreedyPlanner and repair.
// Not installed; the public entry points are greedy_planner.hpp and replanning.hpp.

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "linecrew/planner/planner.hpp"

namespace linecrew::planner::detail {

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

  // Arithmetic of one item from a cursor (mirrors the timeline rules through the battery model).
  bool advance(const UavSched& u, Cursor& c, Item& it) const;
  Cursor cursor_before(const UavSched& u, std::size_t pos) const;
  bool resimulate(UavSched& u, std::size_t from);
  double home_energy(const UavSched& u, double dist) const;
  double nearest_station_dist(const model::Vec3& p, int* station = nullptr) const;
  int best_station(const model::Vec3& a, const model::Vec3& b) const;
  /// The better of the stations nearest to `c` and to the target for a recharge on the way.
  int detour_station(const Cursor& c, int target_station, const model::Vec3& target) const;
  bool capable(const UavSched& u, const TaskInfo& t) const;
  bool tool_prefix(const UavSched& u, int carried, int needed, std::vector<Item>& out) const;
  double completion_cost(const TaskInfo& t, double end) const;
  void refresh_makespan();

  void plan_task(int task);
  bool plan_single(int task);
  bool plan_fragmented(int task);
  bool plan_block(int task, int slots, bool continuation);
  void eval_single(int task, int uav, Candidate& best, bool allow_middle);
  void commit(const Candidate& c);
  void fail(int task);

  // Block helpers.
  struct Approach {
    std::vector<Item> items;  // prefix + the anchored execute (length to be set)
    double charge_start = -kInf;
    double distance = 0.0;
  };
  double earliest_arrival(const UavSched& u, const TaskInfo& t, int slot, bool recharge_first,
                          double* dist) const;
  Approach best_approach(const UavSched& u, int task, int slot, double start, double offset) const;
  double piece_capacity(const UavSched& u, const TaskInfo& t, int slot, double charge_start) const;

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
};

}  // namespace linecrew::planner::detail
