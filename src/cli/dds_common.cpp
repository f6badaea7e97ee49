// Shared plumbing of the node subcommands (see dds_common.hpp).
#include "dds_common.hpp"

#include <chrono>
#include <csignal>

#include "commands.hpp"
#include "common.hpp"

namespace linecrew::cli {
namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) {
  g_stop = 1;
}
}  // namespace

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);  // a launcher that went away is noticed on read, not killed by
}

bool stop_requested() {
  return g_stop != 0;
}

void add_node_options(CLI::App& command, NodeOptions& options) {
  command.add_option("--domain", options.domain, "DDS domain id (0-232); nodes talk within one")
      ->transform(decimal())
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  command
      .add_option("--time-scale", options.time_scale,
                  "run K times faster than real time (every node of a mission the same)")
      ->check(positive())
      ->capture_default_str();
}

void add_dds_commands(CLI::App& app, int& exit_code) {
  add_planner_node_command(app, exit_code);
  add_agent_node_command(app, exit_code);
  add_crew_command(app, exit_code);
  add_fleet_command(app, exit_code);
  add_launch_command(app, exit_code);
}

}  // namespace linecrew::cli
