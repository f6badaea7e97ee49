#pragma once
// Internal to the exact planner: the search state and the Search class whose member functions
// are spread over the files of this folder by concern (docs/exact.md defines the space):
//   setup.cpp            problem digest, UAV twins, which tasks are in or out of the space
//   moves.cpp            one UAV's movements (flight, recharge, tool steps)
//   continuous_block.cpp none / relay blocks: relay chains with battery cuts
//   rotation_block.cpp   relay blocks with grid cuts and member rotation
//   fragment_block.cpp   fragment blocks: teams working synchronised rounds, in parallel
//   enumerate.cpp        the children of a node, per construction
//   bound.cpp            lower bounds (valid for every plan of the model)
//   search.cpp           depth-first branch and bound, limits, transposition table, leaves
//   statements.cpp       first incumbent, the returned plan, status and bound

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "../deadline.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/tolerance.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/exact_planner.hpp"

namespace linecrew::planner::exact {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Own feasibility checks keep the planners' margin, inside the validator's check::kTolerance.
inline constexpr double kEps = check::kPlanningMargin;
/// A node with more children than this is not expanded completely: the search stops as if a
/// limit had been hit (its statements then say so).
inline constexpr std::size_t kMaxChildren = std::size_t{1} << 20;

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

/// How a task's blocks are built (one construction per kind).
enum class BlockKind {
  chains,    ///< none / relay: one relay chain per slot, battery cuts, disjoint UAVs
  rotation,  ///< relay outside the chains' reach: grid cuts, members rotate across slots
  fragment,  ///< fragment: teams working synchronised rounds, several teams in parallel
};

struct TaskInfo {
  const model::Task* task = nullptr;
  double done = 0.0;
  double remaining = 0.0;
  int tool = -1;
  BlockKind kind = BlockKind::chains;
  bool same_viewpoints = false;  ///< every slot at one position (slot order of a team is free)
  bool in_progress = false;      ///< some UAV is working on it now (its slot matters: J3)
  std::vector<int> capable;
  std::vector<Vec3> slots;
  std::vector<int> slot_station;      ///< station nearest each viewpoint (relay returns)
  std::vector<double> slot_min_dist;  ///< distance from the nearest other place (travel bound)
  /// Rotation tasks: longest sortie of each UAV (index: UAV) at each slot, and the least time
  /// away between two of its pieces (flights to and from the nearest station, shortest recharge).
  std::vector<std::vector<double>> sortie;
  std::vector<std::vector<double>> away;
  double min_type_cost = 0.0;
  /// Left out before the search. `proven`: no plan of the model can hold it (reason true of the
  /// model); otherwise no plan of the searched space can (reason `other`).
  bool forced_out = false;
  bool proven = false;
  model::UnassignableReason reason = model::UnassignableReason::other;
  std::string detail;
};

/// One member of a relay chain, or one member of a fragment team: the UAV, the recharge before
/// its first piece (−1 none, ≥ 0 a station) and, in rotation chains, the grid point its piece
/// ends at (`cut`; the last member of a chain ends the work).
struct Member {
  int uav = -1;
  int station = -1;
  int cut = -1;
};

/// A chain (or a team member) in a level's member pool.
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
  int team_size = 0;  ///< fragment blocks: picks come in teams of this many (one per slot)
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

/// Result of simulating one block: the UAVs it touches with their cursors after it, its cost
/// increment (non-makespan terms) and its latest execute end.
struct SimResult {
  int count = 0;
  std::array<int, 32> uav{};
  std::array<Cursor, 32> cursor{};
  std::array<int, 32> first_state{};  ///< 0 no step yet, 1 continues its own task, 2 other
  double cost = 0.0;
  double end = -kInf;
  double dist = 0.0;
  double type_cost = 0.0;
  std::uint32_t mask = 0;
  int filled = 0;  ///< slots filled (soft-crew shortfall)
  void reset() {
    count = 0;
    dist = 0.0;
    type_cost = 0.0;
    end = -kInf;
  }
};

/// What a block is made of, as handed to the simulations.
struct BlockSpec {
  int task = -1;
  const Pick* picks = nullptr;
  int count = 0;
  int team_size = 0;
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v);

struct FragmentRun;
struct FragmentRound;

class Search {
 public:
  Search(const model::Problem& problem, const PlannerOptions& options, const ExactOptions& exact,
         ExactStats& stats, Deadline deadline);

