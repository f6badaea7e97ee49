#pragma once
// Internal building blocks of the viewer data: piecewise-linear tracks simplified within a
// tolerance, step functions that record changes only, and the parts both the trace and the
// plan data share (map, Gantt, UAV headers, budget). Not installed; only src/viz includes it.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/model/scenario.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/viewer_data.hpp"

namespace linecrew::viz::detail {

/// `value` rounded to `decimals` decimals (negative zero folded to zero).
double rounded(double value, int decimals);

/// A piecewise-linear track of D values over time (time strictly increasing after add()).
template <std::size_t D>
struct Track {
  std::vector<double> t;
  std::vector<std::array<double, D>> v;
  /// Appends a point; a point at the time of the last one replaces it.
  void add(double time, const std::array<double, D>& value) {
    if (!t.empty() && time <= t.back() + 1e-9) {
      v.back() = value;
      return;
    }
    t.push_back(time);
    v.push_back(value);
  }
};

/// Indices of the points to keep so that linear interpolation between kept points stays within
/// `tolerance[d]` of every dropped point in every dimension d (first and last always kept).
/// One pass: per dimension, the slopes from the last kept point that satisfy every point since
/// form an interval; a point whose exact slope leaves an interval closes the segment before it.
template <std::size_t D>
std::vector<std::size_t> simplify(const Track<D>& track, const std::array<double, D>& tolerance);

/// The kept points flat: [t, v0, ..., t, v0, ...], times to ms and values to `decimals`.
template <std::size_t D>
nlohmann::json encode(const Track<D>& track, const std::vector<std::size_t>& keep, int decimals);

/// A step function: [t, value, t, value, ...] holding each value from its time on; set()
/// records a change only.
class StepTrack {
 public:
  void set(double time, const nlohmann::json& value);
  bool empty() const { return flat_.empty(); }
  const nlohmann::json& flat() const { return flat_; }

 private:
  nlohmann::json flat_ = nlohmann::json::array();
  nlohmann::json last_;
};

/// One UAV's tracks as the page reads them.
struct UavTracks {
  std::string id;
  Track<3> pos;
  Track<1> charge;
  StepTrack state;    ///< index into kUavStates
  StepTrack step;     ///< step kind ("execute", "recharge", ..., "idle")
  StepTrack task;     ///< task id ("" none)
  StepTrack tool;     ///< carried tool ("" none)
  StepTrack tree;     ///< mission-tree root status
  StepTrack active;   ///< active mission-tree node
  StepTrack version;  ///< plan version the UAV holds
  StepTrack link;     ///< "ok" / "lost"
};

/// The states the page draws, by index.
inline constexpr std::array<const char*, 7> kUavStates = {
    "flying", "working", "hovering", "landed", "charging", "emergency", "failed"};
int uav_state_index(const char* name);

/// One event-log entry: [t, category, uav ("" none), text].
nlohmann::json log_entry(double t, const char* category, const std::string& uav,
                         const std::string& text);

/// The page title: the options' title, else the scenario's name, else "mission".
std::string viewer_title(const model::Scenario& scenario, const ViewerOptions& options);

/// Everything but the tracks and the log: format, title, window, map (SVG without the prolog,
/// its frame), Gantt (SVG, axis, bar count), states list.
nlohmann::json page_frame(const model::Scenario& scenario, const GanttChart& chart,
                          const std::vector<model::Vec3>& extent, const ViewerOptions& options,
                          const char* source);

/// The "uavs" array: per UAV id, type, colour (the map's path colour by scenario order),
/// capacity, reserve and its tracks, positions and charges simplified within the options'
/// tolerances, doubled until all kept points fit max_points; records them in "decimation".
void add_uav_tracks(nlohmann::json& data, const model::Scenario& scenario,
                    const std::vector<UavTracks>& tracks, std::size_t input_samples,
                    const ViewerOptions& options);

}  // namespace linecrew::viz::detail
