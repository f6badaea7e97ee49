// `linecrew view SCENARIO TRACE|PLAN [-o mission.html]`: the mission replay page, one
// self-contained HTML file (docs/viz.md, "Replay page"), of a simulator trace or of a plan.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/io/output.hpp"
#include "linecrew/viz/html_viewer.hpp"
#include "linecrew/viz/trace_chart.hpp"

namespace linecrew::cli {
namespace {

struct ViewOptions {
  std::string scenario;
  std::string input;
  std::string output = "mission.html";
  std::string title;
  std::size_t max_points = viz::ViewerOptions{}.max_points;
};

int run_view(const ViewOptions& o) {
  return run_reporting_input_errors(std::cerr, [&] {
    const model::Problem problem = load_problem(o.scenario, "");
    const bool trace = looks_like_trace(o.input);
    io::Output out(o.output);  // a bad -o fails before the work
    viz::ViewerOptions options;
    options.title = o.title;
    options.max_points = o.max_points;
    out.write(trace ? viz::render_viewer_html(problem.scenario, read_trace_file(o.input), options)
                    : viz::render_viewer_html(problem, read_plan_file(o.input), options));
    out.commit();
    return int{kOk};
  });
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "write a self-contained HTML page replaying a simulator trace or a plan: site map, Gantt "
      "chart, per-UAV charge and status, event log on one time cursor");
  cmd->add_option("scenario", options->scenario, "scenario JSON file")->required();
  cmd->add_option("trace_or_plan", options->input,
                  "simulator trace (JSON lines, linecrew simulate -o) or plan JSON file")
      ->required();
  cmd->add_option("-o,--output", options->output, "output HTML file ('-': standard output)")
      ->capture_default_str();
  cmd->add_option("--title", options->title, "page title (default: the scenario's name)");
  cmd->add_option("--max-points", options->max_points,
                  "most position and charge points kept over all UAVs; above it the "
                  "simplification tolerances double until the data fits")
      ->transform(decimal())
      ->check(CLI::Range(std::size_t{1000}, std::size_t{100000000}))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = run_view(*options); });
}

}  // namespace linecrew::cli
