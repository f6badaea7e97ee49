#pragma once
/// \file Simulator traces (JSON lines, docs/sim.md) → Gantt charts of what the UAVs actually
/// did, and their flown paths for the map.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "linecrew/model/geometry.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/svg_map.hpp"

namespace linecrew::viz {

/// One `state` record of a trace.
struct TraceState {
  double t = 0.0;
  std::string uav;
  model::Vec3 pos = model::Vec3::Zero();
  double charge = 0.0;
  bool landed = false;
  std::string tool;     ///< carried tool, empty when none
  std::string bt;       ///< agent status ("running", "idle", "emergency", "failed")
  std::string kind;     ///< current step kind ("execute", "recharge", ..., "idle")
  std::string task;     ///< current step's task, empty when none
  std::string command;  ///< controller command ("go_to", "take_image", ...)
  /// The agent's active mission-tree node (optional field "active"; empty when absent).
  std::string active;
};

/// One `replan` record.
struct TraceReplan {
  double t = 0.0;
  std::uint64_t version = 0;
  std::vector<std::string> triggers;
  std::optional<std::uint64_t> steps;         ///< steps in the new plan, when recorded
  std::optional<std::uint64_t> unassignable;  ///< tasks it could not place, when recorded
};

/// One `task` (fate) record.
struct TraceTaskFate {
  double t = 0.0;
  std::string task;
  std::string fate;
  std::string reason;  ///< optional "reason" field
};

/// One UAV `beacon` record (only what the viewer shows).
struct TraceBeacon {
  double t = 0.0;
  std::string uav;
  std::uint64_t version = 0;  ///< plan version the UAV holds
};

/// Any other record the replay viewer lists: `event` (kind, subject = action / uav / worker),
/// `uav_lost` / `uav_back` / `uav_reconnected` / `battery_fault` (subject = uav), a failed or
/// halted `outcome` (kind = outcome, subject = uav, detail = task and reason), `violation`
/// (detail = message), `image` (subject = uav, detail = task).
struct TraceNote {
  double t = 0.0;
  std::string type;  ///< the record type
  std::string kind;
  std::string subject;
  std::string detail;
};

/// A `worker` record: where a worker is (optional; traces that have them show workers moving).
struct TraceWorker {
  double t = 0.0;
  std::string worker;
  model::Vec3 pos = model::Vec3::Zero();
};

/// The final tally of an `end` record's summary, as far as it is present.
struct TraceEnd {
  std::optional<double> mission_time;
  std::optional<double> energy_used;
  std::optional<double> distance;
  std::optional<std::uint64_t> replans;
  std::vector<TraceTaskFate> tasks;  ///< per requested task: fate and reason (t = finished_at)
};

/// The parts of a trace the pictures use; other record types are skipped.
struct TraceData {
  std::vector<TraceState> states;  ///< in trace order
  std::vector<TraceReplan> replans;
  std::vector<TraceTaskFate> fates;
  std::vector<TraceBeacon> beacons;
  std::vector<TraceNote> notes;  ///< in trace order
  std::vector<TraceWorker> workers;
  std::optional<TraceEnd> end;
  double first_time = 0.0;  ///< time of the first record
  double end_time = 0.0;    ///< time of the `end` record (else of the last record)
  bool has_end = false;
};

/// Parse a trace. Every non-blank line must be a JSON object with a numeric "t" and a string
/// "type"; state, replan, task, beacon and worker records must carry their fields (optional
/// fields, when present, must have the right type). Errors are io::InputError whose pointer
/// names the line: what() is e.g. "line 12: /uav: missing".
TraceData parse_trace(std::istream& trace_jsonl);

/// What a state sample shows the UAV doing, as a Gantt bar kind (the execution chart's rule):
/// the controller command (take_image inspect, monitor, hand_over_tool deliver, pick_tool /
/// drop_tool tool, land_and_charge recharge), go_to travel while the position changes until
/// `next` (the UAV's following sample, or null), otherwise hover, or wait when landed.
BarKind trace_activity(const TraceState& sample, const TraceState* next);

/// The execution chart of a trace: per UAV, consecutive state samples with the same activity
/// (from the controller command: travel, hover, inspect, monitor, deliver, tool, recharge,
/// landed wait) form one bar lasting until the next different sample; work bars are labelled
/// with their action id (task id → action through model::lower_tasks). A relay task's bar that
/// starts where another UAV's bar of the same task ends (before the task is done) takes over its
/// slot (relay_in / relay_out); bars of a crew > 1 task starting together on different UAVs share
/// a sync_group. Rows carry the sampled charge curve; replans become chart markers. Rows follow
/// the scenario's UAV order; unknown UAVs come last, typed "?". A UAV that failed ends its row.
GanttChart gantt_from_trace(const model::Scenario& scenario, const TraceData& trace);
GanttChart gantt_from_trace(const model::Scenario& scenario, std::istream& trace_jsonl);

/// One polyline per UAV (scenario order, UAVs without samples skipped) from the sampled
/// positions, with duplicate and collinear intermediate points removed.
MapOverlay paths_from_trace(const model::Scenario& scenario, const TraceData& trace);
MapOverlay paths_from_trace(const model::Scenario& scenario, std::istream& trace_jsonl);

}  // namespace linecrew::viz
