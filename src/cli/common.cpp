// Shared plumbing of the subcommands (see common.hpp).
#include "common.hpp"

#include <fstream>
#include <ostream>
#include <sstream>

#include "linecrew/io/json.hpp"

namespace linecrew::cli {
namespace {

// Run a loader, attaching the path to any InputError so messages name the file once.
template <typename Fn>
auto with_path(const std::filesystem::path& path, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const io::InputError& e) {
    throw FileInputError{path, e};
  }
}

// Read the file, reporting unreadable files and syntax errors without repeating the path
// (io::read_json_file puts it in the reason for library callers; here the prefix has it).
nlohmann::json read_json(const std::filesystem::path& path) {
  return with_path(path, [&] {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw io::InputError("", "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return io::parse_json_text(text.str());
  });
}

}  // namespace

void print_input_error(std::ostream& err, const FileInputError& e) {
  err << "error: " << e.path.string() << ": ";
  if (!e.error.pointer().empty()) err << e.error.pointer() << ": ";
  err << e.error.reason() << '\n';
}

model::Scenario read_scenario_file(const std::filesystem::path& path) {
  const nlohmann::json json = read_json(path);
  return with_path(path, [&] { return io::scenario_from_json(json); });
}

model::Plan read_plan_file(const std::filesystem::path& path) {
  const nlohmann::json json = read_json(path);
  return with_path(path, [&] { return io::plan_from_json(json); });
}

model::FleetState read_fleet_state_file(const std::filesystem::path& path,
                                        const model::Problem& problem) {
  const nlohmann::json json = read_json(path);
  return with_path(path, [&] {
    model::FleetState state = io::fleet_state_from_json(json);
    io::check_fleet_state(problem, state);
    return state;
  });
}

model::Problem load_problem(const std::filesystem::path& scenario_path,
                            const std::filesystem::path& state_path) {
  model::Problem problem = model::make_problem(read_scenario_file(scenario_path));
  if (!state_path.empty()) problem.state = read_fleet_state_file(state_path, problem);
  return problem;
}

bool looks_like_trace(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  while (std::getline(in, first) && first.find_first_not_of(" \t\r") == std::string::npos) {
  }
  const auto json = nlohmann::json::parse(first, nullptr, /*allow_exceptions=*/false);
  return json.is_object() && json.contains("type");
}

CLI::Option* add_objective_option(CLI::App& command, std::string& name) {
  name = kObjectiveNames[0];
  return command
      .add_option("--objective", name,
                  "objective weights: the scenario's (default) or makespan only")
      ->check(CLI::IsMember({kObjectiveNames[0], kObjectiveNames[1]}))
      ->capture_default_str();
}

model::ObjectiveWeights objective_weights(const std::string& name,
                                          const model::Scenario& scenario) {
  return name == "makespan" ? model::ObjectiveWeights::makespan_only() : scenario.weights;
}

CLI::Validator positive() {
  return CLI::Validator(
      [](const std::string& text) {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(text, value);
        return number && value > 0.0 ? std::string() : "must be a number > 0, got " + text;
      },
      "> 0", "positive");
}

CLI::Validator non_negative() {
  return CLI::Validator(
      [](const std::string& text) {
        double value = 0.0;
        const bool number = CLI::detail::lexical_cast(text, value);
        return number && value >= 0.0 ? std::string() : "must be a number >= 0, got " + text;
      },
      ">= 0", "non-negative");
}

}  // namespace linecrew::cli
