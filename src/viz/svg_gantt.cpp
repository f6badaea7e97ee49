// The SVG Gantt chart. Layout is computed top to bottom in one pass; every number goes through
// detail::num so the bytes are stable across runs and locales.
#include "linecrew/viz/svg_gantt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "svg_util.hpp"

namespace linecrew::viz {

using detail::escape;
using detail::num;

std::string_view bar_fill(BarKind kind) {
  switch (kind) {
    case BarKind::inspect:
      return detail::kBlue;
    case BarKind::monitor:
      return detail::kVermillion;
    case BarKind::deliver:
      return detail::kGreen;
    case BarKind::recharge:
      return detail::kYellow;
    case BarKind::wait:
      return "#D9D9D9";
    case BarKind::travel:
      return "#595959";
    case BarKind::hover:
      return "url(#lc-hatch)";
    case BarKind::tool:
      return detail::kPurple;
  }
  return "#FFFFFF";
}

namespace {

constexpr double kMargin = 16.0;
constexpr double kRightMargin = 24.0;

/// Bar height as a share of the row: work fills it, states around work are slimmer so the
/// work stands out.
double height_share(BarKind kind) {
  switch (kind) {
    case BarKind::travel:
      return 0.3;
    case BarKind::wait:
    case BarKind::hover:
      return 0.6;
    default:
      return 1.0;
  }
}

bool labelled(BarKind kind) {
  return height_share(kind) >= 1.0;
}

/// Dark fills take white text, light ones black.
std::string_view text_colour(BarKind kind) {
  switch (kind) {
    case BarKind::inspect:
    case BarKind::monitor:
    case BarKind::deliver:
      return "#FFFFFF";
    default:
      return "#000000";
  }
}

constexpr BarKind kAllKinds[] = {BarKind::inspect,  BarKind::monitor, BarKind::deliver,
                                 BarKind::recharge, BarKind::tool,    BarKind::travel,
                                 BarKind::hover,    BarKind::wait};

std::string_view legend_name(BarKind kind) {
  switch (kind) {
    case BarKind::wait:
      return "wait (landed)";
    case BarKind::hover:
      return "hover (airborne wait)";
    case BarKind::tool:
      return "pick/drop tool";
    default:
      return to_string(kind);
  }
}

}  // namespace

GanttAxis gantt_axis(const GanttChart& chart, const GanttStyle& style) {
  const double width = std::max(style.width, style.label_width + 200.0);
  GanttAxis axis;
  axis.x0 = style.label_width;
  axis.x1 = width - kRightMargin;
  axis.t0 = chart.t0;
  axis.t1 = chart.t1 > chart.t0 ? chart.t1 : chart.t0 + 1.0;
  return axis;
}

std::string render_gantt_svg(const GanttChart& chart, const GanttStyle& style) {
  const double width = std::max(style.width, style.label_width + 200.0);
  const double fs = style.font_size;
  const GanttAxis L = gantt_axis(chart, style);

  std::string body;
  double y = kMargin;

  // Title.
  if (!chart.title.empty()) {
    body += "<text class=\"title\" x=\"" + num(kMargin) + "\" y=\"" + num(y + fs + 2) +
            "\" font-size=\"" + num(fs + 4) + "\" font-weight=\"bold\">" + escape(chart.title) +
            "</text>\n";
    y += fs + 12;
  }

  const bool any_charge =
      style.charge && std::any_of(chart.rows.begin(), chart.rows.end(),
                                  [](const GanttRow& r) { return r.charge.has_value(); });

  // Legend: swatches wrapped over as many lines as the width needs.
  if (style.legend) {
    const double lfs = fs - 1;
    double lx = kMargin;
    double ly = y + 6;
    auto advance = [&](double item_width) {
      if (lx + item_width > width - kMargin && lx > kMargin) {
        lx = kMargin;
        ly += lfs + 10;
      }
    };
    body += "<g class=\"legend\">\n";
    for (const BarKind kind : kAllKinds) {
      const std::string name(legend_name(kind));
      const double item = 22 + 0.9 * detail::text_width(name, lfs) + 12;
      advance(item);
      const double h = 12 * std::max(0.45, height_share(kind));
      body += "<rect class=\"legend-swatch\" x=\"" + num(lx) + "\" y=\"" + num(ly + 6 - h / 2) +
              "\" width=\"18\" height=\"" + num(h) + "\" fill=\"" + std::string(bar_fill(kind)) +
              "\" stroke=\"#666666\" stroke-width=\"0.5\"/>\n";
      body += "<text x=\"" + num(lx + 22) + "\" y=\"" + num(ly + 10) + "\" font-size=\"" +
              num(lfs) + "\">" + escape(name) + "</text>\n";
      lx += item;
    }
    auto extra = [&](std::string_view name, const std::string& glyph) {
      const double item = 22 + 0.9 * detail::text_width(name, lfs) + 12;
      advance(item);
      std::string g = glyph;
      // Glyphs are written relative to (0,0); place them at the cursor.
      body += "<g transform=\"translate(" + num(lx) + "," + num(ly) + ")\">" + g + "</g>\n";
      body += "<text x=\"" + num(lx + 22) + "\" y=\"" + num(ly + 10) + "\" font-size=\"" +
              num(lfs) + "\">" + escape(name) + "</text>\n";
      lx += item;
    };
    extra("relay hand-over",
          "<line x1=\"9\" y1=\"0\" x2=\"9\" y2=\"9\" stroke=\"#000000\" stroke-width=\"1.5\" "
          "marker-end=\"url(#lc-arrow)\"/>");
    extra("synchronised start",
          "<line x1=\"9\" y1=\"-1\" x2=\"9\" y2=\"13\" stroke=\"#000000\" stroke-width=\"1.2\" "
          "stroke-dasharray=\"3,2\"/>");
    if (any_charge) {
      extra("charge (reserve dashed)",
            "<polyline points=\"0,10 6,4 12,8 18,2\" fill=\"none\" stroke=\"#333333\" "
            "stroke-width=\"1.2\"/>");
    }
    body += "</g>\n";
    y = ly + lfs + 16;
  }

  // Row geometry first: connectors and sync lines need every row's position.
  struct RowBox {
    double top, bar_mid, bottom;
  };
  std::vector<RowBox> boxes;
  // Markers (replans) get a band of labels above the rows.
  const double marker_label_y = y + fs - 2;
  if (!chart.markers.empty()) y += fs + 6;
  const double rows_top = y;
  for (const auto& row : chart.rows) {
    const double spark = any_charge && row.charge ? style.spark_height + 3 : 0.0;
    RowBox box{y, y + style.row_height / 2, y + style.row_height + spark};
    boxes.push_back(box);
    y = box.bottom + style.row_gap;
  }
  const double rows_bottom = chart.rows.empty() ? rows_top + style.row_height : y - style.row_gap;

  // Axis ticks (also drawn as a faint grid behind the bars).
  const double span = L.t1 - L.t0;
  const int max_ticks = std::max(2, static_cast<int>((L.x1 - L.x0) / 70.0));
  const double step = detail::time_step(span, max_ticks);
  const bool clock = span > 600.0;
  const std::vector<double> ticks = detail::axis_ticks(L.t0, L.t1, step, max_ticks);

  // Row backgrounds and labels.
  for (std::size_t i = 0; i < chart.rows.size(); ++i) {
    const auto& row = chart.rows[i];
    const auto& box = boxes[i];
    if (i % 2 == 0) {
      body += "<rect class=\"row-bg\" x=\"" + num(kMargin / 2) + "\" y=\"" +
              num(box.top - style.row_gap / 2) + "\" width=\"" + num(width - kMargin) +
              "\" height=\"" + num(box.bottom - box.top + style.row_gap) +
              "\" fill=\"#F4F4F4\"/>\n";
    }
    body += "<text class=\"uav\" x=\"" + num(kMargin) + "\" y=\"" + num(box.bar_mid - 1) +
            "\" font-size=\"" + num(fs) + "\" font-weight=\"bold\">" + escape(row.uav) +
            "</text>\n";
    body += "<text class=\"type\" x=\"" + num(kMargin) + "\" y=\"" + num(box.bar_mid + fs - 1) +
            "\" font-size=\"" + num(fs - 2) + "\" fill=\"#555555\">" + escape(row.type) +
            "</text>\n";
  }
  body += "<g class=\"grid\" stroke=\"#CCCCCC\" stroke-width=\"0.5\">\n";
  for (const double t : ticks) {
    body += "<line x1=\"" + num(L.x(t)) + "\" y1=\"" + num(rows_top - 4) + "\" x2=\"" +
            num(L.x(t)) + "\" y2=\"" + num(rows_bottom + 4) + "\"/>\n";
  }
  body += "</g>\n";

  // Bars, labels and sparklines.
  for (std::size_t i = 0; i < chart.rows.size(); ++i) {
    const auto& row = chart.rows[i];
    const auto& box = boxes[i];
    body += "<g class=\"row\">\n";
    for (const auto& bar : row.bars) {
      const double xa = L.x(std::max(bar.start, L.t0));
      const double xb = L.x(std::min(bar.end, L.t1));
      const double w = std::max(0.5, xb - xa);
      const double h = style.row_height * height_share(bar.kind);
      const double top = box.bar_mid - h / 2;
      const bool work = labelled(bar.kind);
      body += "<rect class=\"bar " + std::string(to_string(bar.kind)) + "\" x=\"" + num(xa) +
              "\" y=\"" + num(top) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
              "\" fill=\"" + std::string(bar_fill(bar.kind)) + "\"";
      if (work) body += " stroke=\"#FFFFFF\" stroke-width=\"0.75\"";
      // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "lit" + std::string here.
      body += "><title>";
      body += escape(row.uav);
      body += ": ";
      body += to_string(bar.kind);
      if (!bar.task.empty()) {
        body += ' ';
        body += escape(bar.task);
        body += " slot ";
        body += std::to_string(bar.slot);
      } else if (!bar.label.empty()) {
        body += ' ';
        body += escape(bar.label);
      }
      body += ", ";
      body += num(bar.start);
      body += " - ";
      body += num(bar.end);
      body += " s";
      if (bar.relay_in) body += ", takes over";
      if (bar.relay_out) body += ", hands over";
      body += "</title></rect>\n";
      if (work && !bar.label.empty() && detail::text_width(bar.label, fs - 1) + 6 <= w) {
        body += "<text class=\"label\" x=\"" + num(xa + w / 2) + "\" y=\"" +
                num(box.bar_mid + (fs - 1) * 0.36) + "\" font-size=\"" + num(fs - 1) +
                "\" text-anchor=\"middle\" fill=\"" + std::string(text_colour(bar.kind)) + "\">" +
                escape(bar.label) + "</text>\n";
      }
    }
    if (any_charge && row.charge && row.charge->size() >= 2) {
      double cap = row.capacity;
      for (const auto& [t, c] : *row.charge) cap = std::max(cap, c);
      if (cap <= 0) cap = 1;
      const double sy0 = box.top + style.row_height + 3;
      auto sy = [&](double c) {
        return sy0 + style.spark_height * (1.0 - std::clamp(c / cap, 0.0, 1.0));
      };
      body += "<g class=\"charge\">\n";
      body += "<line x1=\"" + num(L.x0) + "\" y1=\"" + num(sy(0)) + "\" x2=\"" + num(L.x1) +
              "\" y2=\"" + num(sy(0)) + "\" stroke=\"#BBBBBB\" stroke-width=\"0.5\"/>\n";
      if (row.reserve > 0) {
        body += "<line x1=\"" + num(L.x0) + "\" y1=\"" + num(sy(row.reserve)) + "\" x2=\"" +
                num(L.x1) + "\" y2=\"" + num(sy(row.reserve)) + "\" stroke=\"" +
                std::string(detail::kVermillion) +
                "\" stroke-width=\"0.75\" stroke-dasharray=\"3,2\"/>\n";
      }
      body += "<polyline points=\"";
      bool first = true;
      for (const auto& [t, c] : *row.charge) {
        const double tc = std::clamp(t, L.t0, L.t1);
        if (!first) body += " ";
        first = false;
        body += num(L.x(tc)) + "," + num(sy(c));
      }
      body += "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1.2\"/>\n</g>\n";
    }
    body += "</g>\n";
  }

  // Synchronised starts: a dashed line over the coalition's rows at the common start.
  std::map<std::string, std::pair<double, std::set<std::size_t>>> groups;
  for (std::size_t i = 0; i < chart.rows.size(); ++i) {
    for (const auto& bar : chart.rows[i].bars) {
      if (bar.sync_group.empty()) continue;
      auto [it, fresh] = groups.try_emplace(bar.sync_group, bar.start, std::set<std::size_t>{});
      it->second.first = std::min(it->second.first, bar.start);
      it->second.second.insert(i);
    }
  }
  body += "<g class=\"sync\">\n";
  for (const auto& [name, group] : groups) {
    if (group.second.size() < 2) continue;
    const double x = L.x(group.first);
    const auto& top = boxes[*group.second.begin()];
    const auto& bottom = boxes[*group.second.rbegin()];
    body += "<line x1=\"" + num(x) + "\" y1=\"" + num(top.bar_mid - style.row_height / 2 - 5) +
            "\" x2=\"" + num(x) + "\" y2=\"" + num(bottom.bar_mid + style.row_height / 2 + 5) +
            "\" stroke=\"#000000\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\"><title>" +
            escape(name) + " starts together</title></line>\n";
  }
  body += "</g>\n";

  // Relay hand-overs: an arrow from the leaving UAV's row to the one taking over, at the cut.
  body += "<g class=\"relay\">\n";
  for (std::size_t i = 0; i < chart.rows.size(); ++i) {
    for (const auto& bar : chart.rows[i].bars) {
      if (!bar.relay_in) continue;
      const double x = L.x(bar.start);
      // The bar ending at the cut (exactly, as in plans; or a hand-over ending near it, as in
      // sampled traces).
      std::optional<std::size_t> from;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < chart.rows.size(); ++j) {
        if (j == i) continue;
        for (const auto& other : chart.rows[j].bars) {
          if (other.task != bar.task || other.slot != bar.slot) continue;
          const double d = std::fabs(other.end - bar.start);
          if ((d <= 1e-3 || (other.relay_out && d <= 5.0)) && d < best) {
            best = d;
            from = j;
          }
        }
      }
      const double half = style.row_height / 2;
      if (from) {
        const bool down = *from < i;
        const double ya = boxes[*from].bar_mid + (down ? half * 0.2 : -half * 0.2);
        const double yb = boxes[i].bar_mid + (down ? -half - 1 : half + 1);
        body += "<line class=\"handover\" x1=\"" + num(x) + "\" y1=\"" + num(ya) + "\" x2=\"" +
                num(x) + "\" y2=\"" + num(yb) +
                "\" stroke=\"#000000\" stroke-width=\"1.5\" marker-end=\"url(#lc-arrow)\"/>\n";
        body +=
            "<circle cx=\"" + num(x) + "\" cy=\"" + num(ya) + "\" r=\"2.5\" fill=\"#000000\"/>\n";
      } else {
        // The hand-over came from outside the chart (e.g. work done before the plan started).
        body += "<path class=\"handover\" d=\"M" + num(x) + "," + num(boxes[i].bar_mid - half - 7) +
                " l-4,-6 h8 z\" fill=\"#000000\"/>\n";
      }
    }
  }
  body += "</g>\n";

