// `linecrew gantt SCENARIO PLAN_OR_TRACE [-o FILE.svg] [--text] [--width N] [--state STATE]`: draw
// a plan or a simulator trace (`linecrew simulate --trace`) as a Gantt chart (SVG, or ASCII for
// terminals). A plan needs its scenario to derive times; a trace needs it for labels and types.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/text_gantt.hpp"
#include "linecrew/viz/trace_chart.hpp"

namespace linecrew::cli {
namespace {

struct GanttOptions {
  std::string scenario;
  std::string input;
  std::string state;
  std::string output;
  bool text = false;
  int width = 100;
};

int run_gantt(const GanttOptions& o) {
  return run_reporting_input_errors(std::cerr, [&] {
    const model::Problem problem = load_problem(o.scenario, o.state);
    const bool trace = looks_like_trace(o.input);
    io::Output out(o.output);
    const viz::GanttChart chart =
        trace ? viz::gantt_from_trace(problem.scenario, read_trace_file(o.input))
              : viz::gantt_from_plan(problem, read_plan_file(o.input));
    out.write(o.text ? viz::render_gantt_text(chart, o.width) : viz::render_gantt_svg(chart));
    out.commit();
    return int{kOk};
  });
}

}  // namespace

void add_gantt_command(CLI::App& app, int& exit_code) {
  // Options live as long as the app: the callback runs after parsing, from app.parse().
  auto options = std::make_shared<GanttOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gantt",
      "draw a plan or a simulator trace as a Gantt chart: SVG (default) or plain text (--text)");
  cmd->add_option("scenario", options->scenario, "scenario JSON file")->required();
  cmd->add_option("plan_or_trace", options->input,
                  "plan JSON file, or simulator trace (JSON lines, linecrew simulate --trace)")
      ->required();
  cmd->add_option("--state", options->state,
                  "fleet state JSON file replacing the scenario's initial state");
  cmd->add_option("-o,--output", options->output, "output file (default: standard output)");
  cmd->add_flag("--text", options->text, "plain-text Gantt for terminals instead of SVG");
  cmd->add_option("--width", options->width, "columns of the text Gantt")
      ->transform(decimal())
      ->check(CLI::Range(40, 1000))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = run_gantt(*options); });
}

}  // namespace linecrew::cli
