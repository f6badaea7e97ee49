#pragma once
/// \file A top-down SVG map of a scenario, optionally with UAV paths.

#include <string>
#include <vector>

#include "linecrew/battery/battery_model.hpp"
#include "linecrew/model/geometry.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"

namespace linecrew::viz {

/// The places one UAV visits, in order (x/y are drawn, z is ignored).
struct UavPath {
  std::string uav;
  std::vector<model::Vec3> points;
  std::string colour;  ///< CSS colour; empty picks one from the palette by path index
};

/// What is drawn over the scenario's map.
struct MapOverlay {
  std::string title;  ///< empty: the scenario's name
  std::vector<UavPath> paths;
  double width = 900.0;  ///< picture width in pixels (height follows the site's aspect)
  /// Extra places the view must contain without drawing anything there (e.g. every position a
  /// replay will show).
  std::vector<model::Vec3> extent;
  bool workers = true;  ///< draw workers at their scenario positions (a replay draws its own)
};

/// How render_map_svg places the world in its picture (north up): a world point (x, y) is drawn
/// at (ox + (x - min_x)·scale, oy + (max_y - y)·scale); the site frame is the rectangle
/// [ox, ox + frame_width] × [oy, oy + frame_height].
struct MapFrame {
  double min_x = 0.0;  ///< world bounds shown (metres), padded around everything drawn
  double max_x = 0.0;
  double min_y = 0.0;
  double max_y = 0.0;
  double scale = 1.0;  ///< pixels per metre
  double ox = 0.0;
  double oy = 0.0;
  double frame_width = 0.0;
  double frame_height = 0.0;
};

/// The frame render_map_svg(scenario, overlay) draws in.
MapFrame map_frame(const model::Scenario& scenario, const MapOverlay& overlay = {});

/// The paths of a plan: each UAV's start, then the place of every step (from derive_timeline),
/// consecutive duplicates removed.
MapOverlay paths_from_plan(const model::Problem& problem, const model::Plan& plan,
                           const battery::BatteryModel& battery = battery::default_battery_model());

/// Render the scenario from above, north up, scaled to fit: stations (squares), depots
/// (diamonds with tool names), towers (circles) and wires, workers (person glyphs), inspection
/// waypoints (crosses labelled by action), monitor viewpoints, UAV start positions
/// (triangles), the overlay's paths, a scale bar, a north arrow and a legend.
/// Deterministic bytes, like render_gantt_svg.
std::string render_map_svg(const model::Scenario& scenario, const MapOverlay& overlay = {});

}  // namespace linecrew::viz
