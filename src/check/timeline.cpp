// Derived timeline: travel, hover, work and recharge walked step by step through the battery model.
#include "linecrew/check/timeline.hpp"

#include <algorithm>

namespace linecrew::check {

std::optional<model::Vec3> step_place(const ProblemIndex& index, const model::Step& step,
                                      const model::Vec3& current) {
  using model::StepKind;
  switch (step.kind) {
    case StepKind::execute: {
      const model::Task* task = index.task(step.task);
      if (!task || step.slot < 0) return std::nullopt;
      if (!task->viewpoints.empty() && step.slot >= static_cast<int>(task->viewpoints.size()))
        return std::nullopt;
      return task->slot_position(step.slot);
    }
    case StepKind::recharge: {
      const model::Station* station = index.station(step.station);
      if (!station) return std::nullopt;
      return station->position;
    }
    case StepKind::pick_tool:
    case StepKind::drop_tool: {
      const model::ToolDepot* depot = index.depot_of_tool(step.tool);
      if (!depot) return std::nullopt;
      return depot->position;
    }
    case StepKind::wait: {
      if (step.station.empty()) return current;
      const model::Station* station = index.station(step.station);
      if (!station) return std::nullopt;
      return station->position;
    }
  }
  return std::nullopt;
}

double step_duration(const ProblemIndex& index, const model::Uav& uav, const model::Step& step,
                     double charge, const battery::BatteryModel& battery) {
  using model::StepKind;
  switch (step.kind) {
    case StepKind::execute:
      return step.length;
    case StepKind::recharge:
      return battery.recharge_duration(uav, charge);
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      return index.problem().scenario.tool_handling_time;
    case StepKind::wait:
      return 0.0;
  }
  return 0.0;
}

bool completes_task(const model::Task& task, double offset, double length, double done) {
  const bool later_fragment =
      task.split == model::SplitPolicy::fragment && offset > done + kTolerance;
  const double work = length - (later_fragment ? task.fragment_overhead : 0.0);
  return offset + work >= task.duration - kTolerance;
}

double step_energy(const model::Uav& uav, const model::Step& step,
                   const battery::BatteryModel& battery) {
  using model::StepKind;
  const double span = std::max(0.0, step.end - step.start);
  switch (step.kind) {
    case StepKind::execute:
      return battery.work_energy(uav, step.length);
    case StepKind::recharge:
      return 0.0;  // ends full; see derive_uav_timeline
    case StepKind::pick_tool:
    case StepKind::drop_tool:
      return battery.hover_energy(uav, span);
    case StepKind::wait:
      return step.station.empty() ? battery.hover_energy(uav, span) : 0.0;
  }
  return 0.0;
}

UavTimeline derive_uav_timeline(const ProblemIndex& index, const model::Uav& uav,
                                const model::UavState& state, const std::vector<model::Step>& steps,
                                const battery::BatteryModel& battery) {
  UavTimeline out;
  out.uav = uav.id;
  out.steps.reserve(steps.size());
  model::Vec3 position = state.position;
  double time = std::max(state.ready_time, index.problem().state.time);
  double charge = state.charge;
  std::optional<std::string> tool = state.tool;
  bool landed = state.landed;

  for (const auto& step : steps) {
    StepTiming st;
    st.from = position;
    const auto place = step_place(index, step, position);
    st.place_known = place.has_value();
    st.at = place.value_or(position);
    const Leg leg = leg_to(uav, st.from, st.at, time, charge, landed, step.start, battery);
    st.travel_distance = leg.distance;
    st.travel_time = leg.travel_time;
    st.departure = leg.departure;
    st.arrival = leg.arrival;
    st.hover = leg.hover;
    st.start = step.start;
    st.end = step.end;
    st.charge_at_departure = charge;
    st.charge_at_arrival = leg.charge_at_arrival;
    st.charge_at_start = leg.charge_at_start;
    st.tool_before = tool;
    st.expected_end = step.start + step_duration(index, uav, step, st.charge_at_start, battery);
    if (step.kind == model::StepKind::recharge) {
      st.charge_at_end = uav.battery.capacity;
    } else {
      st.charge_at_end = st.charge_at_start - step_energy(uav, step, battery);
    }
    switch (step.kind) {
      case model::StepKind::pick_tool:
        tool = step.tool;
        break;
      case model::StepKind::drop_tool:
        tool.reset();
        break;
      case model::StepKind::execute: {
        // A deliver task hands its tool over when its last piece of work ends.
        const model::Task* task = index.task(step.task);
        if (task && task->kind == model::TaskKind::deliver && task->tool && tool == task->tool &&
            completes_task(*task, step.offset, step.length, index.done(task->id))) {
          tool.reset();
        }
        break;
      }
      default:
        break;
    }
    st.tool_after = tool;
    st.landed_after = step.kind == model::StepKind::recharge ||
                      (step.kind == model::StepKind::wait && !step.station.empty());
    out.distance += st.travel_distance;
    position = st.at;
    time = step.end;
    charge = st.charge_at_end;
    landed = st.landed_after;
    out.steps.push_back(std::move(st));
  }
  out.end_time = time;
  out.final_charge = charge;
  return out;
}

std::vector<UavTimeline> derive_timeline(const model::Problem& problem, const model::Plan& plan,
                                         const battery::BatteryModel& battery) {
  const ProblemIndex index(problem);
  std::vector<UavTimeline> out;
  out.reserve(plan.uavs.size());
  for (const auto& uav_plan : plan.uavs) {
    const model::Uav* uav = index.uav(uav_plan.uav);
    const model::UavState* state = index.state(uav_plan.uav);
    if (!uav || !state) {
      UavTimeline unknown;
      unknown.uav = uav_plan.uav;
      unknown.uav_known = false;
      out.push_back(std::move(unknown));
      continue;
    }
    out.push_back(derive_uav_timeline(index, *uav, *state, uav_plan.steps, battery));
  }
  return out;
}

}  // namespace linecrew::check