  // Markers: thin labelled ticks over the rows; labels that would overlap the previous one are
  // left to the tooltip.
  const double axis_y = rows_bottom + 8;
  if (!chart.markers.empty()) {
    body += "<g class=\"markers\" font-size=\"" + num(fs - 3) + "\" fill=\"" +
            std::string(detail::kVermillion) + "\">\n";
    double free_x = -std::numeric_limits<double>::infinity();
    for (const auto& [t, label] : chart.markers) {
      if (t < L.t0 - 1e-9 || t > L.t1 + 1e-9) continue;
      const double x = L.x(t);
      body += "<line class=\"marker\" x1=\"" + num(x) + "\" y1=\"" + num(rows_top - 4) +
              "\" x2=\"" + num(x) + "\" y2=\"" + num(axis_y) + "\" stroke=\"" +
              std::string(detail::kVermillion) +
              "\" stroke-width=\"0.6\" stroke-opacity=\"0.7\"><title>";
      body += escape(label);
      body += " at ";
      body += num(t);
      body += " s</title></line>\n";
      const double w = detail::text_width(label, fs - 3);
      if (x >= free_x && x + w <= width - kMargin / 2) {
        body += "<text x=\"" + num(x) + "\" y=\"" + num(marker_label_y) + "\">" + escape(label) +
                "</text>\n";
        free_x = x + w + 4;
      }
    }
    body += "</g>\n";
  }

