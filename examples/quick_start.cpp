#include <iostream>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/io/output.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/planner/planner.hpp"

int main(int argc, char** argv) {
  using namespace linecrew;
  try {
    const model::Scenario scenario =
        argc > 1 ? io::load_scenario(argv[1])  // pointer-precise errors
                 : planner::generate_scenario({.uavs = 3, .tasks = 8, .seed = 1});
    const model::Problem problem = model::make_problem(scenario);  // actions → tasks, start state
    auto planner = planner::make_planner("greedy");                // or "exact" for small fleets
    const planner::PlanResult result = planner->plan(problem, {});
    for (const auto& v : check::validate(problem, result.plan))  // the one validator
      std::cout << check::describe(v) << "\n";
    const auto cost = check::evaluate(problem, result.plan);  // the one objective
    std::cout << "makespan " << cost.makespan << " s, objective " << cost.total << "\n";
    io::write_json_file("plan.json", io::to_json(result.plan));
  } catch (const io::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const io::OutputError& e) {  // plan.json could not be written
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
