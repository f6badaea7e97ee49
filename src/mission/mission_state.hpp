#pragma once
// Mission control's state, shared by its source files (inputs, crew requests, planning, the
// battery trigger). Private to src/mission.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "linecrew/check/tolerance.hpp"
#include "linecrew/mission/mission_control.hpp"
#include "linecrew/mission/watchdog.hpp"

namespace linecrew::mission {

inline constexpr double kTol = check::kTolerance;
inline constexpr double kNever = -std::numeric_limits<double>::infinity();

/// What mission control keeps about a requested task beyond its public TaskStatus.
struct TaskExtra {
  model::Vec3 worker_at_lowering = model::Vec3::Zero();  // task places shift with the worker
  double held_until = kNever;  // unconfirmed work of a lost UAV: not planned before this
  int held_by = -1;
  std::vector<bool> planned_slots;  // soft crews: slots the plan in force fills
};

/// What mission control knows of one UAV.
struct UavTrack {
  agent::Beacon last;       // latest report (the scenario's start state before any)
  bool heard = false;       // any beacon received
  double min_charge = 0.0;  // lowest charge reported
  // Measured from consecutive beacons (the summary's figures; the bodies are on board):
  double energy_used = 0.0;  // Σ charge decreases (an increase is a recharge, not spending)
  double distance = 0.0;     // Σ straight lines between reported positions
  /// Queues issued to it, oldest first, from the one its latest beacon refers to on (the
  /// beacon's step is looked up in the queue of the beacon's version).
  std::vector<agent::TaskQueue> issued;
  bool resync_requested = false;  // it asked for a plan; the next plan is sent whatever it holds
  std::uint64_t answered_version = 0;  // version of the queue that answered its last request
  /// Its request was answered while it still reports awaiting_plan: an empty queue leaves an
  /// agent in its emergency, and asking again on every beacon would replan once a second.
  /// Cleared by a beacon without awaiting_plan (the emergency is over; a new one may ask).
  bool answered_while_awaiting = false;
  double known_factor = 1.0;  // drain factor the planner plans it with
  std::uint64_t battery_checked_version = 0;
  std::vector<std::pair<double, double>> profile;  // planned (time, charge) of the plan in force
  std::vector<double> recharge_ends;               // planned recharge end times
  /// Planned departure, arrival, start and end of each step of the plan in force.
  struct Leg {
    double departure = 0.0, arrival = 0.0, start = 0.0, end = 0.0;
  };
  std::vector<Leg> legs;
  /// Work in progress a plan re-based: the step it continues starts at the offset the beacon
  /// reported, so the outcome covers only the rest; [from, to] is what this UAV did before.
  struct Continuation {
    std::string task;
    int slot = 0;
    double from = 0.0, to = 0.0;
  };
  std::optional<Continuation> continuing;
  std::uint64_t counted_version = 0;  // newest plan version of a counted outcome
  std::set<std::tuple<std::uint64_t, int, int, double>> seen;  // outcomes received (dedup)
};

struct MissionControl::Impl {
  Impl(model::Scenario scenario, MissionConfig config, std::unique_ptr<planner::Planner> planner);

  // --- inputs (mission_control.cpp) ---
  void start(double now);
  void on_beacon(const agent::Beacon& beacon, double now);
  void on_outcome(const agent::TaskOutcome& outcome, double now);
  OutcomeUse credit(const agent::TaskOutcome& outcome, double now);
  void tick(double now);
  void check_watchdog(double now);
  void release_expired_holds(double now);
  void hold_unconfirmed(std::size_t uav, double now);
  void release_held(int uav);
  void heard_back(std::size_t uav, double now);
  const agent::TaskQueue* queue_of_report(std::size_t uav) const;
  /// The work in progress the UAV's latest beacon reports, as one interval from where its
  /// continuous run began (across re-based steps); nullopt when it reports none.
  std::optional<UavTrack::Continuation> live_work(std::size_t uav) const;
  /// Credits [from, to] of `slot` of a task; the slot's progress is its covered prefix.
  void credit_work(std::size_t task, std::size_t slot, double from, double to);
  // --- crew requests (crew_requests.cpp) ---
  void apply_action(model::Action action, bool update, double now);
  void cancel_action(const std::string& action, double now);
  void add_task(model::Task task);
  void close_task(std::size_t task, TaskState state, std::string reason, double now,
                  double finished_at);
  model::World current_world() const;
  // --- planning (planning.cpp) ---
  model::Problem build_problem(double now) const;
  void replan(double now);
  void issue_queues(const model::Problem& problem, double now);
  void mark_planned_slots();
  void issue(std::size_t uav, agent::TaskQueue queue, double now);
  // --- battery trigger (battery_trigger.cpp) ---
  void check_battery(std::size_t uav, const agent::Beacon& beacon, double now);
  double planned_charge(const UavTrack& track, double t) const;
  double plan_time_of(std::size_t uav, const agent::Beacon& beacon, double now) const;

  /// Index of a task in `tasks`, or nullopt.
  std::optional<std::size_t> find(std::string_view id) const;
  double task_done(std::size_t task) const;
  /// Does slot `slot` of a task count for its completion? Every slot of a hard crew; of a
  /// soft crew the slots with credited work or a step in the plan in force.
  bool counts(std::size_t task, std::size_t slot) const;
  void trigger(Trigger t) { pending.push_back(t); }
  void say(MissionRecord record) { records.push_back(std::move(record)); }

  model::Scenario scenario;
  MissionConfig config;
  std::unique_ptr<planner::Planner> planner;
  const battery::BatteryModel* battery = nullptr;
  std::vector<model::Action> actions;  // the actions in force (requests applied)
  std::vector<TaskStatus> tasks;
  std::vector<TaskExtra> extra;  // parallel to `tasks`
  std::unordered_map<std::string, std::size_t> task_index;
  std::unordered_map<std::string, std::size_t> uav_ids;
  std::vector<UavTrack> uavs;
  std::vector<std::pair<std::string, model::Vec3>> workers;  // latest reported positions
  std::vector<agent::TaskOutcome> orphans;  // outcomes of tasks not (yet) requested
  std::optional<BeaconWatchdog> watchdog;
  std::vector<Trigger> pending;
  std::vector<std::string> lost_since_plan;  // UAVs declared lost since the last plan (repair)
  std::vector<MissionRecord> records;
  std::vector<ReplanRecord> replans;
  model::Plan plan;
  bool have_plan = false;
  std::uint64_t version = 0;
  double started_at = 0.0;
  bool started = false;
  double next_watchdog_check = 0.0;
  std::uint64_t watchdog_checks = 0;
  bool any_held = false;
  int plan_violations = 0;
  StateQuery query;
  bool beacon_records = true;  // say BeaconHeard for every beacon (set_beacon_records)
};

}  // namespace linecrew::mission
