// Mission control: the problem to plan from the reported fleet state, one (re)plan, and the
// per-UAV queues and planned charge profiles that follow from it.
#include <algorithm>
#include <initializer_list>
#include <unordered_map>

#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/replanning.hpp"
#include "mission_state.hpp"

namespace linecrew::mission {
namespace {

/// Battery rates scaled by a drain factor: what the planner knows of a faulty UAV.
model::Uav scaled(model::Uav uav, double factor) {
  uav.battery.travel_rate *= factor;
  uav.battery.hover_rate *= factor;
  uav.battery.work_rate *= factor;
  return uav;
}

/// The repair event for these triggers: only new work and finished tasks, or one UAV lost;
/// nullopt otherwise.
std::optional<planner::RepairEvent> repair_event(const std::vector<Trigger>& triggers,
                                                 const std::vector<std::string>& lost) {
  const auto only = [&](std::initializer_list<Trigger> kinds) {
    return !triggers.empty() && std::all_of(triggers.begin(), triggers.end(), [&](Trigger t) {
      return std::find(kinds.begin(), kinds.end(), t) != kinds.end();
    });
  };
  // (A finished task leaves nothing uncovered: the repair re-times the plan in force from the
  // reported state.)
  if (only({Trigger::new_action, Trigger::task_finished})) return planner::NewAction{};
  if (only({Trigger::uav_lost}) && lost.size() == 1) return planner::UavLost{lost.front()};
  return std::nullopt;
}

}  // namespace

model::Problem MissionControl::Impl::build_problem(double now) const {
  model::Problem problem;
  problem.scenario = scenario;
  problem.scenario.world = current_world();
  problem.scenario.actions = actions;
  problem.scenario.tasks.clear();
  for (std::size_t i = 0; i < uavs.size(); ++i)
    if (uavs[i].known_factor != 1.0)
      problem.scenario.uavs[i] = scaled(scenario.uavs[i], uavs[i].known_factor);
  problem.state.time = now;
  // Work in progress reported by beacons counts as done work.
  std::unordered_map<std::string, std::vector<WorkIntervals>> live;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const agent::Beacon& b = uavs[i].last;
    model::UavState s;
    s.uav = scenario.uavs[i].id;
    s.position = b.position;
    s.charge = b.charge;
    if (!b.tool.empty()) s.tool = b.tool;
    s.landed = b.landed;
    s.available = !(watchdog && watchdog->lost(i));
    s.ready_time = now;
    const agent::TaskQueue* q = queue_of_report(i);
    const auto work = s.available && q ? live_work(i) : std::nullopt;
    if (work) {
      const auto task = find(work->task);
      if (task && tasks[*task].state == TaskState::open) {
        s.current_task = work->task;
        s.current_slot = work->slot;
        // Counted only where it joins the covered prefix: a piece at a later offset cannot be
        // expressed as progress (the planner plans it again from the prefix).
        auto& slots = live.try_emplace(work->task, tasks[*task].slot_work).first->second;
        const auto slot = static_cast<std::size_t>(work->slot);
        if (slot < slots.size()) slots[slot].add(work->from, work->to);
      }
    }
    problem.state.uavs.push_back(std::move(s));
  }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const TaskStatus& t = tasks[k];
    if (t.state != TaskState::open || extra[k].held_by >= 0) continue;
    model::Task task = t.task;
    if (!task.worker.empty()) {
      // The planner plans with where the worker is now.
      for (const auto& [id, position] : workers) {
        if (id != task.worker) continue;
        const model::Vec3 shift = position - extra[k].worker_at_lowering;
        task.position += shift;
        for (auto& v : task.viewpoints) v += shift;
      }
    }
    problem.tasks.push_back(std::move(task));
    double done = task_done(k);
    if (auto it = live.find(t.task.id); it != live.end()) {
      done = std::numeric_limits<double>::infinity();
      for (std::size_t slot = 0; slot < it->second.size(); ++slot) {
        const double prefix = it->second[slot].covered_prefix();
        if (counts(k, slot) || prefix > kTol) done = std::min(done, prefix);
      }
      done = std::isfinite(done) ? std::min(done, t.task.duration) : 0.0;
    }
    if (done > kTol)
      problem.state.progress.push_back({t.task.id, std::min(done, t.task.duration - 1e-3), false});
  }
  return problem;
}