  PlanResult run();

 private:
  // --- setup (setup.cpp) --------------------------------------------------------------------
  int tool_index(const std::string& name);
  void setup();
  void setup_uavs();
  void find_twins();
  TaskInfo describe_task(const model::Task& task);
  void classify(TaskInfo& info);
  void setup_costs();
  void setup_energy_limits();
  int fragment_cap(const TaskInfo& info) const;
  /// Longest piece UAV u can work at viewpoint `vp` in one sortie on the most favourable charge
  /// a plan of the model can give it there (docs/exact.md).
  double longest_sortie(int u, const Vec3& vp) const;
  /// Some `needed` disjoint groups of capable UAVs can each hold the remaining work in a relay
  /// chain of at most `cap` members, every fragment at most a longest sortie.
  bool crew_can_cover(const TaskInfo& info, int needed, int cap) const;

  // --- movements (moves.cpp) ----------------------------------------------------------------
  double tt(int u, const Vec3& a, const Vec3& b) const;
  /// check::landing_energy. A step that ends below reserve + this strands the UAV.
  double home_energy(int u, const Vec3& at) const;
  /// The fleet state says the task is finished: its flag, or work done within the tolerance of
  /// its duration (check::work_finished, as the validator and the greedy planner count it).
  bool finished(const model::Task& task) const;
  int nearest_station(const Vec3& at) const;
  bool go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
          double& charge_start, double& arrival) const;
  bool recharge(int u, Cursor& c, int station, std::vector<model::Step>* out, double& dist) const;
  bool tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>* out,
                 double& dist) const;
  /// The steps before a member's first piece (recharge at `station` if ≥ 0, tool drop / pick);
  /// `any` tells whether there were some. Cached per node for first members.
  bool prefix(int u, Cursor& c, int station, int tool, std::vector<model::Step>* out, double& dist,
              bool& any, bool cacheable);
  /// A piece of work: appended to `out` when recording; updates the cursor and the sums.
  void work_piece(int u, Cursor& c, const TaskInfo& info, int t, int slot, double offset,
                  double length, double start, double end_charge, SimResult& out,
                  std::vector<model::Step>* steps) const;
  int local_slot(SimResult& out, std::array<int, 32>& local_of, int u) const;
  void add_forced_recharges();

  // --- blocks (continuous_block.cpp, rotation_block.cpp, fragment_block.cpp) ----------------
  bool simulate(const BlockSpec& block, const Level& level, SimResult& out, bool record);
  double run_chains(const BlockSpec& block, const Level& level, double x, SimResult& out,
                    bool record, bool& shape_bad);
  bool chain_member(const BlockSpec& block, const Member& member, int slot, bool last, double x,
                    double& off, double& need, SimResult& out, std::array<int, 32>& local_of,
                    bool record, bool& shape_bad);
  double run_rotation(const BlockSpec& block, const Level& level, double x, SimResult& out,
                      bool record);
  bool rotation_static_ok(const BlockSpec& block, const Level& level) const;
  void setup_rotation(TaskInfo& info) const;
  /// Whether any rotation block passes the state-independent checks (a necessary condition for
  /// the task to be placed at any node of the search).
  bool rotation_possible(int t) const;
  /// Rotation chains: a member's piece [from, to) (grid indices) fits some slot's sortie, and a
  /// reappearing member had time away since its previous piece in the chain.
  bool rotation_member_ok(const TaskInfo& info, const std::array<Member, 16>& chain, int size,
                          int from, int to) const;
  /// Two rotation chains on two slots share no UAV at overlapping or too-close times.
  bool rotation_compatible(const TaskInfo& info, const Level& level, const Pick& a,
                           const Pick& b) const;
  double grid_offset(const TaskInfo& info, int cut) const;
  bool simulate_fragment(const BlockSpec& block, const Level& level, SimResult& out, bool record);
  bool fragment_prefixes(FragmentRun& run, bool record);
  double fragment_most(const FragmentRun& run, int j, const std::array<Cursor, 32>& team,
                       double start) const;
  void fragment_work(FragmentRun& run, int j, std::array<Cursor, 32>& team, FragmentRound& round,
                     bool commit, bool record);
  bool fragment_walk(FragmentRun& run, int j, double T, bool commit, bool record);
  bool fragment_offsets(FragmentRun& run, bool record);
  void finish_cost(const BlockSpec& block, SimResult& out) const;

  // --- children (enumerate.cpp) -------------------------------------------------------------
  void enumerate_chains(int t, Level& level) const;
  void enumerate_chain_rec(int t, std::array<Member, 16>& chain, int size, int cap,
                           Level& level) const;
  void member_options(int t, int u, bool again, std::array<int, 34>& options, int& n) const;
  void enumerate_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end, Level& level);
  void enumerate_chain_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                              Level& level, bool disjoint);
  void enumerate_fragment_blocks(int t, std::uint32_t chain_begin, std::uint32_t chain_end,
                                 Level& level);
  void emit_block(int t, const Pick* picks, int count, int team_size, std::uint32_t used,
                  Level& level);
  bool symmetric_duplicate(std::uint32_t used) const;

  // --- search (search.cpp) ------------------------------------------------------------------
  void apply(const Child& c, const Level& level, std::vector<Cursor>& saved);
  void undo(const Child& c, const Level& level, const std::vector<Cursor>& saved);
  void dfs(std::size_t depth);
  void expand(std::size_t depth, Level& level);
  bool table_dominated();
  void leaf(std::size_t depth);
  model::Plan rebuild_plan(std::size_t depth);
  bool out_of_limits();
  /// Polled inside child generation: true once a limit is hit (then abort_ is set).
  bool work_limit_hit();
  double elapsed() const;
  double cut_threshold() const;
  std::pair<std::uint64_t, std::uint64_t> state_key() const;
  void report_progress();

  // --- bounds (bound.cpp) -------------------------------------------------------------------
  /// Earliest instant UAV u can be at the viewpoint of `slot` in any plan of the model.
  double earliest_arrival(int u, const TaskInfo& info, int slot) const;
  double bound();
  struct TaskBound {
    double cost = kInf;     ///< best case of the non-makespan terms
    double makespan = 0.0;  ///< weighted makespan increase of the best case
    double completion_term = 0.0;
    double fill = 1.0;
  };
  TaskBound task_bound(const TaskInfo& info, double ms_now) const;
  double earliest_start(const TaskInfo& info, double& travel) const;
  double capacity_inverse(double w) const;
  double recharge_time_bound(double must_work) const;
  double smith_bound(double wc_single);

  // --- statements (statements.cpp) ----------------------------------------------------------
  void decide_forced(bool proven);
  /// With ExactOptions::trust_incumbent_proofs: the tasks the incumbent proves impossible
  /// are left out, proven, with its reason and detail.
  void adopt_incumbent_proofs();
  void take_incumbent();
  void fallback_plan();
  PlanResult result();
  PlanStatus status(double lower_bound) const;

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
  int forced_out_ = 0;  ///< tasks left out before the search (proven or outside the space)
  int proven_out_ = 0;  ///< of which no plan of the model can hold

  // Incumbent and bookkeeping.
  model::Plan best_plan_;
  double best_ = kInf;
  bool best_full_ = false;  ///< best plan leaves out only tasks left out before the search
  bool have_plan_ = false;
  bool cover_pruned_ = false;
  double gap_bound_ = kInf;
  double open_bound_ = kInf;
  double model_bound_ = -kInf;  ///< root bound over every plan of the model
  bool abort_ = false;
  bool stopped_for_time_ = false;  // the time limit (not a node or block limit) set abort_
  std::uint64_t nodes_ = 0;
  Deadline deadline_;  ///< the whole run's time limit, started before the greedy seed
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

}  // namespace linecrew::planner::exact
