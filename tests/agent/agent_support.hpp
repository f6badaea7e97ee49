#pragma once
// Queue builders and a tick runner shared by the agent tests.

#include <string>
#include <utility>
#include <vector>

#include "linecrew/agent/agent.hpp"
#include "linecrew/model/task.hpp"

namespace linecrew::agent::test {

using model::StepKind;
using model::TaskKind;
using model::Vec3;

inline AgentConfig config() {
  AgentConfig c;
  c.uav_id = "U1";
  c.capacity = 100;
  c.critical_charge = 10;
  c.enough_charge = 20;
  c.watchdog_timeout = 5;
  c.beacon_period = 1;
  c.home_station = "S1";
  c.home_position = Vec3(0, 0, 0);
  c.tool_depots = {{"wrench", Vec3(100, 0, 0)}, {"hammer", Vec3(0, 100, 0)}};
  return c;
}

inline model::Task task(const std::string& id, TaskKind kind, Vec3 pos) {
  model::Task t;
  t.id = id;
  t.kind = kind;
  t.position = pos;
  t.duration = 10;
  return t;
}

inline QueuedStep execute(const model::Task& t, double start, double end, Vec3 place) {
  QueuedStep q;
  q.step.kind = StepKind::execute;
  q.step.task = t.id;
  q.step.length = end - start;
  q.step.start = start;
  q.step.end = end;
  q.place = place;
  q.task = t;
  return q;
}

inline QueuedStep inspect(const std::string& id, Vec3 wp, double start = 0, double length = 10) {
  return execute(task(id, TaskKind::inspect, wp), start, start + length, wp);
}

inline QueuedStep simple(StepKind kind, const std::string& what, Vec3 place, double start = 0,
                         double end = 0) {
  QueuedStep q;
  q.step.kind = kind;
  if (kind == StepKind::recharge || kind == StepKind::wait)
    q.step.station = what;
  else
    q.step.tool = what;
  q.step.start = start;
  q.step.end = end;
  q.place = place;
  return q;
}

inline TaskQueue make_queue(std::uint64_t version, std::vector<QueuedStep> steps) {
  TaskQueue q;
  q.uav = "U1";
  q.plan_version = version;
  q.steps = std::move(steps);
  return q;
}

/// Ticks from `t` in steps of dt until `until`, feeding planner beacons each tick.
struct Runner {
  explicit Runner(AgentBehaviorManager& a) : agent(a) {}
  AgentBehaviorManager& agent;
  double t = 0.0;
  double dt = 1.0;
  bool beacons = true;
  std::vector<TaskOutcome> outcomes;
  void run_until(double until) {
    while (t <= until + 1e-9) {
      if (beacons) agent.receive(PlannerBeacon{t, agent.plan_version()});
      agent.tick(t);
      for (auto& o : agent.take_outcomes()) outcomes.push_back(o);
      t += dt;
    }
  }
};

}  // namespace linecrew::agent::test
