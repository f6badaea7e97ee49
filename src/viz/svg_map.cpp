// Top-down SVG map. World x/y are mapped to pixels with north up; everything drawn is
// collected first so the view fits all of it.
#include "linecrew/viz/svg_map.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "linecrew/check/timeline.hpp"
#include "linecrew/model/lowering.hpp"
#include "svg_util.hpp"

namespace linecrew::viz {

using detail::escape;
using detail::num;

MapOverlay paths_from_plan(const model::Problem& problem, const model::Plan& plan,
                           const battery::BatteryModel& battery) {
  MapOverlay overlay;
  overlay.title = problem.scenario.name;
  const auto timelines = check::derive_timeline(problem, plan, battery);
  for (const auto& timeline : timelines) {
    if (!timeline.uav_known || timeline.steps.empty()) continue;
    UavPath path;
    path.uav = timeline.uav;
    path.points.push_back(timeline.steps.front().from);
    for (const auto& step : timeline.steps) {
      if (model::distance(step.at, path.points.back()) > check::kTolerance) {
        path.points.push_back(step.at);
      }
    }
    overlay.paths.push_back(std::move(path));
  }
  return overlay;
}

namespace {

constexpr double kMapMargin = 36.0;
constexpr double kFont = 10.0;

/// World → picture transform (north up).
struct View {
  double min_x = 0, max_y = 0, scale = 1, ox = 0, oy = 0;
  double px(const model::Vec3& p) const { return ox + (p.x() - min_x) * scale; }
  double py(const model::Vec3& p) const { return oy + (max_y - p.y()) * scale; }
  std::string at(const model::Vec3& p) const { return num(px(p)) + "," + num(py(p)); }
};

std::string text(double x, double y, std::string_view content, std::string_view extra = {}) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" +
         (extra.empty() ? std::string() : " " + std::string(extra)) + ">" + escape(content) +
         "</text>\n";
}

// Symbols, centred on (x, y). The legend draws the same ones.
std::string station_glyph(double x, double y) {
  return "<rect class=\"station\" x=\"" + num(x - 6) + "\" y=\"" + num(y - 6) +
         "\" width=\"12\" height=\"12\" fill=\"" + std::string(detail::kYellow) +
         "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
}
std::string depot_glyph(double x, double y) {
  return "<path class=\"depot\" d=\"M" + num(x) + "," + num(y - 7) + " L" + num(x + 7) + "," +
         num(y) + " L" + num(x) + "," + num(y + 7) + " L" + num(x - 7) + "," + num(y) +
         " z\" fill=\"" + std::string(detail::kPurple) +
         "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
}
std::string tower_glyph(double x, double y) {
  return "<circle class=\"tower\" cx=\"" + num(x) + "\" cy=\"" + num(y) +
         "\" r=\"4.5\" fill=\"#FFFFFF\" stroke=\"#333333\" stroke-width=\"1.5\"/>\n";
}
std::string worker_glyph(double x, double y) {
  // Head, body, arms and legs: reads as a person even at small sizes.
  return "<g class=\"worker\" stroke=\"" + std::string(detail::kVermillion) +
         "\" stroke-width=\"1.6\" fill=\"none\" stroke-linecap=\"round\">"
         "<circle cx=\"" +
         num(x) + "\" cy=\"" + num(y - 6) + "\" r=\"2.6\" fill=\"" +
         std::string(detail::kVermillion) +
         "\"/>"
         "<path d=\"M" +
         num(x) + "," + num(y - 3) + " L" + num(x) + "," + num(y + 3) + " M" + num(x - 4) + "," +
         num(y - 1) + " L" + num(x + 4) + "," + num(y - 1) + " M" + num(x - 3.5) + "," +
         num(y + 8) + " L" + num(x) + "," + num(y + 3) + " L" + num(x + 3.5) + "," + num(y + 8) +
         "\"/></g>\n";
}
std::string waypoint_glyph(double x, double y) {
  return "<path class=\"waypoint\" d=\"M" + num(x - 4) + "," + num(y - 4) + " L" + num(x + 4) +
         "," + num(y + 4) + " M" + num(x - 4) + "," + num(y + 4) + " L" + num(x + 4) + "," +
         num(y - 4) + "\" stroke=\"" + std::string(detail::kBlue) +
         "\" stroke-width=\"2\" fill=\"none\"/>\n";
}
std::string viewpoint_glyph(double x, double y) {
  return "<circle class=\"viewpoint\" cx=\"" + num(x) + "\" cy=\"" + num(y) +
         "\" r=\"3\" fill=\"#FFFFFF\" stroke=\"" + std::string(detail::kVermillion) +
         "\" stroke-width=\"1.5\"/>\n";
}
std::string uav_glyph(double x, double y) {
  return "<path class=\"uav-start\" d=\"M" + num(x) + "," + num(y - 6) + " L" + num(x + 5.5) + "," +
         num(y + 4) + " L" + num(x - 5.5) + "," + num(y + 4) +
         " z\" fill=\"#000000\" fill-opacity=\"0.75\" stroke=\"#FFFFFF\" stroke-width=\"0.8\"/>\n";
}

struct Waypoint {
  model::Vec3 p;
  std::string label;  ///< empty: not labelled (later waypoints of one action)
};
struct Viewpoint {
  model::Vec3 p;
  model::Vec3 centre;
  std::string label;
};

/// What render_map_svg draws from the scenario's actions and bare tasks.
struct Marks {
  std::vector<Waypoint> waypoints;
  std::vector<Viewpoint> viewpoints;
};

Marks collect_marks(const model::Scenario& scenario) {
  Marks marks;
  auto add_tasks = [&](const std::vector<model::Task>& tasks) {
    std::string last_action;
    for (const auto& task : tasks) {
      if (task.kind == model::TaskKind::inspect) {
        marks.waypoints.push_back(
            {task.position, task.action_id == last_action ? "" : task.action_id});
        last_action = task.action_id;
      } else if (task.kind == model::TaskKind::monitor) {
        for (std::size_t k = 0; k < task.viewpoints.size(); ++k) {
          marks.viewpoints.push_back(
              {task.viewpoints[k], task.position, k == 0 ? task.action_id : ""});
        }
      }
    }
  };
  for (const auto& action : scenario.actions) {
    try {
      add_tasks(model::lower(action, scenario.world));
    } catch (const std::invalid_argument&) {
      // An action naming an unknown worker has no place to draw; the validator reports it.
    }
  }
  add_tasks(scenario.tasks);
  return marks;
}

/// The view fitting everything drawn (and the overlay's extent), padded, scaled to the width.
MapFrame fit_frame(const model::Scenario& scenario, const Marks& marks, const MapOverlay& overlay) {
  const auto& world = scenario.world;
  std::vector<model::Vec3> points;
  for (const auto& s : world.stations) points.push_back(s.position);
  for (const auto& d : world.depots) points.push_back(d.position);
  for (const auto& w : world.workers) points.push_back(w.position);
  for (const auto& t : world.towers) points.push_back(t.position);
  for (const auto& u : scenario.uavs) points.push_back(u.start_position);
  for (const auto& w : marks.waypoints) points.push_back(w.p);
  for (const auto& v : marks.viewpoints) points.push_back(v.p);
  for (const auto& path : overlay.paths)
    points.insert(points.end(), path.points.begin(), path.points.end());
  points.insert(points.end(), overlay.extent.begin(), overlay.extent.end());
  if (points.empty()) points.push_back(model::Vec3::Zero());

  double min_x = points[0].x(), max_x = min_x, min_y = points[0].y(), max_y = min_y;
  for (const auto& p : points) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  // Pad by 8 % (at least 5 m) so symbols and labels at the edge stay inside.
  const double pad = std::max(5.0, 0.08 * std::max(max_x - min_x, max_y - min_y));
  min_x -= pad;
  max_x += pad;
  min_y -= pad;
  max_y += pad;

  const double width = std::max(300.0, overlay.width);
  const double map_w = width - 2 * kMapMargin;
  const double dx = max_x - min_x, dy = max_y - min_y;
  const double scale = std::min(map_w / dx, 1.3 * map_w / dy);
  const double title_h = 30;
  MapFrame f;
  f.min_x = min_x;
  f.max_x = max_x;
  f.min_y = min_y;
  f.max_y = max_y;
  f.scale = scale;
  f.ox = kMapMargin + (map_w - dx * scale) / 2;
  f.oy = kMapMargin + title_h;
  f.frame_width = dx * scale;
  f.frame_height = dy * scale;
  return f;
}

}  // namespace

