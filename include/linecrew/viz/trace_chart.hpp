#pragma once
/// \file Simulator traces (JSON lines, docs/sim.md) → Gantt charts of what the UAVs actually
/// did, and their flown paths for the map.

#include <cstdint>
#include <iosfwd>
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
};

/// One `replan` record.
struct TraceReplan {
  double t = 0.0;
  std::uint64_t version = 0;
  std::vector<std::string> triggers;
};

/// One `task` (fate) record.
struct TraceTaskFate {
  double t = 0.0;
  std::string task;
  std::string fate;
};

/// The parts of a trace the pictures use; other record types are skipped.
struct TraceData {
  std::vector<TraceState> states;  ///< in trace order
  std::vector<TraceReplan> replans;
  std::vector<TraceTaskFate> fates;
  double first_time = 0.0;  ///< time of the first record
  double end_time = 0.0;    ///< time of the `end` record (else of the last record)
  bool has_end = false;
};

/// Parse a trace. Every non-blank line must be a JSON object with a numeric "t" and a string
/// "type"; state, replan and task records must carry their fields. Errors are io::InputError
/// whose pointer names the line: what() is e.g. "line 12: /uav: missing".
TraceData parse_trace(std::istream& trace_jsonl);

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
