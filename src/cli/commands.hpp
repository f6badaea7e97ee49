#pragma once
/// \file Subcommands of the `linecrew` tool. Each lives in its own file and registers itself
/// on the app; the callback it installs sets `exit_code` (0 ok, 1 infeasible / failed, 2 bad
/// input).
// Subcommands of the `linecrew` tool. Each lives in its own file and registers itself on the
// app; the callback it installs sets `exit_code` (0 ok, 1 infeasible / failed, 2 bad input).

#include <CLI/CLI.hpp>

namespace linecrew::cli {

/// Exit codes shared by all subcommands.
enum ExitCode : int { kOk = 0, kInfeasible = 1, kBadInput = 2, kInternalError = 3 };

/// `linecrew validate SCENARIO PLAN` (src/cli/validate.cpp).
void add_validate_command(CLI::App& app, int& exit_code);
/// `linecrew bt run TREE.xml --script SCRIPT.json [--ticks N]` (src/cli/bt_run.cpp).
void add_bt_command(CLI::App& app, int& exit_code);
/// `linecrew gantt SCENARIO PLAN [-o FILE] [--text]`: SVG or text Gantt chart of a plan.
void add_gantt_command(CLI::App& app, int& exit_code);
/// `linecrew map SCENARIO [--plan PLAN] [-o FILE.svg]`: top-down SVG map.
void add_map_command(CLI::App& app, int& exit_code);
/// `linecrew plan SCENARIO [--planner greedy] [--objective makespan|default] [--time-limit S] [-o
/// PLAN]`
void add_plan_command(CLI::App& app, int& exit_code);
/// `linecrew generate --uavs N --tasks M --seed S [-o FILE]`
void add_generate_command(CLI::App& app, int& exit_code);
/// `linecrew simulate SCENARIO [--events EVENTS] [--seed N] [--dt S] [-o TRACE] [--summary]`
void add_simulate_command(CLI::App& app, int& exit_code);
/// `linecrew view SCENARIO TRACE|PLAN [-o mission.html]`: the replay page (src/cli/view.cpp).
void add_view_command(CLI::App& app, int& exit_code);

}  // namespace linecrew::cli
