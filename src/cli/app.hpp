#pragma once
// The `linecrew` application: every subcommand registered on one CLI11 app, and the run that
// turns parse errors, unknown commands, lost output and unexpected exceptions into exit codes.
// main() is only these two calls; the fuzz target tests/fuzz/fuzz_cli.cpp builds the same app.

#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace linecrew::cli {

/// Register every subcommand on `app`; their callbacks store their exit code in `exit_code`.
void configure_app(CLI::App& app, int& exit_code);

/// When argv names a command that does not exist (`linecrew nonsense`, also with `--help`
/// after it), the message saying so and listing the commands at that level; nullopt otherwise.
std::optional<std::string> unknown_command(const CLI::App& app, int argc, const char* const* argv);

/// Parse `argv` and run the chosen subcommand. Returns its exit code; 2 for usage errors
/// (message on `err`), an unknown command, or standard output that could not be written; 3
/// for an unexpected exception (reported, never a crash). Help goes to `out`.
int run_app(CLI::App& app, const int& exit_code, int argc, const char* const* argv,
            std::ostream& out, std::ostream& err);

}  // namespace linecrew::cli
