#pragma once
// What the simulated world measures of the mission's work, beyond what mission control hears:
// images actually taken per inspect task, and monitoring gaps. Private to src/sim.

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "linecrew/agent/messages.hpp"
#include "linecrew/mission/mission_control.hpp"

namespace linecrew::sim {

/// Where a task's work happens (its viewpoints, else its position); a point that matches
/// nothing when the task is unknown.
inline std::vector<model::Vec3> task_places(const mission::MissionControl& control,
                                            const std::string& id) {
  std::vector<model::Vec3> places;
  if (const mission::TaskStatus* t = control.find_task(id)) {
    for (const auto& v : t->task.viewpoints) places.push_back(v);
    if (places.empty()) places.push_back(t->task.position);
  } else {
    places.push_back(model::Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  }
  return places;
}

class MissionMetrics {
 public:
  /// An image was taken at `target` by a UAV performing `current_task`: the task it counts
  /// for (the one performed when it is an inspect task there; else an open inspect task at that
  /// place, else any). Returns its id, or empty.
  std::string image_taken(const mission::MissionControl& control, const std::string& current_task,
                          const model::Vec3& target) {
    const auto& tasks = control.tasks();
    grow(tasks.size());
    const auto at_target = [&](const mission::TaskStatus& t) {
      return t.task.kind == model::TaskKind::inspect && (t.task.position - target).norm() <= 1e-6;
    };
    long best = -1;
    for (std::size_t k = 0; k < tasks.size(); ++k)
      if (tasks[k].task.id == current_task && at_target(tasks[k])) best = static_cast<long>(k);
    if (best < 0) {
      for (std::size_t k = 0; k < tasks.size(); ++k) {
        if (!at_target(tasks[k])) continue;
        if (best < 0 || (tasks[static_cast<std::size_t>(best)].state != mission::TaskState::open &&
                         tasks[k].state == mission::TaskState::open))
          best = static_cast<long>(k);
      }
    }
    if (best < 0) return {};
    ++images_[static_cast<std::size_t>(best)];
    return tasks[static_cast<std::size_t>(best)].task.id;
  }

  /// Monitoring coverage, sampled at beacon rounds: a UAV working on a monitor task.
  void saw(const mission::MissionControl& control, const agent::Beacon& b) {
    if (b.current_kind != "execute" || b.progress <= 0.0) return;
    const mission::TaskStatus* t = control.find_task(b.current_task);
    if (!t || t->task.kind != model::TaskKind::monitor) return;
    grow(control.tasks().size());
    const auto k = static_cast<std::size_t>(t - control.tasks().data());
    started_[k] = true;
    seen_.push_back(k);
  }
  /// End of a beacon round: slots of a started, unfinished monitor task that nobody is working
  /// on count as gap.
  void sampled(const mission::MissionControl& control, double period) {
    const auto& tasks = control.tasks();
    grow(tasks.size());
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      const auto& t = tasks[k];
      if (t.task.kind != model::TaskKind::monitor || !started_[k] ||
          t.state != mission::TaskState::open)
        continue;
      const auto seen = std::count(seen_.begin(), seen_.end(), k);
      const auto missing = std::max<long>(0, t.task.crew_size - static_cast<long>(seen));
      gap_[k] += static_cast<double>(missing) * period;
    }
    seen_.clear();
  }

  /// Add what was measured of task `k` to its report.
  void fill(std::size_t k, mission::TaskReport& report) const {
    if (k >= images_.size()) return;
    report.images = images_[k];
    report.monitor_gap = gap_[k];
  }

 private:
  void grow(std::size_t n) {
    if (images_.size() >= n) return;
    images_.resize(n, 0);
    started_.resize(n, false);
    gap_.resize(n, 0.0);
  }
  std::vector<int> images_;
  std::vector<bool> started_;
  std::vector<double> gap_;
  std::vector<std::size_t> seen_;
};

}  // namespace linecrew::sim
