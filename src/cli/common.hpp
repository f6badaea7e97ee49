#pragma once
// Shared plumbing of the subcommands: loading input files with uniform error reporting and
// choosing objective weights. Errors are reported as
//   error: <file>: <pointer>: <reason>     (bad content)
//   error: <file>: <reason>                (unreadable file, directory, syntax error)
//   error: <path>: <reason>                (an output that cannot be written)
// with every piece passed through io::terminal_safe, and make the subcommand exit with
// kBadInput. Outputs go through io::Output (linecrew/io/output.hpp).

#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/io/output.hpp"
#include "linecrew/io/terminal_text.hpp"
#include "linecrew/model/fleet_state.hpp"
#include "linecrew/model/plan.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/model/scenario.hpp"
#include "linecrew/viz/trace_chart.hpp"

namespace linecrew::cli {

/// An InputError together with the file it came from.
struct FileInputError {
  std::filesystem::path path;
  io::InputError error;
};

/// Print `error: <file>: <pointer>: <reason>` (or without the pointer for file-level errors).
void print_input_error(std::ostream& err, const FileInputError& e);
/// Print `error: <message>` with control characters escaped (io::terminal_safe).
void print_error(std::ostream& err, std::string_view message);

/// The parsed JSON of an input file; throws FileInputError ("is a directory", "cannot open:
/// <reason>", syntax errors with line and column), naming the path once.
nlohmann::json read_json_input(const std::filesystem::path& path);
/// An opened input stream for inputs read piece by piece (traces); throws FileInputError for
/// a directory or a file that cannot be opened.
std::ifstream open_input_stream(const std::filesystem::path& path);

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

/// The simulator trace of `path`, parsed (viz::parse_trace); throws FileInputError naming the
/// file and the line.
viz::TraceData read_trace_file(const std::filesystem::path& path);

/// Whether `path` holds a simulator trace (JSON lines whose first non-blank line is an object
/// with a "type" field) rather than a plan (one JSON document without one). Reads one line;
/// throws FileInputError when the file cannot be read (open_input_stream).
bool looks_like_trace(const std::filesystem::path& path);

/// Names accepted by --objective.
inline constexpr const char* kObjectiveNames[] = {"default", "makespan"};
/// Register `--objective default|makespan` on `command`, storing into `name` (default "default").
CLI::Option* add_objective_option(CLI::App& command, std::string& name);
/// The weights `--objective name` selects: the scenario's weights, or makespan only.
model::ObjectiveWeights objective_weights(const std::string& name, const model::Scenario& scenario);

/// Option checks with plain messages ("must be > 0"; CLI11's own ranges print 1.8e308). Every
/// check also refuses inf and nan ("must be a finite number").
CLI::Validator positive();
CLI::Validator non_negative();
/// A finite number in [lo, hi]: "must be a number >= lo, got X" / "<= hi".
CLI::Validator number_in(double lo, double hi);
/// A whole number in [lo, hi] (for counts and limits).
CLI::Validator whole_number_in(double lo, double hi);
/// For every integer option, as a transform (it must run before the checks): the number is
/// read in decimal as written. CLI11 alone reads a leading 0 as octal ("010" gave 8 UAVs,
/// and "--width 01046" passed a check of [40, 1000] as 550), so leading zeros are dropped.
CLI::Validator decimal();
/// Longest duration an option may name, seconds (the loaders' time bound, docs/model.md).
inline constexpr double kMaxOptionSeconds = 1e9;

/// Run `body` (returning an exit code); errors it throws are printed on `err` and give
/// kBadInput: a FileInputError, an output that cannot be written (io::OutputError), an
/// io::InputError without a file, and a request the library refuses with
/// std::invalid_argument (e.g. a scenario beyond the exact planner's size limits).
template <typename Body>
int run_reporting_input_errors(std::ostream& err, Body&& body) {
  constexpr int bad_input = 2;  // kBadInput; spelled out so this header needs no commands.hpp
  try {
    return body();
  } catch (const FileInputError& e) {
    print_input_error(err, e);
  } catch (const io::OutputError& e) {
    print_error(err, e.what());
  } catch (const io::InputError& e) {
    print_error(err, e.what());
  } catch (const std::invalid_argument& e) {
    print_error(err, e.what());
  }
  return bad_input;
}

}  // namespace linecrew::cli
