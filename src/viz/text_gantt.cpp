// Plain-text Gantt: one character per time cell, the bar covering most of the cell wins.
#include "linecrew/viz/text_gantt.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "linecrew/io/terminal_text.hpp"
#include "svg_util.hpp"

namespace linecrew::viz {

char gantt_char(BarKind kind) {
  switch (kind) {
    case BarKind::inspect:
      return 'I';
    case BarKind::monitor:
      return 'M';
    case BarKind::deliver:
      return 'D';
    case BarKind::recharge:
      return 'R';
    case BarKind::wait:
      return '.';
    case BarKind::travel:
      return '-';
    case BarKind::hover:
      return '~';
    case BarKind::tool:
      return 'T';
  }
  return '?';
}

namespace {

/// Ties between equally long overlaps go to the more informative kind (work first).
int rank(BarKind kind) {
  switch (kind) {
    case BarKind::inspect:
    case BarKind::monitor:
    case BarKind::deliver:
      return 7;
    case BarKind::recharge:
      return 6;
    case BarKind::tool:
      return 5;
    case BarKind::travel:
      return 4;
    case BarKind::hover:
      return 3;
    case BarKind::wait:
      return 2;
  }
  return 0;
}

}  // namespace

std::string render_gantt_text(const GanttChart& chart, int width) {
  // Row labels as a terminal may show them: ids from files with control characters escaped.
  std::vector<std::string> labels_of_rows;
  std::size_t label_width = 3;
  for (const auto& row : chart.rows) {
    labels_of_rows.push_back(io::terminal_safe(row.uav + (row.type.empty() ? "" : " " + row.type)));
    label_width = std::max(label_width, labels_of_rows.back().size());
  }
  label_width = std::min<std::size_t>(label_width, 28);
  const int cells = std::max(10, width - static_cast<int>(label_width) - 4);
  const double t0 = chart.t0;
  const double t1 = chart.t1 > chart.t0 ? chart.t1 : chart.t0 + 1.0;
  const double dt = (t1 - t0) / cells;
  const std::string pad(label_width + 2, ' ');

  std::string out;
  if (!chart.title.empty()) out += io::terminal_safe(chart.title) + "\n";

  // Ruler: tick marks at nice times, labels left-aligned on their tick when they fit.
  const int max_ticks = std::max(2, cells / 12);
  const double step = detail::time_step(t1 - t0, max_ticks);
  const bool clock = t1 - t0 > 600.0;
  std::string marks(static_cast<std::size_t>(cells), ' ');
  std::string labels(static_cast<std::size_t>(cells) + 2, ' ');
  std::size_t free_from = 0;
  for (const double t : detail::axis_ticks(t0, t1, step, max_ticks)) {
    auto col = static_cast<std::size_t>(std::lround((t - t0) / dt));
    col = std::min(col, static_cast<std::size_t>(cells - 1));
    marks[col] = '|';
    const std::string text = detail::time_label(t, step, clock);
    if (col >= free_from && col + text.size() <= labels.size()) {
      labels.replace(col, text.size(), text);
      free_from = col + text.size() + 1;
    }
  }
  while (!labels.empty() && labels.back() == ' ') labels.pop_back();
  out += pad + " " + labels + "\n";
  out += pad + "+" + marks + "+\n";

  for (std::size_t r = 0; r < chart.rows.size(); ++r) {
    const GanttRow& row = chart.rows[r];
    std::string line(static_cast<std::size_t>(cells), ' ');
    for (int c = 0; c < cells; ++c) {
      const double a = t0 + c * dt;
      const double b = a + dt;
      double best = 0.0;
      int best_rank = -1;
      for (const auto& bar : row.bars) {
        const double overlap = std::min(b, bar.end) - std::max(a, bar.start);
        if (overlap <= 0.0) continue;
        // Overlaps within 1 % of a cell count as equal so ranks decide ties stably.
        if (overlap > best + 0.01 * dt ||
            (overlap >= best - 0.01 * dt && rank(bar.kind) > best_rank)) {
          best = std::max(best, overlap);
          best_rank = rank(bar.kind);
          line[static_cast<std::size_t>(c)] = gantt_char(bar.kind);
        }
      }
    }
    std::string label = labels_of_rows[r];
    if (label.size() > label_width) {
      std::size_t cut = label_width;  // never inside a UTF-8 sequence
      while (cut > 0 && (static_cast<unsigned char>(label[cut]) & 0xc0) == 0x80) --cut;
      label.resize(cut);
    }
    label.resize(label_width, ' ');
    out += label + "  |" + line + "|\n";
  }
  out += pad + "+" + std::string(static_cast<std::size_t>(cells), '-') + "+\n";
  out += pad + " time " + std::string(clock ? "(m:ss)" : "(s)") +
         ", one column = " + detail::num(dt, 2) + " s\n";
  out +=
      "Legend: I inspect  M monitor  D deliver  R recharge  T tool  - travel  ~ hover  "
      ". wait (landed)\n";
  return out;
}

}  // namespace linecrew::viz
