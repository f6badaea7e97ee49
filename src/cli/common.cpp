// Shared plumbing of the subcommands (see common.hpp).
#include "common.hpp"

#include <algorithm>

#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <sstream>

#include "linecrew/io/json.hpp"
#include "linecrew/io/json_reader.hpp"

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

}  // namespace

std::ifstream open_input_stream(const std::filesystem::path& path) {
  return with_path(path, [&] { return io::open_input_file(path); });
}

// Read the file, reporting unreadable files and syntax errors without repeating the path
// (io::read_json_file puts it in the reason for library callers; here the prefix has it).
nlohmann::json read_json_input(const std::filesystem::path& path) {
  std::ifstream in = open_input_stream(path);
  return with_path(path, [&] {
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw io::InputError("", "cannot read");
    return io::parse_json_text(text.str());
  });
}

void print_input_error(std::ostream& err, const FileInputError& e) {
  std::string message = e.path.string() + ": ";
  if (!e.error.pointer().empty()) message += e.error.pointer() + ": ";
  print_error(err, message + e.error.reason());
}

void print_error(std::ostream& err, std::string_view message) {
  err << "error: " << io::terminal_safe(message) << '\n';
}

model::Scenario read_scenario_file(const std::filesystem::path& path) {
  const nlohmann::json json = read_json_input(path);
  return with_path(path, [&] { return io::scenario_from_json(json); });
}

model::Plan read_plan_file(const std::filesystem::path& path) {
  const nlohmann::json json = read_json_input(path);
  return with_path(path, [&] { return io::plan_from_json(json); });
}

model::FleetState read_fleet_state_file(const std::filesystem::path& path,
                                        const model::Problem& problem) {
  const nlohmann::json json = read_json_input(path);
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

viz::TraceData read_trace_file(const std::filesystem::path& path) {
  std::ifstream in = open_input_stream(path);
  return with_path(path, [&] { return viz::parse_trace(in); });
}

bool looks_like_trace(const std::filesystem::path& path) {
  std::ifstream in = open_input_stream(path);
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

namespace {

// `text` as a finite number, or the reason it is not one.
std::optional<double> finite_number(const std::string& text) {
  double value = 0.0;
  if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) return std::nullopt;
  return value;
}

CLI::Validator number_check(std::function<std::string(double)> check, std::string description,
                            std::string name) {
  return CLI::Validator(
      [check = std::move(check)](const std::string& text) {
        const std::optional<double> value = finite_number(text);
        if (!value) return "must be a finite number, got " + text;
        const std::string problem = check(*value);
        return problem.empty() ? problem : problem + ", got " + text;
      },
      std::move(description), std::move(name));
}

}  // namespace

CLI::Validator positive() {
  return number_check([](double v) { return v > 0.0 ? "" : std::string("must be a number > 0"); },
                      "> 0", "positive");
}

CLI::Validator non_negative() {
  return number_check([](double v) { return v >= 0.0 ? "" : std::string("must be a number >= 0"); },
                      ">= 0", "non-negative");
}

CLI::Validator number_in(double lo, double hi) {
  const std::string range = "[" + io::format_number(lo) + ", " + io::format_number(hi) + "]";
  return number_check(
      [lo, hi](double v) {
        if (v < lo) return "must be a number >= " + io::format_number(lo);
        if (v > hi) return "must be a number <= " + io::format_number(hi);
        return std::string();
      },
      range, "range");
}

CLI::Validator whole_number_in(double lo, double hi) {
  const std::string range = "[" + io::format_number(lo) + ", " + io::format_number(hi) + "]";
  return number_check(
      [lo, hi](double v) {
        if (v != std::floor(v)) return std::string("must be a whole number");
        if (v < lo) return "must be a number >= " + io::format_number(lo);
        if (v > hi) return "must be a number <= " + io::format_number(hi);
        return std::string();
      },
      range, "whole");
}

CLI::Validator decimal() {
  return CLI::Validator(
      [](std::string& text) {
        // [+-]0...0d...: keep the sign and one digit at least.
        const std::size_t sign = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
        std::size_t zeros = 0;
        while (sign + zeros + 1 < text.size() && text[sign + zeros] == '0') ++zeros;
        const bool digits = std::all_of(text.begin() + static_cast<std::ptrdiff_t>(sign),
                                        text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (zeros > 0 && digits) text.erase(sign, zeros);
        return std::string();
      },
      "", "decimal");
}

}  // namespace linecrew::cli
