#pragma once
/// \file The Gantt chart as a standalone SVG 1.1 document (the paper's Fig. 3).

#include <string>
#include <string_view>

#include "linecrew/viz/gantt.hpp"

namespace linecrew::viz {

/// Layout knobs of the SVG Gantt chart, in pixels.
struct GanttStyle {
  double width = 1000.0;       ///< total width of the picture
  double label_width = 150.0;  ///< left column with UAV id and type
  double row_height = 26.0;    ///< height of a row's bars
  double row_gap = 10.0;       ///< space between rows
  double spark_height = 18.0;  ///< charge sparkline under a row (when the row has a curve)
  double font_size = 12.0;
  bool legend = true;
  bool charge = true;  ///< draw charge sparklines when rows have them
};

/// The fill of a bar kind in render_gantt_svg: an Okabe–Ito colour ("#0072B2" for inspect,
/// ...) or, for hover, a reference to the SVG's hatch pattern ("url(#lc-hatch)").
std::string_view bar_fill(BarKind kind);

/// Where render_gantt_svg(chart, style) draws time: t at x = x0 + (t - t0) / (t1 - t0) · (x1 - x0)
/// pixels from the picture's left edge.
struct GanttAxis {
  double x0 = 0.0;
  double x1 = 1.0;
  double t0 = 0.0;
  double t1 = 1.0;
  double x(double t) const { return x0 + (t - t0) / (t1 - t0) * (x1 - x0); }
};

/// The time axis render_gantt_svg(chart, style) uses.
GanttAxis gantt_axis(const GanttChart& chart, const GanttStyle& style = {});

/// Render `chart`: one row per UAV (id and type at the left), bars coloured by kind
/// (Okabe–Ito palette) with a legend, action ids inside bars that fit, relay hand-overs as
/// arrows between rows at the cut, synchronised starts as dashed lines spanning the coalition,
/// a time axis with 1/2/5 × 10^k ticks (mm:ss when long) and optional charge sparklines.
/// Output bytes depend only on the inputs (fixed 2-decimal numbers, no locale).
std::string render_gantt_svg(const GanttChart& chart, const GanttStyle& style = {});

}  // namespace linecrew::viz
