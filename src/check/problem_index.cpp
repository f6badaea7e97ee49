#include "linecrew/check/problem_index.hpp"

#include "linecrew/check/tolerance.hpp"

namespace linecrew::check {

ProblemIndex::ProblemIndex(const model::Problem& problem) : problem_(&problem) {
  // First entry wins on duplicate ids; the loader rejects duplicates, the validator reports them.
  for (const auto& task : problem.tasks) tasks_.emplace(task.id, &task);
  for (const auto& uav : problem.scenario.uavs) uavs_.emplace(uav.id, &uav);
  for (const auto& state : problem.state.uavs) states_.emplace(state.uav, &state);
  for (const auto& station : problem.scenario.world.stations)
    stations_.emplace(station.id, &station);
  for (const auto& depot : problem.scenario.world.depots) {
    for (const auto& tool : depot.tools) depots_.emplace(tool, &depot);
  }
  for (const auto& progress : problem.state.progress) progress_.emplace(progress.task, &progress);
}

double ProblemIndex::done(const std::string& task) const {
  const auto* p = find(progress_, task);
  return p ? p->done : 0.0;
}

bool ProblemIndex::finished(const std::string& task) const {
  const auto* p = find(progress_, task);
  if (!p) return false;
  const model::Task* t = find(tasks_, task);
  return p->finished || (t && work_finished(p->done, t->duration));
}

}  // namespace linecrew::check