  // Time axis.
  body += "<g class=\"axis\" font-size=\"" + num(fs - 1) + "\">\n";
  body += "<line x1=\"" + num(L.x0) + "\" y1=\"" + num(axis_y) + "\" x2=\"" + num(L.x1) +
          "\" y2=\"" + num(axis_y) + "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
  for (const double t : ticks) {
    body += "<line x1=\"" + num(L.x(t)) + "\" y1=\"" + num(axis_y) + "\" x2=\"" + num(L.x(t)) +
            "\" y2=\"" + num(axis_y + 5) + "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
    body += "<text x=\"" + num(L.x(t)) + "\" y=\"" + num(axis_y + 7 + fs) +
            "\" text-anchor=\"middle\">" + escape(detail::time_label(t, step, clock)) + "</text>\n";
  }
  body += "<text x=\"" + num(L.x1) + "\" y=\"" + num(axis_y + 2 * fs + 12) +
          "\" text-anchor=\"end\" fill=\"#555555\">" +
          std::string(clock ? "time (m:ss)" : "time (s)") + "</text>\n";
  body += "</g>\n";
  const double height = axis_y + 2 * fs + 12 + kMargin;

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) +
         "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out += "<title>" + escape(chart.title) + "</title>\n";
  out +=
      "<defs>\n"
      "<pattern id=\"lc-hatch\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">"
      "<rect width=\"6\" height=\"6\" fill=\"#F2F2F2\"/>"
      "<path d=\"M0,6 L6,0 M-1,1 L1,-1 M5,7 L7,5\" stroke=\"#8C8C8C\" stroke-width=\"1\"/>"
      "</pattern>\n"
      "<marker id=\"lc-arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
      "markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#000000\"/>"
      "</marker>\n"
      "</defs>\n";
  out += "<rect class=\"background\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" fill=\"#FFFFFF\"/>\n";
  out += body;
  out += "</svg>\n";
  return out;
}

}  // namespace linecrew::viz
