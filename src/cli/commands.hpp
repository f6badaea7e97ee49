#pragma once
/// \file Sub-commands of the linecrew command-line tool.

#include <CLI/CLI.hpp>

namespace linecrew::cli {

/// `linecrew bt run TREE.xml --script SCRIPT.json [--ticks N]` (src/cli/bt_run.cpp).
void add_bt_command(CLI::App& app, int& exit_code);

}  // namespace linecrew::cli
