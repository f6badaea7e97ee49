// The `linecrew` command-line tool: a thin front end over the library.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"linecrew: plan and execute UAV missions for power-line crews"};
  app.require_subcommand(1);
  int exit_code = linecrew::cli::kOk;
  linecrew::cli::add_validate_command(app, exit_code);
  linecrew::cli::add_bt_command(app, exit_code);
  linecrew::cli::add_gantt_command(app, exit_code);
  linecrew::cli::add_map_command(app, exit_code);
  linecrew::cli::add_plan_command(app, exit_code);
  linecrew::cli::add_generate_command(app, exit_code);
  linecrew::cli::add_simulate_command(app, exit_code);
#ifdef LINECREW_DDS
  linecrew::cli::add_dds_commands(app, exit_code);  // planner-node, agent-node, crew, fleet, launch
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : linecrew::cli::kBadInput;
  } catch (const std::exception& e) {
    // Last resort: a failure no subcommand anticipated is reported, never a crash.
    std::cerr << "linecrew: internal error: " << e.what() << '\n';
    return linecrew::cli::kInternalError;
  }
  return exit_code;
}
