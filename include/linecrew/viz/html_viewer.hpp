#pragma once
/// \file The mission replay page: one self-contained HTML document (inline script and styles,
/// the viewer data embedded; no server, no network) with a site map, the Gantt chart, per-UAV
/// charge and status, and an event log on one shared time cursor (docs/viz.md, "Replay page").

#include <string>

#include <nlohmann/json.hpp>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/viz/trace_chart.hpp"
#include "linecrew/viz/viewer_data.hpp"

namespace linecrew::viz {

/// The page around viewer data (viewer_data(...)): the page's script and styles, compiled into
/// the library, inline; the data in a <script type="application/json"> element written with
/// script_safe_json; the title HTML-escaped. Deterministic bytes.
std::string render_viewer_html(const nlohmann::json& viewer_data);

/// The replay page of a simulator trace.
std::string render_viewer_html(const model::Scenario& scenario, const TraceData& trace,
                               const ViewerOptions& options = {});

/// The replay page of a plan (the planned timeline, no faults).
std::string render_viewer_html(
    const model::Problem& problem, const model::Plan& plan, const ViewerOptions& options = {},
    const battery::BatteryModel& battery = battery::default_battery_model());

}  // namespace linecrew::viz
