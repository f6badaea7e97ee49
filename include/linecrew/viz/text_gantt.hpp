#pragma once
/// \file The Gantt chart as plain ASCII for terminals.

#include <string>

#include "linecrew/viz/gantt.hpp"

namespace linecrew::viz {

/// Render `chart` in about `width` columns: a title, a time ruler, one line per UAV with one
/// character per time cell (I inspect, M monitor, D deliver, R recharge, T tool, - travel,
/// ~ hover, . wait landed, space idle), and a legend. The bar covering most of a cell wins.
std::string render_gantt_text(const GanttChart& chart, int width = 100);

/// The character render_gantt_text uses for a bar kind.
char gantt_char(BarKind kind);

}  // namespace linecrew::viz
