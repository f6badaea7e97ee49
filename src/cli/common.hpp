#pragma once
// Shared plumbing of the subcommands: loading input files with uniform error reporting and
// choosing objective weights. Errors are reported as
//   error: <file>: <pointer>: <reason>     (bad content)
//   error: <file>: <reason>                (unreadable file, syntax error)
// and make the subcommand exit with kBadInput.

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/model/fleet_state.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"

namespace linecrew::cli {

/// An InputError together with the file it came from.
struct FileInputError {
  std::filesystem::path path;
  io::InputError error;
};

/// Print `error: <file>: <pointer>: <reason>` (or without the pointer for file-level errors).
void print_input_error(std::ostream& err, const FileInputError& e);

/// Read a scenario file; throws FileInputError.
model::Scenario read_scenario_file(const std::filesystem::path& path);
/// Read a plan file; throws FileInputError.
model::Plan read_plan_file(const std::filesystem::path& path);
/// Read a fleet state file and cross-check it against `problem`; throws FileInputError.
model::FleetState read_fleet_state_file(const std::filesystem::path& path,
                                        const model::Problem& problem);

/// make_problem(scenario), with the fleet state of `state_path` replacing the initial one when
/// the path is non-empty; throws FileInputError.
model::Problem load_problem(const std::filesystem::path& scenario_path,
                            const std::filesystem::path& state_path);

/// Whether `path` holds a simulator trace (JSON lines whose first non-blank line is an object
/// with a "type" field) rather than a plan (one JSON document without one). Reads one line.
bool looks_like_trace(const std::filesystem::path& path);

/// Names accepted by --objective.
inline constexpr const char* kObjectiveNames[] = {"default", "makespan"};
/// Register `--objective default|makespan` on `command`, storing into `name` (default "default").
CLI::Option* add_objective_option(CLI::App& command, std::string& name);
/// The weights `--objective name` selects: the scenario's weights, or makespan only.
model::ObjectiveWeights objective_weights(const std::string& name, const model::Scenario& scenario);

/// Option checks with plain messages ("must be > 0"; CLI11's own ranges print 1.8e308).
CLI::Validator positive();
CLI::Validator non_negative();

/// Run `body` (returning an exit code); a FileInputError is printed on `err` and gives kBadInput,
/// as does a request the library refuses with std::invalid_argument (e.g. a scenario beyond the
/// exact planner's size limits).
template <typename Body>
int run_reporting_input_errors(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (const FileInputError& e) {
    print_input_error(err, e);
    return 2;  // kBadInput; spelled out so this header does not need commands.hpp
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace linecrew::cli
