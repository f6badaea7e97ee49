// A realistic power-line site, simulated to the end: three 20 m towers with wires, five UAVs of
// the paper's three types, three workers on the towers, a tool depot and two charging
// stations. The crew asks for actions over time; a battery fault and two communication
// drop-outs (one brief, one long) hit the fleet. The planner replans on the paper's triggers
// and one Agent Behavior Manager per UAV executes its queue.
//
// Prints the summary and writes to the current directory: powerline_scenario.json,
// powerline_events.json, powerline_trace.jsonl, powerline_plan_gantt.svg (the first plan),
// powerline_execution_gantt.svg (what was flown), powerline_map.svg (flown paths) and
// powerline_mission.html (the replay page: open it in a browser).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "linecrew/check/objective.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/sim/events_json.hpp"
#include "linecrew/sim/simulator.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/html_viewer.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "linecrew/viz/trace_chart.hpp"

using namespace linecrew;

namespace {

model::Uav make_uav(std::string id, std::string type, std::vector<std::string> capabilities,
                    double speed, const model::Station& home) {
  model::Uav uav;
  uav.id = std::move(id);
  uav.type = std::move(type);
  uav.capabilities = std::move(capabilities);
  uav.speed = speed;
  uav.home_station = home.id;
  uav.start_position = home.position;
  // Small batteries (roughly ten minutes of flight): recharges and relays are unavoidable.
  uav.battery = {.capacity = 600,
                 .reserve = 60,
                 .travel_rate = 1.0,
                 .hover_rate = 0.9,
                 .work_rate = 1.1,
                 .recharge_fixed_time = 20,
                 .recharge_rate = 3.0};
  return uav;
}

/// Waypoints along the wire between two tower tops, `count` of them, 2 m below the wire.
std::vector<model::Vec3> along_wire(const model::Tower& a, const model::Tower& b, int count) {
  std::vector<model::Vec3> points;
  for (int i = 1; i <= count; ++i) {
    const double f = static_cast<double>(i) / (count + 1);
    model::Vec3 p = a.position + f * (b.position - a.position);
    p.z() = a.height - 2.0;
    points.push_back(p);
  }
  return points;
}

model::Scenario site() {
  model::Scenario s;
  s.name = "Power-line site: three towers, five UAVs";
  s.world.towers = {{"T1", {0, 0, 0}, 20}, {"T2", {150, 20, 0}, 20}, {"T3", {300, 0, 0}, 20}};
  s.world.wires = {{"T1", "T2"}, {"T2", "T3"}};
  s.world.stations = {{"S1", {40, -60, 0}}, {"S2", {240, -60, 0}}};
  s.world.depots = {{"D1", {150, -80, 0}, {"insulator", "clamp"}}};
  s.world.workers = {{"W1", {0, 0, 18}}, {"W2", {150, 20, 18}}, {"W3", {300, 0, 18}}};
  const auto& s1 = s.world.stations[0];
  const auto& s2 = s.world.stations[1];
  s.uavs = {make_uav("UAV-1", "PhysicalACW", {"deliver", "inspect"}, 6.0, s1),
            make_uav("UAV-2", "InspectionACW", {"inspect", "monitor"}, 8.0, s1),
            make_uav("UAV-3", "InspectionACW", {"inspect", "monitor"}, 8.0, s2),
            make_uav("UAV-4", "SafetyACW", {"monitor", "inspect"}, 7.0, s2),
            make_uav("UAV-5", "SafetyACW", {"monitor", "inspect"}, 7.0, s1)};
  const auto& t = s.world.towers;
  // What the crew asks for at the start: inspect the first span, watch the worker on T1.
  s.actions = {
      {"inspect-span-1", 1.0, 0.0, std::nullopt,
       model::InspectRequest{along_wire(t[0], t[1], 6), 8.0}},
      {"watch-W1", 3.0, 0.0, std::nullopt, model::MonitorRequest{"W1", 2, 6.0, 3.0, 900.0}},
  };
  return s;
}

sim::EventTimeline crew_and_faults(const model::Scenario& s) {
  sim::EventTimeline timeline;
  const auto& t = s.world.towers;
  auto add = [&](double time, auto body) { timeline.events.push_back({time, body}); };
  // The crew's gestures over time.
  add(60.0, sim::NewAction{{"insulator-to-W2", 2.0, 60.0, std::nullopt,
                            model::DeliverRequest{"insulator", "W2", 10.0}}});
  add(120.0, sim::NewAction{{"inspect-span-2", 1.0, 120.0, std::nullopt,
                             model::InspectRequest{along_wire(t[1], t[2], 6), 8.0}}});
  add(240.0, sim::NewAction{{"watch-W3", 2.0, 240.0, std::nullopt,
                             model::MonitorRequest{"W3", 1, 6.0, 3.0, 400.0}}});
  // Faults: a brief link drop (absorbed by the watchdog), a battery fault mid-monitor, a long
  // drop-out (the UAV is declared lost, then comes back).
  add(150.0, sim::CommDropout{"UAV-3", 152.0});
  add(300.0, sim::BatteryDrop{"UAV-5", 150.0});
  add(420.0, sim::CommDropout{"UAV-2", 450.0});
  timeline.sort();
  return timeline;
}

}  // namespace

