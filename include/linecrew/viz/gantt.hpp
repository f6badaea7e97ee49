#pragma once
/// \file A neutral Gantt chart model: rows of timed bars per UAV. Plans (here) and simulator
/// traces (elsewhere) are turned into a GanttChart; the renderers read nothing else.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"

namespace linecrew::viz {

/// What a bar shows. Work kinds mirror model::TaskKind; the rest are the UAV's other states.
enum class BarKind {
  inspect,   ///< executing an inspect task
  monitor,   ///< executing a monitor task (or a fragment of it)
  deliver,   ///< executing a deliver task
  recharge,  ///< recharging at a station
  wait,      ///< waiting landed (free)
  travel,    ///< flying between places
  hover,     ///< waiting airborne
  tool       ///< picking or dropping a tool at a depot
};

/// Lower-case name of a bar kind ("inspect", ..., "tool"), used in legends and CSS classes.
std::string_view to_string(BarKind kind);

/// One timed bar of a row.
struct GanttBar {
  double start = 0.0;  ///< seconds
  double end = 0.0;    ///< seconds, >= start
  BarKind kind = BarKind::wait;
  std::string label;       ///< short text drawn inside the bar: the action id ("A2") or tool
  std::string task;        ///< task id for work bars, empty otherwise
  int slot = 0;            ///< crew slot for work bars
  bool relay_in = false;   ///< this bar takes over a relay role from another UAV
  bool relay_out = false;  ///< this bar hands its relay role over when it ends
  std::string sync_group;  ///< non-empty: bars of one coalition fragment that start together
  bool operator==(const GanttBar&) const = default;
};

/// One UAV's row.
struct GanttRow {
  std::string uav;
  std::string type;
  std::vector<GanttBar> bars;  ///< in time order
  /// (time, charge) samples, piecewise linear in between; drawn as a sparkline when present.
  std::optional<std::vector<std::pair<double, double>>> charge;
  double capacity = 0.0;  ///< full charge for the sparkline scale (0: use the curve's maximum)
  double reserve = 0.0;   ///< reserve line of the sparkline
  bool operator==(const GanttRow&) const = default;
};

/// A whole chart: rows in display order over the time window [t0, t1].
struct GanttChart {
  std::string title;
  std::vector<GanttRow> rows;
  double t0 = 0.0;
  double t1 = 1.0;
  /// (time, label) ticks on the time axis, e.g. a trace's replans ("v3 task_finished").
  std::vector<std::pair<double, std::string>> markers;
  bool operator==(const GanttChart&) const = default;
};

/// Sets the chart's time axis to [t0, t1] widened to cover every bar (at least one second).
void fit_time_axis(GanttChart& chart, double t0, double t1);

/// The chart of a plan, through check::derive_timeline: per step a travel bar (departure to
/// arrival) when the UAV moves, a hover bar for airborne waits (or a wait bar when it sits
/// landed), a landed wait bar before a just-in-time departure, then the step's own bar.
/// Relay fragments are flagged (relay_in: offset beyond the work already done; relay_out: ends
/// before the task does); execute steps of a crew > 1 task with equal offsets share a
/// sync_group. Rows follow the scenario's UAV order (UAVs without steps get empty rows);
/// UAVs the scenario lacks come last, typed "?".
GanttChart gantt_from_plan(const model::Problem& problem, const model::Plan& plan,
                           const battery::BatteryModel& battery = battery::default_battery_model());

}  // namespace linecrew::viz
