// `linecrew map SCENARIO [--plan PLAN | --trace TRACE] [-o FILE.svg]`: a top-down SVG map of the
// site, with each UAV's planned path (plan) or flown path (simulator trace).
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "linecrew/viz/trace_chart.hpp"

namespace linecrew::cli {
namespace {

struct MapOptions {
  std::string scenario;
  std::string plan;
  std::string trace;
  std::string output;
  double width = 900.0;
};

int run_map(const MapOptions& o) {
  return run_reporting_input_errors(std::cerr, [&] {
    const model::Problem problem = load_problem(o.scenario, "");
    io::Output out(o.output);
    viz::MapOverlay overlay;
    if (!o.plan.empty()) overlay = viz::paths_from_plan(problem, read_plan_file(o.plan));
    if (!o.trace.empty())
      overlay = viz::paths_from_trace(problem.scenario, read_trace_file(o.trace));
    overlay.width = o.width;
    out.write(viz::render_map_svg(problem.scenario, overlay));
    out.commit();
    return int{kOk};
  });
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* cmd = app.add_subcommand(
      "map", "draw a top-down SVG map of a scenario (and a plan's or a trace's paths)");
  cmd->add_option("scenario", options->scenario, "scenario JSON file")->required();
  CLI::Option* plan =
      cmd->add_option("--plan", options->plan, "plan JSON file whose UAV paths to draw");
  cmd->add_option("--trace", options->trace,
                  "simulator trace (JSON lines) whose flown UAV paths to draw")
      ->excludes(plan);
  cmd->add_option("-o,--output", options->output, "output SVG file (default: standard output)");
  cmd->add_option("--width", options->width, "picture width in pixels")
      ->check(CLI::Range(300.0, 10000.0))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = run_map(*options); });
}

}  // namespace linecrew::cli
