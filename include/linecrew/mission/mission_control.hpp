#pragma once
/// \file The High-Level Planner loop: mission control. Owns the scenario, the open work and the
/// fleet state as reported; driven only by messages and time; plans with any planner::Planner.
/// The simulator runs one; a planner process fed by a middleware runs the same. See
/// docs/mission.md.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/mission/crew_request.hpp"
#include "linecrew/mission/mission_config.hpp"
#include "linecrew/mission/records.hpp"
#include "linecrew/mission/summary.hpp"
#include "linecrew/mission/work_intervals.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::mission {

/// Where a requested task stands.
enum class TaskState { open, done, failed, cancelled };

/// Mission control's view of one requested task.
struct TaskStatus {
  model::Task task;  ///< as requested (the latest definition after an update)
  TaskState state = TaskState::open;
  std::string reason;         ///< failed / cancelled: why
  bool unassignable = false;  ///< the plan in force could not place it
  std::string unassignable_reason;
  double finished_at = 0.0;  ///< done: when the work ended
  int failures = 0;          ///< controller failures counted
  /// Progress per crew slot: the offset up to which its work is covered from 0 (outcomes only;
  /// `slot_work[slot].covered_prefix()`).
  std::vector<double> slot_done;
  /// Completed work per crew slot as intervals of offsets: pieces of one slot worked at once by
  /// several UAVs at different offsets count only once the gap before them is filled.
  std::vector<WorkIntervals> slot_work;
  bool held = false;  ///< unconfirmed work of a lost UAV, not planned for now
};

/// Answers "what is UAV `uav` (index in the scenario) doing right now?" right before a plan is
/// made, so the plan starts from fresh state. nullopt: no answer now (link down, or a transport
/// that cannot ask synchronously) — the latest beacon is used.
using StateQuery = std::function<std::optional<agent::Beacon>(std::size_t uav, double now)>;

/// The mission loop. Single-threaded, deterministic, no wall clock, no I/O: every call takes
/// the mission clock `now` (non-decreasing across calls). Messages may arrive late, twice or
/// out of order; the rules are in docs/mission.md ("Messages").
///
/// Driving it (the simulator does exactly this):
/// ```
/// MissionControl control(scenario, config);
/// loop:
///   control.receive(request, now);   // crew requests as they come
///   control.receive(outcome, now);   // agents' outcomes (reliable)
///   control.receive(beacon, now);    // agents' beacons
///   control.tick(now);               // watchdog, held work, initial plan, replans
///   for (auto& r : control.take_records())   // queues to send, records to log / trace
///     if (auto* q = std::get_if<QueueIssued>(&r)) send(q->queue);
///   every beacon period: broadcast control.planner_beacon(now);
/// ```
class MissionControl {
 public:
  /// `planner` nullptr: planner::make_planner(config.planner). Throws std::invalid_argument for
  /// an unknown planner name.
  explicit MissionControl(model::Scenario scenario, MissionConfig config = {},
                          std::unique_ptr<planner::Planner> planner = nullptr);
  ~MissionControl();
  MissionControl(MissionControl&&) noexcept;
  MissionControl& operator=(MissionControl&&) noexcept;

  // --- inputs ---------------------------------------------------------------------------
  /// An agent's beacon: fleet state, watchdog, `uav_back`, re-sending a missed queue, the
  /// battery trigger. A beacon of an unknown UAV, or older than one already heard from it, is
  /// refused (RequestRefused).
  void receive(const agent::Beacon& beacon, double now);
  /// An agent's outcome: credits work, counts failures (retry limit), closes tasks. Each
  /// outcome is counted once (duplicates and stale ones are recorded as such, not counted).
  void receive(const agent::TaskOutcome& outcome, double now);
  /// A crew request (new / update / cancel action).
  void receive(const CrewRequest& request, double now);
  /// A worker's position.
  void receive(const WorkerReport& report, double now);
  /// Fresh state before each plan (optional; see StateQuery).
  void set_state_query(StateQuery query);
  /// Check every plan from now on with check::validate (MissionConfig::validate_plans).
  void set_validate_plans(bool on);
  /// Record every beacon heard as a BeaconHeard (on, the default) or not (off: a caller that
  /// would drop them anyway saves the copies; everything else a beacon does is unchanged).
  void set_beacon_records(bool on);

  /// Time passes: the watchdog (when due), release of held work, the initial plan (once the
  /// start-up wait is over) and at most one replan listing every pending trigger.
  void tick(double now);

  // --- outputs --------------------------------------------------------------------------
  /// Everything said since the last call, in order. QueueIssued records are the queues to send.
  std::vector<MissionRecord> take_records();
  /// The heartbeat agents watch (time, plan version in force).
  agent::PlannerBeacon planner_beacon(double now) const;
  /// The summary as mission control knows it at `now`: task fates (open tasks are reported
  /// failed with `unfinished_reason`, or unassignable when the plan says so), replans, trigger
  /// counts, violations, per-UAV lost flags, lowest reported charge, and energy and distance
  /// summed over consecutive beacons (charge decreases; straight lines between positions).
  Summary summary(double now, std::string_view unfinished_reason =
                                  "not completed when the mission stopped") const;

  // --- views ----------------------------------------------------------------------------
  const model::Scenario& scenario() const;
  const MissionConfig& config() const;
  /// The plan in force (version 0 and empty before the first plan).
  const model::Plan& plan() const;
  bool has_plan() const;
  const std::vector<ReplanRecord>& replans() const;
  /// Every requested task, in the order requested.
  const std::vector<TaskStatus>& tasks() const;
  const TaskStatus* find_task(std::string_view id) const;
  /// Open tasks some plan could still place, or triggers waiting for a replan.
  bool work_left() const;
  /// Index of a UAV in scenario().uavs, or nullopt.
  std::optional<std::size_t> uav_index(std::string_view id) const;
  /// The latest report of UAV `uav` (the scenario's start state before its first beacon).
  const agent::Beacon& last_report(std::size_t uav) const;
  /// Declared lost by the watchdog (and not heard since).
  bool lost(std::size_t uav) const;
  /// The latest queue issued to UAV `uav` (plan version 0 before any), e.g. to publish it
  /// again to an agent that restarted.
  const agent::TaskQueue& latest_queue(std::size_t uav) const;
  /// The planning problem mission control would plan now: the scenario with its current
  /// actions and worker positions, the open unheld tasks, the fleet state from the reports.
  model::Problem problem(double now) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace linecrew::mission
