// `linecrew plan SCENARIO`: plan a scenario with a named planner and print a short summary.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::cli {
namespace {

struct PlanArgs {
  std::string scenario;
  std::string state;
  std::string planner = "greedy";
  std::string objective = "default";
  double time_limit = 10.0;
  double gap = 0.0;
  std::uint64_t node_limit = 0;
  bool no_improve = false;
  std::string output;
};

planner::PlannerOptions planner_options(const PlanArgs& args, const model::Problem& problem) {
  planner::PlannerOptions options;
  options.time_limit_seconds = args.time_limit;
  options.gap = args.gap;
  options.node_limit = args.node_limit;
  options.improve = !args.no_improve;
  options.weights = objective_weights(args.objective, problem.scenario);
  // The front end may read the wall clock; the library only sees what it is given.
  options.clock = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  return options;
}

/// The summary lines; ids from the scenario pass through terminal_safe.
void print_summary(std::ostream& out, const planner::Planner& planner,
                   const model::Problem& problem, const planner::PlanResult& result,
                   const check::ObjectiveBreakdown& terms,
                   const std::vector<check::Violation>& violations) {
  int recharges = 0;
  for (const auto& u : result.plan.uavs) {
    for (const auto& s : u.steps) recharges += s.kind == model::StepKind::recharge ? 1 : 0;
  }
  const auto& stats = result.stats;
  out << "planner: " << planner.name() << " (" << planner::to_string(stats.status) << ")\n"
      << "tasks: " << problem.tasks.size() << ", unassignable: " << result.plan.unassignable.size()
      << ", recharges: " << recharges << "\n"
      << "makespan: " << terms.makespan << " s\n"
      << "objective: " << terms.total << "\n";
  const auto untried =
      std::count_if(result.plan.unassignable.begin(), result.plan.unassignable.end(),
                    [](const model::Unassignable& u) {
                      return u.reason == model::UnassignableReason::time_limit;
                    });
  if (untried > 0) {
    out << "time limit: stopped before trying " << untried
        << " task(s), listed unassignable (time_limit)\n";
  }
  if (planner.name() == "exact") {
    out << "lower bound: " << stats.lower_bound
        << ", gap: " << 100.0 * planner::relative_gap(stats.objective, stats.lower_bound) << " %"
        << ", nodes: " << stats.nodes << "\n";
  }
  for (const auto& u : result.plan.unassignable) {
    out << "  unassignable " << io::terminal_safe(u.task) << ": " << model::to_string(u.reason)
        << " (" << io::terminal_safe(u.detail) << ")\n";
  }
  out << "valid: " << (violations.empty() ? "yes" : "NO") << "\n";
  for (const auto& v : violations) out << "  " << io::terminal_safe(check::describe(v)) << "\n";
  out << "time: " << stats.elapsed_seconds << " s\n";
}

int run_plan(const PlanArgs& args) {
  const model::Problem problem = load_problem(args.scenario, args.state);
  // Opened before planning, so a bad -o fails at once rather than after the time limit.
  std::optional<io::Output> plan_file;
  if (!args.output.empty()) plan_file.emplace(args.output);
  io::Output out("-");
  auto planner = planner::make_planner(args.planner);
  planner::PlannerOptions options = planner_options(args, problem);
  // A live progress line on a terminal; nothing when stderr is piped.
  const bool live = isatty(STDERR_FILENO) != 0;
  if (live) {
    options.progress = [](const planner::Progress& p) {
      std::cerr << "\r\033[K" << planner::format_progress(p) << std::flush;
    };
  }
  const planner::PlanResult result = planner->plan(problem, options);
  if (live) std::cerr << "\r\033[K" << std::flush;

  const auto terms =
      check::evaluate(problem, result.plan, *options.weights, options.battery_model());
  const auto violations = check::validate(problem, result.plan, options.battery_model());
  print_summary(out.stream(), *planner, problem, result, terms, violations);
  out.commit();
  if (plan_file) {
    plan_file->write(io::to_json_with_timeline(problem, result.plan).dump(2) + '\n');
    plan_file->commit();
  }
  if (!violations.empty()) return static_cast<int>(kInfeasible);
  return static_cast<int>(result.plan.unassignable.empty() ? kOk : kInfeasible);
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan a scenario; exit 1 when some task is unassignable");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--state", args->state, "plan from this fleet state (JSON) instead of the start");
  cmd->add_option("--planner", args->planner, "greedy (default) or exact")
      ->check(CLI::IsMember({"greedy", "exact"}));
  add_objective_option(*cmd, args->objective);
  cmd->add_option("--time-limit", args->time_limit, "seconds (default 10; 0: no limit)")
      ->check(number_in(0.0, kMaxOptionSeconds));
  cmd->add_option("--gap", args->gap, "exact: stop at this relative optimality gap (e.g. 0.01)")
      ->check(number_in(0.0, 1e6));
  cmd->add_option("--node-limit", args->node_limit,
                  "exact: stop after this many search nodes (0: none)")
      ->transform(decimal())
      ->check(whole_number_in(0, 1e15));
  cmd->add_flag("--no-improve", args->no_improve, "greedy: skip the local-search improvement pass");
  cmd->add_option("-o,--output", args->output,
                  "write the plan (JSON, with its derived timeline) here");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] { return run_plan(*args); });
  });
}

}  // namespace linecrew::cli
