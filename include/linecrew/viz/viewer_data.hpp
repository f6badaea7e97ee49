#pragma once
/// \file The replay viewer's data: everything the mission page shows (site map, Gantt chart,
/// per-UAV tracks, workers, event log), as one compact JSON document (docs/viz.md, "Viewer
/// data"), built from a simulator trace or from a plan.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/viz/trace_chart.hpp"

namespace linecrew::viz {

/// Knobs of the viewer data.
struct ViewerOptions {
  std::string title;  ///< page title; empty: the scenario's name
  /// Positions are kept so that linear interpolation between kept points is within this many
  /// metres (per axis) of every trace sample dropped.
  double position_tolerance = 0.05;
  /// Charges likewise, as a share of the UAV's capacity.
  double charge_tolerance = 0.0005;
  /// Upper bound on kept position and charge points over all UAVs. Above it both tolerances
  /// double until the data fits (the data records the tolerances used).
  std::size_t max_points = 200000;
  double map_width = 900.0;    ///< map picture width (pixels; the page scales it)
  double gantt_width = 900.0;  ///< Gantt picture width (pixels; the page scales it)
};

/// Name and version of the data format, written as "format" and "version".
inline constexpr std::string_view kViewerFormat = "linecrew-viewer";
inline constexpr int kViewerFormatVersion = 1;

/// The viewer data of a simulator trace: the executed Gantt chart (gantt_from_trace), the map,
/// and per UAV its position, charge, state (flying, working, hovering, landed, charging,
/// emergency, failed), step, task, tool, mission-tree status, plan version and link over time;
/// the event log (crew requests, injected faults, detected faults, replans with their
/// triggers, task fates, failed outcomes, the end tally). Fields the trace does not carry are
/// listed under "missing".
nlohmann::json viewer_data(const model::Scenario& scenario, const TraceData& trace,
                           const ViewerOptions& options = {});

/// The viewer data of a plan: the planned timeline (gantt_from_plan, check::derive_timeline),
/// no faults; unassignable tasks are listed in the event log at the plan's start.
nlohmann::json viewer_data(const model::Problem& problem, const model::Plan& plan,
                           const ViewerOptions& options = {},
                           const battery::BatteryModel& battery = battery::default_battery_model());

/// `data` as JSON text safe inside an HTML <script> element: compact, '<', '>' and '&' written
/// as \u003c, \u003e, \u0026 and U+2028 / U+2029 as escapes, so no string in it can close the
/// element or open a comment; bytes that are not UTF-8 become U+FFFD. JSON.parse gives back
/// the same values.
std::string script_safe_json(const nlohmann::json& data);

}  // namespace linecrew::viz
