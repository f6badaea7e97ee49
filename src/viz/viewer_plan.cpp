// Viewer data of a plan: the planned timeline (check::derive_timeline), no faults.
#include <algorithm>

#include "linecrew/check/timeline.hpp"
#include "linecrew/viz/viewer_data.hpp"
#include "viewer_tracks.hpp"

namespace linecrew::viz {
namespace {

using nlohmann::json;

const char* bar_state(BarKind kind) {
  switch (kind) {
    case BarKind::travel:
      return "flying";
    case BarKind::hover:
      return "hovering";
    case BarKind::wait:
      return "landed";
    case BarKind::recharge:
      return "charging";
    default:
      return "working";
  }
}

/// What a step is about, for the "task" line: the task, the station or the tool.
std::string step_subject(const model::Step& step) {
  switch (step.kind) {
    case model::StepKind::execute:
      return step.task;
    case model::StepKind::recharge:
    case model::StepKind::wait:
      return step.station;
    case model::StepKind::pick_tool:
    case model::StepKind::drop_tool:
      return step.tool;
  }
  return {};
}

const check::UavTimeline* timeline_of(const std::vector<check::UavTimeline>& timelines,
                                      const std::string& uav) {
  for (const auto& t : timelines) {
    if (t.uav == uav) return &t;
  }
  return nullptr;
}

/// Tracks of one UAV's plan: positions at departures, arrivals and ends; charge as the Gantt
/// row has it; state from the bars; step, task and tool from the steps.
detail::UavTracks plan_tracks(const model::Problem& problem, const model::Plan& plan,
                              const GanttRow& row, const check::UavTimeline* timeline) {
  detail::UavTracks t;
  t.id = row.uav;
  const double t0 = problem.state.time;
  const model::UavState* state = nullptr;
  for (const auto& s : problem.state.uavs) {
    if (s.uav == row.uav) state = &s;
  }
  if (state) {
    t.pos.add(t0, {state->position.x(), state->position.y(), state->position.z()});
    t.tool.set(t0, state->tool.value_or(""));
  }
  t.state.set(t0, detail::uav_state_index(state && state->landed ? "landed" : "hovering"));
  t.step.set(t0, "idle");
  t.task.set(t0, "");
  t.version.set(t0, plan.version);
  const model::UavPlan* steps = plan.find(row.uav);
  if (timeline && steps) {
    const std::size_t n = std::min(steps->steps.size(), timeline->steps.size());
    for (std::size_t i = 0; i < n; ++i) {
      const check::StepTiming& s = timeline->steps[i];
      const model::Step& step = steps->steps[i];
      const double begin = s.travel_distance > 0.0 ? s.departure : s.start;
      auto at = [&](double time, const model::Vec3& p) {
        t.pos.add(std::max(time, t.pos.t.empty() ? time : t.pos.t.back()), {p.x(), p.y(), p.z()});
      };
      at(s.departure, s.from);
      at(s.arrival, s.at);
      at(s.end, s.at);
      t.step.set(begin, std::string(model::to_string(step.kind)));
      t.task.set(begin, step_subject(step));
      t.tool.set(begin, s.tool_before.value_or(""));
      t.tool.set(s.end, s.tool_after.value_or(""));
    }
    if (n > 0) {
      t.step.set(timeline->steps[n - 1].end, "idle");
      t.task.set(timeline->steps[n - 1].end, "");
    }
  }
  for (const auto& bar : row.bars)
    t.state.set(bar.start, detail::uav_state_index(bar_state(bar.kind)));
  if (row.charge) {
    for (const auto& [time, charge] : *row.charge) t.charge.add(time, {charge});
  } else if (state) {
    t.charge.add(t0, {state->charge});
  }
  return t;
}

json plan_log(const model::Plan& plan, double t0) {
  std::vector<json> entries;
  std::size_t steps = 0;
  for (const auto& u : plan.uavs) steps += u.steps.size();
  entries.push_back(
      detail::log_entry(t0, "replan", "",
                        "plan v" + std::to_string(plan.version) + ": " + std::to_string(steps) +
                            " steps on " + std::to_string(plan.uavs.size()) + " UAVs, " +
                            std::to_string(plan.unassignable.size()) + " unassignable"));
  for (const auto& u : plan.unassignable) {
    entries.push_back(detail::log_entry(t0, "task", "",
                                        "task " + u.task + " unassignable (" +
                                            std::string(model::to_string(u.reason)) + ")" +
                                            (u.detail.empty() ? "" : ": " + u.detail)));
  }
  for (const auto& u : plan.uavs) {
    for (const auto& step : u.steps) {
      const std::string what = std::string(model::to_string(step.kind)) + " " + step_subject(step);
      if (step.kind == model::StepKind::execute) {
        entries.push_back(detail::log_entry(
            step.start, "task", u.uav,
            u.uav + " starts " + step.task + " (slot " + std::to_string(step.slot) + ")"));
      } else if (step.kind != model::StepKind::wait) {
        entries.push_back(detail::log_entry(step.start, "step", u.uav, u.uav + ": " + what));
      }
    }
  }
  std::stable_sort(entries.begin(), entries.end(), [](const json& a, const json& b) {
    return a[0].get<double>() < b[0].get<double>();
  });
  return entries;
}

}  // namespace

json viewer_data(const model::Problem& problem, const model::Plan& plan,
                 const ViewerOptions& options, const battery::BatteryModel& battery) {
  GanttChart chart = gantt_from_plan(problem, plan, battery);
  chart.title =
      detail::viewer_title(problem.scenario, options) + " - plan v" + std::to_string(plan.version);
  const auto timelines = check::derive_timeline(problem, plan, battery);
  std::vector<detail::UavTracks> tracks;
  std::vector<model::Vec3> extent;
  double makespan = problem.state.time;
  for (const auto& row : chart.rows) {
    const check::UavTimeline* timeline = timeline_of(timelines, row.uav);
    tracks.push_back(plan_tracks(problem, plan, row, timeline));
    if (timeline && !timeline->steps.empty()) makespan = std::max(makespan, timeline->end_time);
    for (const auto& p : tracks.back().pos.v) extent.emplace_back(p[0], p[1], p[2]);
  }
  json data = detail::page_frame(problem.scenario, chart, extent, options, "plan");
  detail::add_uav_tracks(data, problem.scenario, tracks, 0, options);
  json workers = json::array();
  for (const auto& w : problem.scenario.world.workers) {
    workers.push_back({{"id", w.id},
                       {"pos",
                        {detail::rounded(problem.state.time, 3), detail::rounded(w.position.x(), 2),
                         detail::rounded(w.position.y(), 2), detail::rounded(w.position.z(), 2)}}});
  }
  data["workers"] = std::move(workers);
  data["events"] = plan_log(plan, problem.state.time);
  data["summary"] = {
      {"makespan", detail::rounded(makespan - problem.state.time, 3)},
      {"tasks", {{"requested", problem.tasks.size()}, {"unassignable", plan.unassignable.size()}}}};
  data["missing"] = json::array();
  return data;
}

}  // namespace linecrew::viz