int main() {
  const model::Scenario scenario = site();
  const sim::EventTimeline events = crew_and_faults(scenario);
  io::write_json_file("powerline_scenario.json", io::to_json(scenario));
  io::write_json_file("powerline_events.json", sim::to_json(events));

  sim::StringTraceSink trace;  // kept in memory for the execution chart, written out below
  sim::SimConfig config;       // dt 0.1 s, agents at 10 Hz, watchdog 5 s
  sim::Simulator simulator(scenario, events, config, nullptr, &trace);

  simulator.step();  // the first step makes the initial plan
  const model::Plan first_plan = simulator.plan();
  const sim::Summary& summary = simulator.run();

  std::cout << scenario.name << "\n\n" << sim::format_summary(summary) << "\n";
  std::cout << "replans:\n";
  for (const auto& r : simulator.replans()) {
    std::printf("  t=%7.1f  v%-3llu", r.time, static_cast<unsigned long long>(r.version));
    for (auto trigger : r.triggers)
      std::printf(" %s", std::string(sim::to_string(trigger)).c_str());
    std::printf("\n");
  }

  std::ofstream("powerline_trace.jsonl") << trace.text();

  // Pictures: the first plan, what was actually flown, and the site with the flown paths.
  const model::Problem problem = model::make_problem(scenario);
  std::ofstream("powerline_plan_gantt.svg")
      << viz::render_gantt_svg(viz::gantt_from_plan(problem, first_plan));
  std::istringstream trace_stream(trace.text());
  const viz::TraceData flown = viz::parse_trace(trace_stream);
  viz::GanttChart execution = viz::gantt_from_trace(scenario, flown);
  execution.title = "Execution (simulated, with faults)";
  std::ofstream("powerline_execution_gantt.svg") << viz::render_gantt_svg(execution);
  viz::MapOverlay overlay = viz::paths_from_trace(scenario, flown);
  overlay.title = scenario.name + " - flown paths";
  std::ofstream("powerline_map.svg") << viz::render_map_svg(scenario, overlay);
  std::ofstream("powerline_mission.html") << viz::render_viewer_html(scenario, flown);
  std::printf(
      "\nwrote powerline_scenario.json, powerline_events.json, powerline_trace.jsonl,\n"
      "      powerline_plan_gantt.svg, powerline_execution_gantt.svg, powerline_map.svg,\n"
      "      powerline_mission.html (open it in a browser to replay the mission)\n");
  const bool all_accounted = summary.tasks_done + summary.tasks_failed +
                                 summary.tasks_unassignable + summary.tasks_cancelled ==
                             static_cast<int>(summary.tasks.size());
  return all_accounted && !summary.timed_out ? 0 : 1;
}
