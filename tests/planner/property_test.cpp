// Property test: every generated scenario gets a plan the validator accepts, and every open
// task is either planned or listed unassignable with a reason.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <string>

#include <algorithm>
#include <map>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/problem_index.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/planner/replanning.hpp"

namespace linecrew::planner {
namespace {

GeneratorOptions options_for(std::uint64_t i) {
  GeneratorOptions g;
  static const int kUavs[] = {1, 2, 3, 4, 6, 10};
  static const int kTasks[] = {1, 3, 6, 10, 20, 40};
  g.uavs = kUavs[i % 6];
  g.tasks = kTasks[(i / 6) % 6];
  g.seed = 1000 + i;
  g.tight_batteries = (i % 5) != 0;
  g.coalitions = (i % 7) != 0;
  g.tools = (i % 11) != 0;
  g.arrival_spread = (i % 3 == 0) ? 300.0 : 0.0;
  return g;
}

/// Some scenarios get bare fragment-policy tasks too (the generator makes none).
model::Scenario scenario_for(std::uint64_t i) {
  model::Scenario s = generate_scenario(options_for(i));
  if (i % 4 == 1 && !s.uavs.empty()) {
    model::Task t;
    t.id = std::to_string(i);
    t.id.insert(0, 1, 'F');
    t.action_id = t.id;
    t.capability = "inspect";
    t.position = s.world.workers.front().position + model::Vec3(0, 0, 10);
    t.duration = 50.0 + static_cast<double>((i * 37) % 400);
    t.split = model::SplitPolicy::fragment;
    t.fragment_overhead = 5.0;
    t.crew_size = (i % 8 == 1) ? 2 : 1;
    if (t.crew_size == 2)
      t.viewpoints = {t.position + model::Vec3(5, 0, 0), t.position - model::Vec3(5, 0, 0)};
    s.tasks.push_back(t);
  }
  return s;
}

/// The fleet state at `t` if `plan` were executed exactly: UAVs between steps are taken at the
/// end of their last finished step (ready at t), UAVs executing are mid-task (work in progress).
model::Problem mid_mission(const model::Problem& problem, const model::Plan& plan, double t) {
  model::Problem out = problem;
  out.state.time = t;
  const check::ProblemIndex index(problem);
  std::map<std::string, double> finished_until;  // task → latest piece end
  std::map<std::string, bool> unfinished;
  std::map<std::string, double> done;
  for (const auto& up : plan.uavs) {
    model::UavState& s = *std::find_if(out.state.uavs.begin(), out.state.uavs.end(),
                                       [&](const model::UavState& x) { return x.uav == up.uav; });
    const auto tl = check::derive_uav_timeline(index, *problem.scenario.find_uav(up.uav),
                                               *problem.state.find(up.uav), up.steps);
    s.ready_time = std::max(s.ready_time, t);
    for (std::size_t k = 0; k < up.steps.size(); ++k) {
      const model::Step& st = up.steps[k];
      const check::StepTiming& tm = tl.steps[k];
      if (st.kind == model::StepKind::execute) {
        if (st.end > t) unfinished[st.task] = true;
        if (st.start < t && st.end > t) {
          s.position = tm.at;
          s.charge = tm.charge_at_start -
                     (tm.charge_at_start - tm.charge_at_end) * (t - st.start) / st.length;
          s.tool = tm.tool_before;
          s.landed = false;
          s.current_task = st.task;
          s.current_slot = st.slot;
          done[st.task] = st.offset + (t - st.start);
          break;
        }
      }
      if (tm.departure >= t) break;  // not yet left for this step: stay as after the previous one
      s.position = tm.at;
      s.charge = tm.charge_at_end;
      s.tool = tm.tool_after;
      s.landed = tm.landed_after;
      if (st.end > t) {
        s.ready_time = st.end;  // busy until the step ends (travel, recharge, pick/drop)
        break;
      }
    }
  }
  for (const auto& task : problem.tasks) {
    const bool planned_somewhere =
        std::any_of(plan.uavs.begin(), plan.uavs.end(), [&](const model::UavPlan& up) {
          return std::any_of(up.steps.begin(), up.steps.end(),
                             [&](const model::Step& st) { return st.task == task.id; });
        });
    if (planned_somewhere && !unfinished.count(task.id)) {
      out.state.progress.push_back({task.id, task.duration, true});
    } else if (done.count(task.id) && task.split != model::SplitPolicy::fragment) {
      out.state.progress.push_back({task.id, done[task.id], false});
    }
  }
  // Fragment tasks with work in progress are out of this simple model: drop their current work.
  for (auto& s : out.state.uavs) {
    if (s.current_task && !out.state.progress_of(*s.current_task)) s.current_task.reset();
  }
  return out;
}

void expect_feasible(const std::string& name, const model::Problem& problem,
                     const model::Plan& plan) {
  const auto violations = check::validate(problem, plan);
  for (const auto& v : violations) ADD_FAILURE() << name << ": " << check::describe(v);
}

void check_scenario(std::uint64_t i) {
  const model::Scenario scenario = scenario_for(i);
  const model::Problem problem = model::make_problem(scenario);
  GreedyPlanner planner;
  PlannerOptions options;
  options.improvement_iterations = 200;
  const PlanResult result = planner.plan(problem, options);
  if (i % 3 == 2) {
    // Replan from the middle of the mission.
    const double makespan = check::evaluate(problem, result.plan).makespan;
    const model::Problem now =
        mid_mission(problem, result.plan, problem.state.time + makespan / 2.0);
    const PlanResult again = replan(now, options);
    expect_feasible(scenario.name + " (replan at half time)", now, again.plan);
  }
  const auto violations = check::validate(problem, result.plan);
  for (const auto& v : violations) ADD_FAILURE() << scenario.name << ": " << check::describe(v);
  std::set<std::string> planned;
  for (const auto& u : result.plan.uavs) {
    for (const auto& s : u.steps) {
      if (s.kind == model::StepKind::execute) planned.insert(s.task);
    }
  }
  for (const auto& u : result.plan.unassignable) {
    EXPECT_FALSE(u.detail.empty()) << scenario.name << ": " << u.task;
    planned.insert(u.task);
  }
  for (const auto& t : problem.tasks)
    EXPECT_TRUE(planned.count(t.id)) << scenario.name << ": " << t.id;
}

TEST(PlannerProperty, GeneratedScenariosAreFeasible) {
  for (std::uint64_t i = 0; i < 300; ++i) {
    check_scenario(i);
    if (HasFailure()) return;
  }
}

// The full run: `LINECREW_FULL_PROPERTY_TESTS=1 ctest -R PlannerPropertyFull`.
TEST(PlannerPropertyFull, TenThousandScenarios) {
  const char* full = std::getenv("LINECREW_FULL_PROPERTY_TESTS");
  if (!full || std::string(full) != "1") GTEST_SKIP() << "set LINECREW_FULL_PROPERTY_TESTS=1";
  for (std::uint64_t i = 0; i < 10000; ++i) {
    check_scenario(100000 + i);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace linecrew::planner
