// `linecrew plan SCENARIO`: plan a scenario with a named planner and print a short summary.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/exact_planner.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::cli {

void add_plan_command(CLI::App& app, int& exit_code) {
  struct Args {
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
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan a scenario; exit 1 when some task is unassignable");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--state", args->state, "plan from this fleet state (JSON) instead of the start");
  cmd->add_option("--planner", args->planner, "greedy (default) or exact")
      ->check(CLI::IsMember({"greedy", "exact"}));
  add_objective_option(*cmd, args->objective);
  cmd->add_option("--time-limit", args->time_limit, "seconds (default 10; 0: no limit)")
      ->check(non_negative());
  cmd->add_option("--gap", args->gap, "exact: stop at this relative optimality gap (e.g. 0.01)")
      ->check(non_negative());
  cmd->add_option("--node-limit", args->node_limit,
                  "exact: stop after this many search nodes (0: none)");
  cmd->add_flag("--no-improve", args->no_improve, "greedy: skip the local-search improvement pass");
  cmd->add_option("-o,--output", args->output,
                  "write the plan (JSON, with its derived timeline) here");
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      const model::Problem problem = load_problem(args->scenario, args->state);
      auto planner = planner::make_planner(args->planner);
      planner::PlannerOptions options;
      options.time_limit_seconds = args->time_limit;
      options.gap = args->gap;
      options.node_limit = args->node_limit;
      options.improve = !args->no_improve;
      options.weights = objective_weights(args->objective, problem.scenario);
      // The front end may read the wall clock; the library only sees what it is given.
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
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
      int recharges = 0;
      for (const auto& u : result.plan.uavs) {
        for (const auto& s : u.steps) recharges += s.kind == model::StepKind::recharge ? 1 : 0;
      }
      const auto& stats = result.stats;
      std::cout << "planner: " << planner->name() << " (" << planner::to_string(stats.status)
                << ")\n"
                << "tasks: " << problem.tasks.size()
                << ", unassignable: " << result.plan.unassignable.size()
                << ", recharges: " << recharges << "\n"
                << "makespan: " << terms.makespan << " s\n"
                << "objective: " << terms.total << "\n";
      if (planner->name() == "exact") {
        std::cout << "lower bound: " << stats.lower_bound
                  << ", gap: " << 100.0 * planner::relative_gap(stats.objective, stats.lower_bound)
                  << " %"
                  << ", nodes: " << stats.nodes << "\n";
      }
      for (const auto& u : result.plan.unassignable) {
        std::cout << "  unassignable " << u.task << ": " << model::to_string(u.reason) << " ("
                  << u.detail << ")\n";
      }
      std::cout << "valid: " << (violations.empty() ? "yes" : "NO") << "\n";
      for (const auto& v : violations) std::cout << "  " << check::describe(v) << "\n";
      std::cout << "time: " << stats.elapsed_seconds << " s\n";
      if (!args->output.empty())
        io::write_json_file(args->output, io::to_json_with_timeline(problem, result.plan));
      if (!violations.empty()) return static_cast<int>(kInfeasible);
      return static_cast<int>(result.plan.unassignable.empty() ? kOk : kInfeasible);
    });
  });
}

}  // namespace linecrew::cli
