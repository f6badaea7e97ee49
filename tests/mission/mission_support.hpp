#pragma once
// Mission control driven alone by scripted messages: a small scenario, beacons and outcomes
// made by hand, every record kept.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "linecrew/mission/mission_control.hpp"

namespace linecrew::testing {

/// One station at the origin, two inspect UAVs landed on it, one inspection of two waypoints
/// (tasks "I/wp0", "I/wp1").
inline model::Scenario two_uav_scenario() {
  using model::Vec3;
  model::Scenario s;
  s.name = "scripted";
  s.world.stations = {{"S1", Vec3(0, 0, 0)}};
  for (int i = 0; i < 2; ++i) {
    model::Uav u;
    u.id = "U" + std::to_string(i + 1);
    u.type = "SafetyACW";
    u.capabilities = {"inspect"};
    u.speed = 5;
    u.home_station = "S1";
    u.start_position = Vec3(0, 0, 0);
    u.battery = {1000, 50, 1, 1, 1, 10, 5};
    s.uavs.push_back(u);
  }
  s.actions.push_back({"I", 1.0, 0.0, std::nullopt,
                       model::InspectRequest{{Vec3(20, 0, 10), Vec3(0, 30, 10)}, 5.0}});
  return s;
}

/// MissionControl with every record it said, in order, and helpers to script the agents.
class Script {
 public:
  explicit Script(model::Scenario scenario, mission::MissionConfig config = {})
      : control(std::move(scenario), std::move(config)) {}

  void tick(double t) {
    control.tick(t);
    collect();
  }
  void hear(const agent::Beacon& b, double t) {
    control.receive(b, t);
    collect();
  }
  void hear(const agent::TaskOutcome& o, double t) {
    control.receive(o, t);
    collect();
  }
  void request(const mission::CrewRequest& r, double t) {
    control.receive(r, t);
    collect();
  }

  /// The latest queue issued to `uav` (version 0 when none).
  agent::TaskQueue queue(const std::string& uav) const {
    return control.latest_queue(*control.uav_index(uav));
  }
  /// A beacon of `uav` at `t` holding its latest queue, idle and landed where it started.
  agent::Beacon beacon(const std::string& uav, double t) const {
    agent::Beacon b;
    b.uav = uav;
    b.time = t;
    b.plan_version = queue(uav).plan_version;
    b.current_kind = "idle";
    b.charge = 1000;
    b.landed = true;
    return b;
  }
  /// The same, working on step `step` of its queue with `progress` seconds done (airborne).
  agent::Beacon working(const std::string& uav, double t, std::size_t step, double progress) const {
    agent::Beacon b = beacon(uav, t);
    const agent::TaskQueue held = queue(uav);
    const agent::QueuedStep& q = held.steps.at(step);
    b.current_step = static_cast<int>(step);
    b.current_kind = "execute";
    b.current_task = q.step.task;
    b.progress = progress;
    b.position = q.place;
    b.landed = false;
    return b;
  }
  /// The outcome of step `step` of `uav`'s latest queue.
  agent::TaskOutcome outcome(const std::string& uav, std::size_t step, double t,
                             agent::OutcomeKind kind, std::string reason = {}) const {
    const agent::TaskQueue q = queue(uav);
    const double work = kind == agent::OutcomeKind::success ? q.steps.at(step).step.length : 0.0;
    return agent::outcome_of(q, step, uav, t, kind, work, std::move(reason));
  }
  /// An outcome made by hand (e.g. replayed from before a restart): `work` seconds of `task`
  /// slot 0 done by step `step` of plan `version`, a success sent at `t`.
  static agent::TaskOutcome done_outcome(const std::string& uav, double t, std::uint64_t version,
                                         int step, const std::string& task, double work) {
    agent::TaskOutcome o;
    o.uav = uav;
    o.time = t;
    o.plan_version = version;
    o.step_index = step;
    o.task = task;
    o.work_done = work;
    return o;
  }
  /// Index of the first execute step of `uav`'s latest queue, or -1.
  int first_execute(const std::string& uav) const {
    const auto steps = queue(uav).steps;
    for (std::size_t k = 0; k < steps.size(); ++k)
      if (steps[k].step.kind == model::StepKind::execute) return static_cast<int>(k);
    return -1;
  }

  template <typename R>
  std::vector<R> all() const {
    std::vector<R> out;
    for (const auto& r : log)
      if (const R* x = std::get_if<R>(&r)) out.push_back(*x);
    return out;
  }
  /// Replans listing `trigger`.
  int replans_with(mission::Trigger trigger) const {
    int n = 0;
    for (const auto& r : control.replans())
      n += std::count(r.triggers.begin(), r.triggers.end(), trigger) > 0 ? 1 : 0;
    return n;
  }
  /// Does any queue issued after record `from` hold a step of `task`?
  bool planned_after(std::size_t from, const std::string& task) const {
    for (std::size_t k = from; k < log.size(); ++k)
      if (const auto* q = std::get_if<mission::QueueIssued>(&log[k]))
        for (const auto& s : q->queue.steps)
          if (s.step.task == task) return true;
    return false;
  }

  mission::MissionControl control;
  std::vector<mission::MissionRecord> log;

 private:
  void collect() {
    for (auto& r : control.take_records()) log.push_back(std::move(r));
  }
};

}  // namespace linecrew::testing
