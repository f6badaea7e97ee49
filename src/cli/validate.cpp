// `linecrew validate SCENARIO PLAN [--state STATE] [--objective default|makespan] [--json]`:
// check a plan against a scenario and report every violation and the objective.
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"

namespace linecrew::cli {
namespace {

struct ValidateOptions {
  std::string scenario;
  std::string plan;
  std::string state;
  std::string objective;
  bool json = false;
};

nlohmann::json breakdown_json(const check::ObjectiveBreakdown& b) {
  return {{"makespan", b.makespan},
          {"weighted_completion", b.weighted_completion},
          {"travel_distance", b.travel_distance},
          {"type_cost", b.type_cost},
          {"interruption", b.interruption},
          {"deadline_excess", b.deadline_excess},
          {"unassigned", b.unassigned},
          {"crew_shortfall", b.crew_shortfall},
          {"total", b.total}};
}

int run_validate(const ValidateOptions& o) {
  return run_reporting_input_errors(std::cerr, [&] {
    const model::Problem problem = load_problem(o.scenario, o.state);
    const model::Plan plan = read_plan_file(o.plan);
    io::Output stdout_text("-");
    std::ostream& out = stdout_text.stream();
    const auto violations = check::validate(problem, plan);
    const auto weights = objective_weights(o.objective, problem.scenario);
    const check::ObjectiveBreakdown objective = check::evaluate(problem, plan, weights);
    if (o.json) {
      nlohmann::json report = {{"feasible", violations.empty()},
                               {"objective", breakdown_json(objective)},
                               {"objective_name", o.objective},
                               {"violations", nlohmann::json::array()}};
      for (const auto& v : violations) {
        report["violations"].push_back({{"rule", std::string(check::to_string(v.rule))},
                                        {"uav", v.uav},
                                        {"step", v.step},
                                        {"task", v.task},
                                        {"message", v.message},
                                        {"description", check::describe(v)}});
      }
      out << report.dump(2) << '\n';
    } else {
      for (const auto& v : violations) out << io::terminal_safe(check::describe(v)) << '\n';
      out << (violations.empty()
                  ? "feasible"
                  : "infeasible: " + std::to_string(violations.size()) + " violation(s)")
          << '\n';
      out << "objective (" << o.objective << "): total " << objective.total << '\n';
      const nlohmann::json terms = breakdown_json(objective);
      for (auto it = terms.begin(); it != terms.end(); ++it) {
        if (it.key() != "total")
          out << "  " << it.key() << ": " << it.value().get<double>() << '\n';
      }
    }
    stdout_text.commit();
    return violations.empty() ? int{kOk} : int{kInfeasible};
  });
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  // Options live as long as the app: the callback runs after parsing, from app.parse().
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "check a plan against a scenario; exit 0 feasible, 1 infeasible, 2 bad input");
  cmd->add_option("scenario", options->scenario, "scenario JSON file")->required();
  cmd->add_option("plan", options->plan, "plan JSON file")->required();
  cmd->add_option("--state", options->state,
                  "fleet state JSON file replacing the scenario's initial state");
  add_objective_option(*cmd, options->objective);
  cmd->add_flag("--json", options->json, "print the report as JSON");
  cmd->callback([options, &exit_code] { exit_code = run_validate(*options); });
}

}  // namespace linecrew::cli
