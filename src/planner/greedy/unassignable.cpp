// The reason and detail of a task the constructions could not place.
#include <string>

#include "engine.hpp"

namespace linecrew::planner::greedy {

using model::SplitPolicy;

void Engine::fail(int t) {
  TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  ++failures_;
  int capable_count = 0;
  bool tool_reachable = info.tool < 0 || tool_depot_[static_cast<std::size_t>(info.tool)] >= 0;
  bool in_range = false;
  int whole = 0;  // capable UAVs that can do all the remaining work on one battery
  for (const auto& u : uavs_) {
    const model::UavState* s = problem_.state.find(u.uav->id);
    if (!s || !s->available || !u.uav->has_capability(task.capability)) continue;
    ++capable_count;
    if (info.tool >= 0 && u.initial.tool == info.tool) tool_reachable = true;
    // Full battery from the nearest station: go, work (all of it unless relays may cut), return.
    const double need_work = task.split == SplitPolicy::none ? task.duration - info.done : kEps;
    const double round_trip = 2.0 * home_energy(u, info.home_dist[0]);
    const double spare = u.uav->battery.capacity - u.uav->battery.reserve - round_trip;
    // A tool is fetched on its own leg: station, depot, back to a station (recharge), then the
    // task.
    bool tool_leg = true;
    if (info.tool >= 0 && u.initial.tool != info.tool &&
        tool_depot_[static_cast<std::size_t>(info.tool)] >= 0) {
      const auto depot = static_cast<std::size_t>(tool_depot_[static_cast<std::size_t>(info.tool)]);
      tool_leg = u.uav->battery.capacity - u.uav->battery.reserve >=
                 2.0 * home_energy(u, depot_home_[depot]) +
                     battery_.hover_energy(*u.uav, problem_.scenario.tool_handling_time);
    }
    if (tool_leg && spare >= battery_.work_energy(*u.uav, need_work)) in_range = true;
    if (tool_leg && spare >= battery_.work_energy(*u.uav, task.duration - info.done)) ++whole;
  }
  Unplaced out{t, model::UnassignableReason::other, ""};
  if (banned.count(task.id)) {
    out.detail = "removed by the planner's feasibility safety net";
  } else if (capable_count == 0) {
    out.reason = model::UnassignableReason::no_capable_uav;
    out.detail = "no available UAV has capability \"" + task.capability + "\"";
  } else if (!tool_reachable) {
    out.reason = model::UnassignableReason::tool_missing;
    out.detail = "no depot keeps tool \"" + *task.tool + "\" and no capable UAV carries it";
  } else if (task.hard_crew && capable_count < task.crew_size) {
    out.reason = model::UnassignableReason::crew_unavailable;
    out.detail = "crew of " + std::to_string(task.crew_size) + " but only " +
                 std::to_string(capable_count) + " capable UAV(s)";
  } else if (!in_range) {
    out.reason = model::UnassignableReason::out_of_range;
    out.detail = "no capable UAV can reach it, work and return to a station on a full battery";
  } else if (whole < task.crew_size && capable_count <= task.crew_size) {
    out.reason = model::UnassignableReason::out_of_range;
    out.detail = "longer than one battery allows and no spare capable UAV to relay";
  } else {
    out.detail = "no feasible position in any capable UAV's schedule";
  }
  unplaced_.push_back(std::move(out));
}

}  // namespace linecrew::planner::greedy
