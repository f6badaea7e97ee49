#pragma once
// Subcommands of the `linecrew` tool. Each lives in its own file and registers itself on the
// app; the callback it installs sets `exit_code` (0 ok, 1 infeasible / failed, 2 bad input).

#include <CLI/CLI.hpp>

namespace linecrew::cli {

/// Exit codes shared by all subcommands.
enum ExitCode : int { kOk = 0, kInfeasible = 1, kBadInput = 2 };

void add_validate_command(CLI::App& app, int& exit_code);
/// `linecrew bt run TREE.xml --script SCRIPT.json [--ticks N]` (src/cli/bt_run.cpp).
void add_bt_command(CLI::App& app, int& exit_code);

}  // namespace linecrew::cli
