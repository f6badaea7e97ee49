// The `linecrew` command-line tool: a thin front end over the library (src/cli/app.cpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"linecrew: plan and execute UAV missions for power-line crews"};
  int exit_code = linecrew::cli::kOk;
  linecrew::cli::configure_app(app, exit_code);
  return linecrew::cli::run_app(app, exit_code, argc, argv, std::cout, std::cerr);
}
