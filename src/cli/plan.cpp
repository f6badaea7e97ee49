// `linecrew plan SCENARIO`: plan a scenario with a named planner and print a short summary.
#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/planner.hpp"

namespace linecrew::cli {

void add_plan_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::string scenario;
    std::string planner = "greedy";
    std::string objective = "default";
    double time_limit = 10.0;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan a scenario; exit 1 when some task is unassignable");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--planner", args->planner, "planner name")
      ->check(CLI::IsMember({"greedy", "exact"}));
  cmd->add_option("--objective", args->objective, "objective weights")
      ->check(CLI::IsMember({"default", "makespan"}));
  cmd->add_option("--time-limit", args->time_limit, "seconds")->check(CLI::NonNegativeNumber);
  cmd->add_option("-o,--output", args->output, "write the plan (JSON) here");
  cmd->callback([args, &exit_code] {
    try {
      const model::Problem problem = model::make_problem(io::load_scenario(args->scenario));
      auto planner = planner::make_planner(args->planner);
      if (!planner) {
        std::cerr << "unknown planner \"" << args->planner << "\"\n";
        exit_code = kBadInput;
        return;
      }
      planner::PlannerOptions options;
      options.time_limit_seconds = args->time_limit;
      if (args->objective == "makespan") options.weights = model::ObjectiveWeights::makespan_only();
      // The front end may use the wall clock; the library only reads what it is given.
      options.clock = [] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
      };
      const planner::PlanResult result = planner->plan(problem, options);
      const auto weights = options.weights.value_or(problem.scenario.weights);
      const auto terms = check::evaluate(problem, result.plan, weights, options.battery_model());
      int recharges = 0;
      for (const auto& u : result.plan.uavs) {
        for (const auto& s : u.steps) recharges += s.kind == model::StepKind::recharge ? 1 : 0;
      }
      std::cout << "planner: " << planner->name() << " (" << planner::to_string(result.stats.status)
                << ")\n"
                << "makespan: " << terms.makespan << " s\n"
                << "objective: " << terms.total << "\n"
                << "recharges: " << recharges << "\n"
                << "unassignable: " << result.plan.unassignable.size() << "\n";
      for (const auto& u : result.plan.unassignable) {
        std::cout << "  " << u.task << ": " << model::to_string(u.reason) << " (" << u.detail
                  << ")\n";
      }
      std::cout << "time: " << result.stats.elapsed_seconds << " s\n";
      if (!args->output.empty()) io::write_json_file(args->output, io::to_json(result.plan));
      exit_code = result.plan.unassignable.empty() ? kOk : kInfeasible;
    } catch (const io::InputError& e) {
      std::cerr << e.what() << "\n";
      exit_code = kBadInput;
    } catch (const std::invalid_argument& e) {
      std::cerr << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace linecrew::cli