MapFrame map_frame(const model::Scenario& scenario, const MapOverlay& overlay) {
  return fit_frame(scenario, collect_marks(scenario), overlay);
}

std::string render_map_svg(const model::Scenario& scenario, const MapOverlay& overlay) {
  const auto& world = scenario.world;
  const Marks marks = collect_marks(scenario);
  const auto& waypoints = marks.waypoints;
  const auto& viewpoints = marks.viewpoints;
  const MapFrame frame = fit_frame(scenario, marks, overlay);
  const double width = std::max(300.0, overlay.width);
  const double scale = frame.scale;
  const double min_x = frame.min_x, max_x = frame.max_x, min_y = frame.min_y, max_y = frame.max_y;
  const double dx = max_x - min_x, dy = max_y - min_y;
  const double map_h = frame.frame_height;
  View v;
  v.min_x = min_x;
  v.max_y = max_y;
  v.scale = scale;
  v.ox = frame.ox;
  v.oy = frame.oy;

  std::string body;
  const std::string title = overlay.title.empty() ? scenario.name : overlay.title;
  body += text(kMapMargin, kMapMargin + 4, title,
               "class=\"title\" font-size=\"16\" font-weight=\"bold\"");
  const double fx = v.ox, fy = v.oy, fw = dx * scale, fh = map_h;
  body += "<rect class=\"frame\" x=\"" + num(fx) + "\" y=\"" + num(fy) + "\" width=\"" + num(fw) +
          "\" height=\"" + num(fh) +
          "\" fill=\"#FBFBF8\" stroke=\"#999999\" stroke-width=\"1\"/>\n";

  // Grid every nice step, faint, so distances can be read off anywhere.
  const double grid = detail::nice_step(std::max(dx, dy), 8);
  body += "<g class=\"grid\" stroke=\"#E6E6E6\" stroke-width=\"0.75\">\n";
  for (const double gx : detail::axis_ticks(min_x, max_x, grid, 8)) {
    const double x = v.px(model::Vec3(gx, 0, 0));
    body += "<line x1=\"" + num(x) + "\" y1=\"" + num(fy) + "\" x2=\"" + num(x) + "\" y2=\"" +
            num(fy + fh) + "\"/>\n";
  }
  for (const double gy : detail::axis_ticks(min_y, max_y, grid, 8)) {
    const double y = v.py(model::Vec3(0, gy, 0));
    body += "<line x1=\"" + num(fx) + "\" y1=\"" + num(y) + "\" x2=\"" + num(fx + fw) + "\" y2=\"" +
            num(y) + "\"/>\n";
  }
  body += "</g>\n";

  // Wires under everything.
  std::map<std::string, model::Vec3> tower_at;
  for (const auto& t : world.towers) tower_at.emplace(t.id, t.position);
  body += "<g class=\"wires\" stroke=\"#333333\" stroke-width=\"1.5\">\n";
  for (const auto& wire : world.wires) {
    const auto a = tower_at.find(wire.from_tower);
    const auto b = tower_at.find(wire.to_tower);
    if (a == tower_at.end() || b == tower_at.end()) continue;
    body += "<line x1=\"" + num(v.px(a->second)) + "\" y1=\"" + num(v.py(a->second)) + "\" x2=\"" +
            num(v.px(b->second)) + "\" y2=\"" + num(v.py(b->second)) + "\"/>\n";
  }
  body += "</g>\n";

  // Standoff circles around monitored workers.
  for (const auto& vp : viewpoints) {
    if (vp.label.empty()) continue;
    const double r = std::hypot(vp.p.x() - vp.centre.x(), vp.p.y() - vp.centre.y()) * scale;
    body += "<circle class=\"standoff\" cx=\"" + num(v.px(vp.centre)) + "\" cy=\"" +
            num(v.py(vp.centre)) + "\" r=\"" + num(r) + "\" fill=\"none\" stroke=\"" +
            std::string(detail::kVermillion) +
            "\" stroke-width=\"0.75\" stroke-dasharray=\"3,2\"/>\n";
  }

  // Paths, each nudged sideways a little so coinciding legs of different UAVs stay visible.
  body += "<defs>\n";
  for (std::size_t i = 0; i < overlay.paths.size(); ++i) {
    const std::string colour = overlay.paths[i].colour.empty() ? std::string(detail::path_colour(i))
                                                               : overlay.paths[i].colour;
    body += "<marker id=\"lc-path-" + std::to_string(i) +
            "\" viewBox=\"0 0 10 10\" refX=\"5\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" "
            "orient=\"auto\"><path d=\"M0,1 L10,5 L0,9 z\" fill=\"" +
            escape(colour) + "\"/></marker>\n";
  }
  body += "</defs>\n";
  for (std::size_t i = 0; i < overlay.paths.size(); ++i) {
    const auto& path = overlay.paths[i];
    if (path.points.size() < 2) continue;
    const std::string colour =
        path.colour.empty() ? std::string(detail::path_colour(i)) : path.colour;
    const double nudge = (static_cast<double>(i) - (overlay.paths.size() - 1) / 2.0) * 2.5;
    std::string pts;
    for (const auto& p : path.points) {
      if (!pts.empty()) pts += " ";
      pts += num(v.px(p) + nudge) + "," + num(v.py(p) + nudge);
    }
    body += "<polyline class=\"path\" points=\"" + pts + "\" fill=\"none\" stroke=\"" +
            escape(colour) +
            "\" stroke-width=\"2\" stroke-opacity=\"0.85\" stroke-linejoin=\"round\" "
            "marker-mid=\"url(#lc-path-" +
            std::to_string(i) + ")\" marker-end=\"url(#lc-path-" + std::to_string(i) +
            ")\"><title>" + escape(path.uav) + "</title></polyline>\n";
  }

  // Symbols and their labels. A label that would leave the frame on the right goes to the
  // symbol's left instead.
  const std::string label_style = "font-size=\"" + num(kFont) + "\"";
  auto label = [&](double x, double y, double dx_right, std::string_view content,
                   const std::string& style) {
    if (x + dx_right + detail::text_width(content, kFont) > fx + fw - 2) {
      return text(x - dx_right, y, content, style + " text-anchor=\"end\"");
    }
    return text(x + dx_right, y, content, style);
  };
  for (const auto& t : world.towers) {
    body += tower_glyph(v.px(t.position), v.py(t.position));
    body +=
        label(v.px(t.position), v.py(t.position) - 6, 6, t.id, label_style + " fill=\"#555555\"");
  }
  for (const auto& w : waypoints) {
    body += waypoint_glyph(v.px(w.p), v.py(w.p));
    if (!w.label.empty()) {
      body += label(v.px(w.p), v.py(w.p) + 13, 6, w.label,
                    label_style + " fill=\"" + std::string(detail::kBlue) + "\"");
    }
  }
  for (const auto& vp : viewpoints) {
    body += viewpoint_glyph(v.px(vp.p), v.py(vp.p));
    if (!vp.label.empty()) {
      const double r = std::hypot(vp.p.x() - vp.centre.x(), vp.p.y() - vp.centre.y()) * scale;
      body += text(v.px(vp.centre) + r * 0.72 + 4, v.py(vp.centre) - r * 0.72 - 3, vp.label,
                   label_style + " fill=\"" + std::string(detail::kVermillion) + "\"");
    }
  }
  for (const auto& s : world.stations) {
    body += station_glyph(v.px(s.position), v.py(s.position));
    body += label(v.px(s.position), v.py(s.position) - 7, 8, s.id,
                  label_style + " font-weight=\"bold\"");
  }
  for (const auto& d : world.depots) {
    body += depot_glyph(v.px(d.position), v.py(d.position));
    std::string tools;
    for (const auto& tool : d.tools) tools += (tools.empty() ? "" : ", ") + tool;
    body += label(v.px(d.position), v.py(d.position) - 6, 9,
                  d.id + (tools.empty() ? "" : ": " + tools), label_style);
  }
  for (const auto& w : world.workers) {
    if (!overlay.workers) break;
    body += worker_glyph(v.px(w.position), v.py(w.position));
    body += label(v.px(w.position), v.py(w.position) + 12, 7, w.id,
                  label_style + " font-weight=\"bold\"");
  }
  // UAVs sharing a start spot (typically their home station) get one label.
  std::vector<std::pair<model::Vec3, std::string>> starts;
  for (const auto& u : scenario.uavs) {
    auto it = std::find_if(starts.begin(), starts.end(), [&](const auto& s) {
      return model::distance(s.first, u.start_position) < 1e-6;
    });
    if (it == starts.end())
      starts.emplace_back(u.start_position, u.id);
    else
      it->second += ", " + u.id;
  }
  for (const auto& [p, ids] : starts) {
    body += uav_glyph(v.px(p) - 10, v.py(p) + 10);
    body += text(v.px(p) - 10, v.py(p) + 24, ids, label_style + " text-anchor=\"middle\"");
  }

  // Scale bar (bottom left, about a fifth of the frame) and north arrow (top right).
  const double bar_m = detail::nice_step(dx / 6.0, 1);
  const double bar_px = bar_m * scale;
  const double sx = fx + 12, sy = fy + fh - 14;
  body += "<g class=\"scale\">\n<rect x=\"" + num(sx - 4) + "\" y=\"" + num(sy - 16) +
          "\" width=\"" + num(bar_px + 8) +
          "\" height=\"24\" fill=\"#FFFFFF\" fill-opacity=\"0.8\"/>\n";
  body += "<path d=\"M" + num(sx) + "," + num(sy - 4) + " L" + num(sx) + "," + num(sy) + " L" +
          num(sx + bar_px) + "," + num(sy) + " L" + num(sx + bar_px) + "," + num(sy - 4) +
          "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
  body += text(sx + bar_px / 2, sy - 6, num(bar_m, bar_m >= 1 ? 0 : 1) + " m",
               label_style + " text-anchor=\"middle\"");
  body += "</g>\n";
  const double nx = fx + fw - 18, ny = fy + 12;
  body += "<g class=\"north\"><path d=\"M" + num(nx) + "," + num(ny) + " L" + num(nx + 6) + "," +
          num(ny + 18) + " L" + num(nx) + "," + num(ny + 14) + " L" + num(nx - 6) + "," +
          num(ny + 18) + " z\" fill=\"#000000\"/>" +
          text(nx, ny + 30, "N", "font-size=\"11\" font-weight=\"bold\" text-anchor=\"middle\"") +
          "</g>\n";

  // Legend under the frame.
  double lx = kMapMargin, ly = fy + fh + 22;
  // Glyphs are made after wrapping so each swatch sits with its name.
  auto item = [&](const std::function<std::string(double, double)>& glyph, std::string_view name) {
    const double w = 24 + detail::text_width(name, kFont + 1) + 14;
    if (lx + w > width - kMapMargin && lx > kMapMargin) {
      lx = kMapMargin;
      ly += 20;
    }
    body += glyph(lx + 4, ly);
    body += text(lx + 14, ly + 4, name, "font-size=\"" + num(kFont + 1) + "\"");
    lx += w;
  };
  body += "<g class=\"legend\">\n";
  item(station_glyph, "station");
  item(depot_glyph, "tool depot");
  if (!world.towers.empty()) item(tower_glyph, "tower / wire");
  item(worker_glyph, "worker");
  item(waypoint_glyph, "inspection waypoint");
  item(viewpoint_glyph, "monitor viewpoint");
  item(uav_glyph, "UAV start");
  for (std::size_t i = 0; i < overlay.paths.size(); ++i) {
    const std::string colour = overlay.paths[i].colour.empty() ? std::string(detail::path_colour(i))
                                                               : overlay.paths[i].colour;
    item(
        [&](double x, double y) {
          return "<line x1=\"" + num(x - 8) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 6) +
                 "\" y2=\"" + num(y) + "\" stroke=\"" + escape(colour) +
                 "\" stroke-width=\"2.5\"/>\n";
        },
        "path " + overlay.paths[i].uav);
  }
  body += "</g>\n";
  const double height = ly + 20 + kMapMargin / 2;

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) +
         "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out += "<title>" + escape(title) + "</title>\n";
  out += "<rect class=\"background\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" fill=\"#FFFFFF\"/>\n";
  out += body;
  out += "</svg>\n";
  return out;
}

}  // namespace linecrew::viz