void MissionControl::Impl::replan(double now) {
  // Before planning, every reachable agent reports (the planner asks for fresh state).
  if (query) {
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      std::optional<agent::Beacon> fresh = query(i, now);
      if (!fresh) continue;
      uavs[i].last = std::move(*fresh);
      uavs[i].heard = true;
      if (watchdog->heard(i, now) == WatchdogChange::back) heard_back(i, now);
    }
  }
  // A restarted planner continues above every version the agents hold.
  for (const auto& u : uavs) version = std::max(version, u.last.plan_version);
  for (const auto& u : uavs) version = std::max(version, u.counted_version);
  const model::Problem problem = build_problem(now);
  // Work in progress the plan counts as done is re-based by it: remember where each run began.
  for (std::size_t i = 0; i < uavs.size(); ++i)
    if (auto work = live_work(i)) uavs[i].continuing = std::move(work);
  planner::PlannerOptions options = config.planner_options;
  options.clock = {};  // no wall clock inside mission control
  options.plan_version = ++version;
  // Repair is the greedy planner's: it keeps the plan in force and inserts the new work.
  const auto event = config.repair && have_plan && planner->name() == "greedy"
                         ? repair_event(pending, lost_since_plan)
                         : std::nullopt;
  planner::PlanResult result =
      event ? planner::repair(problem, plan, *event, options) : planner->plan(problem, options);
  lost_since_plan.clear();
  version = std::max(version, result.plan.version);
  plan = std::move(result.plan);
  plan.version = version;
  have_plan = true;

  ReplanRecord record;
  record.time = now;
  record.version = version;
  record.triggers = pending;
  record.unassignable = plan.unassignable.size();
  record.repaired = result.stats.repaired;
  if (config.validate_plans) {
    const auto violations = check::validate(problem, plan, *battery);
    record.violations = violations.size();
    plan_violations += static_cast<int>(violations.size());
    for (const auto& v : violations) say(PlanViolation{now, check::describe(v)});
  }
  pending.clear();
  for (auto& t : tasks) {
    t.unassignable = false;
    t.unassignable_reason.clear();
  }
  for (const auto& u : plan.unassignable) {
    if (const auto k = find(u.task)) {
      tasks[*k].unassignable = true;
      tasks[*k].unassignable_reason =
          std::string(model::to_string(u.reason)) + (u.detail.empty() ? "" : ": " + u.detail);
    }
  }
  mark_planned_slots();
  std::size_t steps = 0;
  for (const auto& u : plan.uavs) steps += u.steps.size();
  say(PlanMade{record, steps, result.stats.objective});
  replans.push_back(std::move(record));
  issue_queues(problem, now);
}

void MissionControl::Impl::mark_planned_slots() {
  for (std::size_t k = 0; k < tasks.size(); ++k)
    if (!tasks[k].task.hard_crew) extra[k].planned_slots.assign(tasks[k].slot_done.size(), false);
  for (const auto& u : plan.uavs)
    for (const auto& step : u.steps) {
      if (step.kind != model::StepKind::execute) continue;
      const auto k = find(step.task);
      if (!k || tasks[*k].task.hard_crew) continue;
      auto& planned = extra[*k].planned_slots;
      const auto slot = static_cast<std::size_t>(std::max(0, step.slot));
      if (slot < planned.size()) planned[slot] = true;
    }
}

void MissionControl::Impl::issue_queues(const model::Problem& problem, double now) {
  // Per-UAV queues and the planned charge profile used by the battery trigger.
  const check::ProblemIndex index(problem);
  const auto timelines = check::derive_timeline(problem, plan, *battery);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    UavTrack& track = uavs[i];
    agent::TaskQueue queue{scenario.uavs[i].id, version, now, {}};
    track.profile.clear();
    track.recharge_ends.clear();
    track.legs.clear();
    const model::UavPlan* up = plan.find(scenario.uavs[i].id);
    const model::UavState& state = problem.state.uavs[i];
    if (up) {
      model::Vec3 at = state.position;
      for (const auto& step : up->steps) {
        agent::QueuedStep q;
        q.step = step;
        q.place = check::step_place(index, step, at).value_or(at);
        at = q.place;
        if (step.kind == model::StepKind::execute)
          if (const model::Task* t = index.task(step.task)) q.task = *t;
        queue.steps.push_back(std::move(q));
      }
      const double recharge_fixed = scenario.uavs[i].battery.recharge_fixed_time;
      for (const auto& tl : timelines) {
        if (tl.uav != scenario.uavs[i].id) continue;
        auto& p = track.profile;
        p.emplace_back(now, state.charge);
        for (std::size_t k = 0; k < tl.steps.size(); ++k) {
          const auto& st = tl.steps[k];
          const bool recharge = up->steps[k].kind == model::StepKind::recharge;
          p.emplace_back(st.departure, st.charge_at_departure);
          p.emplace_back(st.arrival, st.charge_at_arrival);
          p.emplace_back(std::max(st.arrival, st.start), st.charge_at_start);
          // Charging starts after the recharge's fixed part.
          if (recharge)
            p.emplace_back(std::min(st.end, st.start + recharge_fixed), st.charge_at_start);
          p.emplace_back(std::max(st.start, st.end), st.charge_at_end);
          if (recharge) track.recharge_ends.push_back(st.end);
          track.legs.push_back({st.departure, st.arrival, st.start, st.end});
        }
        // Keep times non-decreasing so lookups stay well defined.
        for (std::size_t k = 1; k < p.size(); ++k)
          p[k].first = std::max(p[k].first, p[k - 1].first);
      }
    }
    // Only a queue that changed is sent (or any, to a UAV that asked for a plan); the first
    // plan reaches everyone.
    const agent::TaskQueue& held = track.issued.back();
    if (held.plan_version > 0 && held.steps == queue.steps && !track.resync_requested) continue;
    issue(i, std::move(queue), now);
  }
}

void MissionControl::Impl::issue(std::size_t i, agent::TaskQueue queue, double now) {
  UavTrack& track = uavs[i];
  if (track.resync_requested) {
    track.answered_version = queue.plan_version;
    track.answered_while_awaiting = track.last.awaiting_plan;
  }
  track.resync_requested = false;
  track.issued.push_back(queue);
  say(QueueIssued{now, std::move(queue)});
}

}  // namespace linecrew::mission
