// The paper's Fig. 3 mission: two UAVs and four actions — deliver a tool, inspect, monitor a
// worker, inspect again. Only UAV-1 can deliver, and the monitoring outlasts one battery, so
// UAV-2 breaks off to recharge and UAV-1 takes its role over after a wait.
//
// Prints the plan and writes fig3_scenario.json, fig3_plan.json and fig3_gantt.svg to the
// current directory.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/timeline.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/greedy_planner.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/text_gantt.hpp"

using namespace linecrew;

namespace {

// A UAV with a small battery: 200 units, 20 reserve; travel 1/s, hover 0.8/s, work 1.2/s.
model::Uav make_uav(const std::string& id, const std::string& type,
                    std::vector<std::string> capabilities) {
  model::Uav uav;
  uav.id = id;
  uav.type = type;
  uav.capabilities = std::move(capabilities);
  uav.speed = 5.0;
  uav.home_station = "S1";
  uav.battery = {.capacity = 200,
                 .reserve = 20,
                 .travel_rate = 1.0,
                 .hover_rate = 0.8,
                 .work_rate = 1.2,
                 .recharge_fixed_time = 30,
                 .recharge_rate = 2.0};
  return uav;
}

model::Scenario fig3_scenario() {
  model::Scenario s;
  s.name = "Fig. 3: two UAVs, four actions";
  s.world.stations = {{"S1", {0, 0, 0}}, {"S2", {90, 10, 0}}};
  s.world.depots = {{"D1", {20, 0, 0}, {"clamp"}}};
  s.world.workers = {{"W1", {100, 0, 0}}};
  s.uavs = {make_uav("UAV-1", "PhysicalACW", {"deliver", "inspect", "monitor"}),
            make_uav("UAV-2", "SafetyACW", {"monitor", "inspect"})};
  s.actions = {
      {"A1-deliver", 1.0, 0.0, std::nullopt, model::DeliverRequest{"clamp", "W1", 5.0}},
      {"A2-inspect", 1.0, 0.0, std::nullopt,
       model::InspectRequest{{{60, 30, 10}, {70, 30, 10}}, 5.0}},
      {"A3-monitor", 1.0, 0.0, std::nullopt, model::MonitorRequest{"W1", 1, 5.0, 3.0, 250.0}},
      {"A4-inspect", 1.0, 0.0, std::nullopt,
       model::InspectRequest{{{40, -30, 10}, {50, -30, 10}}, 5.0}},
  };
  return s;
}

}  // namespace

int main() {
  const model::Scenario scenario = fig3_scenario();
  const model::Problem problem = model::make_problem(scenario);  // actions → tasks, initial state

  planner::GreedyPlanner greedy;
  const planner::PlanResult result = greedy.plan(problem, {});

  // The validator and the objective are the same ones every planner and the CLI use.
  const auto violations = check::validate(problem, result.plan);
  const auto objective = check::evaluate(problem, result.plan);

  std::printf("%s\n\n", scenario.name.c_str());
  const auto timelines = check::derive_timeline(problem, result.plan);
  for (std::size_t u = 0; u < result.plan.uavs.size(); ++u) {
    const auto& uav_plan = result.plan.uavs[u];
    std::printf("%s\n", uav_plan.uav.c_str());
    for (std::size_t i = 0; i < uav_plan.steps.size(); ++i) {
      const auto& step = uav_plan.steps[i];
      const auto& t = timelines[u].steps[i];
      const std::string what = step.kind == model::StepKind::execute ? step.task
                               : !step.station.empty()               ? step.station
                                                                     : step.tool;
      std::printf("  %-9s %-22s %7.1f → %7.1f s   charge %6.1f → %6.1f\n",
                  std::string(model::to_string(step.kind)).c_str(), what.c_str(), step.start,
                  step.end, t.charge_at_start, t.charge_at_end);
    }
  }
  std::printf("\nmakespan %.1f s, objective %.1f, %zu unassignable, %s\n\n", objective.makespan,
              objective.total, result.plan.unassignable.size(),
              violations.empty() ? "valid" : "INVALID");
  for (const auto& v : violations) std::printf("  %s\n", check::describe(v).c_str());

  const viz::GanttChart chart = viz::gantt_from_plan(problem, result.plan);
  std::cout << viz::render_gantt_text(chart, 90) << "\n";
  std::ofstream("fig3_gantt.svg") << viz::render_gantt_svg(chart);
  io::write_json_file("fig3_scenario.json", io::to_json(scenario));
  io::write_json_file("fig3_plan.json", io::to_json_with_timeline(problem, result.plan));
  std::printf("wrote fig3_gantt.svg, fig3_scenario.json, fig3_plan.json\n");
  return violations.empty() && result.plan.unassignable.empty() ? 0 : 1;
}
