// linecrew command-line tool.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"linecrew: mission planning and execution for UAV teams"};
  app.require_subcommand(1);
  int exit_code = 0;
  linecrew::cli::add_bt_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
