#pragma once
/// \file Id → entity lookups over a Problem, built once so checking a plan stays linear.

#include <string>
#include <string_view>
#include <unordered_map>

#include "linecrew/model/problem.hpp"

namespace linecrew::check {

/// Pointers into a Problem by id. The problem must outlive the index.
class ProblemIndex {
 public:
  explicit ProblemIndex(const model::Problem& problem);

  const model::Problem& problem() const { return *problem_; }
  const model::Task* task(const std::string& id) const { return find(tasks_, id); }
  const model::Uav* uav(const std::string& id) const { return find(uavs_, id); }
  const model::UavState* state(const std::string& uav) const { return find(states_, uav); }
  const model::Station* station(const std::string& id) const { return find(stations_, id); }
  const model::ToolDepot* depot_of_tool(const std::string& tool) const {
    return find(depots_, tool);
  }
  /// Seconds of work already done on a task (0 when none recorded).
  double done(const std::string& task) const;
  /// Finished: its progress says `finished`, or its work done reaches the duration
  /// (check::work_finished).
  bool finished(const std::string& task) const;

 private:
  template <typename T>
  static const T* find(const std::unordered_map<std::string, const T*>& map,
                       const std::string& id) {
    const auto it = map.find(id);
    return it == map.end() ? nullptr : it->second;
  }
  const model::Problem* problem_;
  std::unordered_map<std::string, const model::Task*> tasks_;
  std::unordered_map<std::string, const model::Uav*> uavs_;
  std::unordered_map<std::string, const model::UavState*> states_;
  std::unordered_map<std::string, const model::Station*> stations_;
  std::unordered_map<std::string, const model::ToolDepot*> depots_;
  std::unordered_map<std::string, const model::TaskProgress*> progress_;
};

}  // namespace linecrew::check
