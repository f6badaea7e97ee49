// Viewer data building blocks shared by traces and plans (see viewer_tracks.hpp).
#include "viewer_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "svg_util.hpp"

namespace linecrew::viz::detail {

using nlohmann::json;

double rounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(value * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

template <std::size_t D>
std::vector<std::size_t> simplify(const Track<D>& track, const std::array<double, D>& tolerance) {
  const std::size_t n = track.t.size();
  std::vector<std::size_t> keep;
  if (n == 0) return keep;
  keep.push_back(0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, D> lo{}, hi{};
  std::size_t anchor = 0;
  auto reset = [&] {
    lo.fill(-kInf);
    hi.fill(kInf);
  };
  auto narrow = [&](std::size_t i) {
    const double dt = track.t[i] - track.t[anchor];
    for (std::size_t d = 0; d < D; ++d) {
      const double base = track.v[anchor][d];
      lo[d] = std::max(lo[d], (track.v[i][d] - tolerance[d] - base) / dt);
      hi[d] = std::min(hi[d], (track.v[i][d] + tolerance[d] - base) / dt);
    }
  };
  reset();
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = track.t[i] - track.t[anchor];
    bool inside = true;
    for (std::size_t d = 0; d < D && inside; ++d) {
      const double slope = (track.v[i][d] - track.v[anchor][d]) / dt;
      inside = slope >= lo[d] && slope <= hi[d];
    }
    if (!inside) {
      // The segment ends at the previous point, which becomes the next anchor.
      anchor = i - 1;
      if (keep.back() != anchor) keep.push_back(anchor);
      reset();
    }
    narrow(i);
  }
  if (keep.back() != n - 1) keep.push_back(n - 1);
  return keep;
}

template <std::size_t D>
json encode(const Track<D>& track, const std::vector<std::size_t>& keep, int decimals) {
  json flat = json::array();
  for (const std::size_t i : keep) {
    flat.push_back(rounded(track.t[i], 3));
    for (std::size_t d = 0; d < D; ++d) flat.push_back(rounded(track.v[i][d], decimals));
  }
  return flat;
}

template std::vector<std::size_t> simplify(const Track<1>&, const std::array<double, 1>&);
template std::vector<std::size_t> simplify(const Track<3>&, const std::array<double, 3>&);
template json encode(const Track<1>&, const std::vector<std::size_t>&, int);
template json encode(const Track<3>&, const std::vector<std::size_t>&, int);

void StepTrack::set(double time, const nlohmann::json& value) {
  if (!flat_.empty() && value == last_) return;
  flat_.push_back(rounded(time, 3));
  flat_.push_back(value);
  last_ = value;
}

int uav_state_index(const char* name) {
  for (std::size_t i = 0; i < kUavStates.size(); ++i) {
    if (std::strcmp(kUavStates[i], name) == 0) return static_cast<int>(i);
  }
  return 0;
}

json log_entry(double t, const char* category, const std::string& uav, const std::string& text) {
  return json::array({rounded(t, 3), category, uav, text});
}

namespace {

/// The SVG element alone: the XML prolog has no place inside an HTML page.
std::string without_prolog(std::string svg) {
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
  return svg;
}

}  // namespace

std::string viewer_title(const model::Scenario& scenario, const ViewerOptions& options) {
  if (!options.title.empty()) return options.title;
  return scenario.name.empty() ? std::string("mission") : scenario.name;
}

json page_frame(const model::Scenario& scenario, const GanttChart& chart,
                const std::vector<model::Vec3>& extent, const ViewerOptions& options,
                const char* source) {
  json data;
  data["format"] = kViewerFormat;
  data["version"] = kViewerFormatVersion;
  data["source"] = source;
  data["title"] = viewer_title(scenario, options);
  data["t0"] = rounded(chart.t0, 3);
  data["t1"] = rounded(chart.t1, 3);
  data["states"] = kUavStates;

  MapOverlay overlay;
  overlay.width = options.map_width;
  overlay.extent = extent;
  overlay.workers = false;  // the page draws them where they are at the cursor
  const MapFrame frame = map_frame(scenario, overlay);
  data["map"] = {{"svg", without_prolog(render_map_svg(scenario, overlay))},
                 {"frame",
                  {{"min_x", frame.min_x},
                   {"max_y", frame.max_y},
                   {"scale", frame.scale},
                   {"ox", frame.ox},
                   {"oy", frame.oy},
                   {"width", frame.frame_width},
                   {"height", frame.frame_height}}}};

  GanttStyle style;
  style.width = options.gantt_width;
  style.charge = false;  // the page has a charge chart per UAV
  const GanttAxis axis = gantt_axis(chart, style);
  std::size_t bars = 0;
  for (const auto& row : chart.rows) bars += row.bars.size();
  data["gantt"] = {{"svg", without_prolog(render_gantt_svg(chart, style))},
                   {"axis", {{"x0", axis.x0}, {"x1", axis.x1}, {"t0", axis.t0}, {"t1", axis.t1}}},
                   {"bars", bars},
                   {"markers", chart.markers.size()}};
  return data;
}

namespace {

struct Kept {
  std::vector<std::size_t> pos;
  std::vector<std::size_t> charge;
};

/// Simplify every UAV's tracks at `factor` × the tolerances; returns the kept points in all.
std::size_t simplify_all(const model::Scenario& scenario, const std::vector<UavTracks>& tracks,
                         const ViewerOptions& options, double factor, std::vector<Kept>& kept) {
  std::size_t total = 0;
  kept.assign(tracks.size(), {});
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    double capacity = 1.0;
    for (const auto& uav : scenario.uavs) {
      if (uav.id == tracks[i].id && uav.battery.capacity > 0) capacity = uav.battery.capacity;
    }
    const double p = options.position_tolerance * factor;
    kept[i].pos = simplify<3>(tracks[i].pos, {p, p, p});
    kept[i].charge = simplify<1>(tracks[i].charge, {options.charge_tolerance * factor * capacity});
    total += kept[i].pos.size() + kept[i].charge.size();
  }
  return total;
}

}  // namespace

void add_uav_tracks(json& data, const model::Scenario& scenario,
                    const std::vector<UavTracks>& tracks, std::size_t input_samples,
                    const ViewerOptions& options) {
  std::vector<Kept> kept;
  double factor = 1.0;
  std::size_t total = simplify_all(scenario, tracks, options, factor, kept);
  // Doubling 30 times reaches a billion times the tolerance: past that no budget is met anyway.
  for (int round = 0; round < 30 && total > options.max_points; ++round) {
    factor *= 2.0;
    total = simplify_all(scenario, tracks, options, factor, kept);
  }
  json uavs = json::array();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const UavTracks& t = tracks[i];
    json u = {{"id", t.id}, {"type", "?"}, {"capacity", 0.0}, {"reserve", 0.0}};
    for (std::size_t k = 0; k < scenario.uavs.size(); ++k) {
      const auto& uav = scenario.uavs[k];
      if (uav.id != t.id) continue;
      u["type"] = uav.type;
      u["capacity"] = uav.battery.capacity;
      u["reserve"] = uav.battery.reserve;
    }
    u["colour"] = path_colour(i);
    u["pos"] = encode<3>(t.pos, kept[i].pos, 2);
    u["charge"] = encode<1>(t.charge, kept[i].charge, 2);
    const std::pair<const char*, const StepTrack*> steps[] = {
        {"state", &t.state}, {"step", &t.step},     {"task", &t.task},       {"tool", &t.tool},
        {"tree", &t.tree},   {"active", &t.active}, {"version", &t.version}, {"link", &t.link}};
    for (const auto& [name, track] : steps) {
      if (!track->empty()) u[name] = track->flat();
    }
    uavs.push_back(std::move(u));
  }
  data["uavs"] = std::move(uavs);
  data["decimation"] = {{"input_samples", input_samples},
                        {"kept_points", total},
                        {"max_points", options.max_points},
                        {"position_tolerance", options.position_tolerance * factor},
                        {"charge_tolerance", options.charge_tolerance * factor}};
}

}  // namespace linecrew::viz::detail
