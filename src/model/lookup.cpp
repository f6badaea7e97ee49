// Lookups on model value types. Linear scans: these are for loading, checking and tools;
// hot loops build their own indexes.
#include <algorithm>
#include <limits>

#include "linecrew/model/fleet_state.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/model/uav.hpp"
#include "linecrew/model/world.hpp"

namespace linecrew::model {
namespace {
template <typename Range, typename Id>
auto find_by(const Range& range, const Id& id, auto member) -> decltype(&*std::begin(range)) {
  for (const auto& item : range) {
    if (item.*member == id) return &item;
  }
  return nullptr;
}
}  // namespace

const Station* World::find_station(const std::string& id) const {
  return find_by(stations, id, &Station::id);
}
const Worker* World::find_worker(const std::string& id) const {
  return find_by(workers, id, &Worker::id);
}

const ToolDepot* World::depot_of_tool(const std::string& tool) const {
  for (const auto& depot : depots) {
    if (std::find(depot.tools.begin(), depot.tools.end(), tool) != depot.tools.end()) return &depot;
  }
  return nullptr;
}

const Station* World::nearest_station(const Vec3& p) const {
  const Station* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& station : stations) {
    const double d = distance(station.position, p);
    if (d < best_distance) {
      best_distance = d;
      best = &station;
    }
  }
  return best;
}

bool Uav::has_capability(std::string_view capability) const {
  return std::find(capabilities.begin(), capabilities.end(), capability) != capabilities.end();
}

const Uav* Scenario::find_uav(const std::string& id) const {
  return find_by(uavs, id, &Uav::id);
}
const Action* Scenario::find_action(const std::string& id) const {
  return find_by(actions, id, &Action::id);
}
const Task* Problem::find_task(const std::string& id) const {
  return find_by(tasks, id, &Task::id);
}
const UavPlan* Plan::find(const std::string& uav) const {
  return find_by(uavs, uav, &UavPlan::uav);
}
const UavState* FleetState::find(const std::string& uav) const {
  return find_by(uavs, uav, &UavState::uav);
}
const TaskProgress* FleetState::progress_of(const std::string& task) const {
  return find_by(progress, task, &TaskProgress::task);
}
double FleetState::done(const std::string& task) const {
  const TaskProgress* p = progress_of(task);
  return p ? p->done : 0.0;
}
bool FleetState::finished(const std::string& task) const {
  const TaskProgress* p = progress_of(task);
  return p && p->finished;
}

}  // namespace linecrew::model
