// Plan → Gantt chart, through the derived timeline so pictures agree with the validator.
#include "linecrew/viz/gantt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"
#include "svg_util.hpp"

namespace linecrew::viz {

std::string_view to_string(BarKind kind) {
  switch (kind) {
    case BarKind::inspect:
      return "inspect";
    case BarKind::monitor:
      return "monitor";
    case BarKind::deliver:
      return "deliver";
    case BarKind::recharge:
      return "recharge";
    case BarKind::wait:
      return "wait";
    case BarKind::travel:
      return "travel";
    case BarKind::hover:
      return "hover";
    case BarKind::tool:
      return "tool";
  }
  return "?";
}

namespace {

constexpr double kTol = check::kTolerance;

BarKind work_kind(model::TaskKind kind) {
  switch (kind) {
    case model::TaskKind::inspect:
      return BarKind::inspect;
    case model::TaskKind::monitor:
      return BarKind::monitor;
    case model::TaskKind::deliver:
      return BarKind::deliver;
  }
  return BarKind::inspect;
}

GanttBar make_bar(double start, double end, BarKind kind, std::string label = {}) {
  GanttBar bar;
  bar.start = start;
  bar.end = end;
  bar.kind = kind;
  bar.label = std::move(label);
  return bar;
}

/// Appends (t, c) unless it repeats the last sample; keeps the curve monotone in time.
void sample(std::vector<std::pair<double, double>>& curve, double t, double c) {
  if (!curve.empty()) {
    auto& last = curve.back();
    if (t < last.first) t = last.first;
    if (std::fabs(t - last.first) <= kTol && std::fabs(c - last.second) <= kTol) return;
  }
  curve.emplace_back(t, c);
}

/// The bars and charge curve of one UAV's steps.
void fill_row(const check::ProblemIndex& index, const model::UavState* state,
              const model::UavPlan& uav_plan, const check::UavTimeline& timeline, GanttRow& row) {
  const model::Problem& problem = index.problem();
  std::vector<std::pair<double, double>> curve;
  double time = std::max(problem.state.time, state ? state->ready_time : problem.state.time);
  bool landed = state && state->landed;
  if (state) sample(curve, time, state->charge);

  const std::size_t n = std::min(uav_plan.steps.size(), timeline.steps.size());
  for (std::size_t i = 0; i < n; ++i) {
    const model::Step& step = uav_plan.steps[i];
    const check::StepTiming& st = timeline.steps[i];
    // Landed UAVs leave just in time: the gap before departure is free waiting on the ground.
    if (landed && st.departure > time + kTol) {
      row.bars.push_back(make_bar(time, st.departure, BarKind::wait));
    }
    if (st.travel_time > kTol) {
      row.bars.push_back(make_bar(st.departure, st.arrival, BarKind::travel));
    }
    if (st.hover > kTol) {
      // No travel from a landed spot means the UAV sat on the ground, not in the air.
      const bool on_ground = landed && st.travel_distance <= kTol;
      row.bars.push_back(
          make_bar(st.arrival, st.start, on_ground ? BarKind::wait : BarKind::hover));
    }
    GanttBar bar = make_bar(st.start, st.end, BarKind::wait);
    switch (step.kind) {
      case model::StepKind::execute: {
        bar.task = step.task;
        bar.slot = step.slot;
        const model::Task* task = index.task(step.task);
        if (task) {
          bar.kind = work_kind(task->kind);
          bar.label = task->action_id.empty() ? task->id : task->action_id;
          if (task->split == model::SplitPolicy::relay) {
            bar.relay_in = step.offset > index.done(task->id) + kTol;
            bar.relay_out = step.offset + step.length < task->duration - kTol;
          }
          if (task->crew_size > 1) bar.sync_group = task->id + "@" + detail::num(step.offset);
        } else {
          bar.label = step.task;
        }
        break;
      }
      case model::StepKind::recharge:
        bar.kind = BarKind::recharge;
        bar.label = step.station;
        break;
      case model::StepKind::pick_tool:
        bar.kind = BarKind::tool;
        bar.label = "+" + step.tool;
        break;
      case model::StepKind::drop_tool:
        bar.kind = BarKind::tool;
        bar.label = "-" + step.tool;
        break;
      case model::StepKind::wait:
        bar.kind = step.station.empty() ? BarKind::hover : BarKind::wait;
        break;
    }
    row.bars.push_back(std::move(bar));

    sample(curve, st.departure, st.charge_at_departure);
    sample(curve, st.arrival, st.charge_at_arrival);
    sample(curve, st.start, st.charge_at_start);
    sample(curve, st.end, st.charge_at_end);
    time = st.end;
    landed = st.landed_after;
  }
  // Zero-length bars carry no information and only clutter renderers.
  std::erase_if(row.bars, [](const GanttBar& b) { return b.end - b.start <= kTol; });
  if (curve.size() >= 2) row.charge = std::move(curve);
}

}  // namespace

GanttChart gantt_from_plan(const model::Problem& problem, const model::Plan& plan,
                           const battery::BatteryModel& battery) {
  const check::ProblemIndex index(problem);
  const auto timelines = check::derive_timeline(problem, plan, battery);
  GanttChart chart;
  chart.title = (problem.scenario.name.empty() ? std::string("plan") : problem.scenario.name) +
                " - plan v" + std::to_string(plan.version);

  std::vector<bool> used(plan.uavs.size(), false);
  auto add_row = [&](const std::string& id, const std::string& type, const model::Uav* uav) {
    GanttRow row;
    row.uav = id;
    row.type = type;
    if (uav) {
      row.capacity = uav->battery.capacity;
      row.reserve = uav->battery.reserve;
    }
    for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
      if (used[i] || plan.uavs[i].uav != id) continue;
      used[i] = true;
      if (timelines[i].uav_known) fill_row(index, index.state(id), plan.uavs[i], timelines[i], row);
      break;
    }
    chart.rows.push_back(std::move(row));
  };
  for (const auto& uav : problem.scenario.uavs) add_row(uav.id, uav.type, &uav);
  for (std::size_t i = 0; i < plan.uavs.size(); ++i) {
    if (!used[i]) add_row(plan.uavs[i].uav, "?", nullptr);
  }

  fit_time_axis(chart, std::min(plan.start_time, problem.state.time),
                -std::numeric_limits<double>::infinity());
  return chart;
}

void fit_time_axis(GanttChart& chart, double t0, double t1) {
  for (const auto& row : chart.rows) {
    for (const auto& bar : row.bars) {
      t0 = std::min(t0, bar.start);
      t1 = std::max(t1, bar.end);
    }
  }
  chart.t0 = t0;
  chart.t1 = t1 > t0 ? t1 : t0 + 1.0;
}

}  // namespace linecrew::viz
