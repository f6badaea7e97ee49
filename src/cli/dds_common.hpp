#pragma once
// Shared plumbing of the node subcommands (planner-node, agent-node, crew, fleet, launch): the
// wall clock (the front end's; the library reads none), stop signals, the options every node
// takes. Built only with linecrew::dds.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace linecrew::cli {

/// Seconds of the monotonic clock.
double wall_seconds();

/// SIGINT and SIGTERM end a node's loop (it then writes what it owes and exits).
void install_stop_signals();
bool stop_requested();

/// What every node is told: its DDS domain and how much faster than real time it runs.
struct NodeOptions {
  std::uint32_t domain = 0;
  double time_scale = 1.0;
};
/// `--domain N` and `--time-scale K`.
void add_node_options(CLI::App& command, NodeOptions& options);

/// The node subcommands (registered by add_dds_commands).
void add_agent_node_command(CLI::App& app, int& exit_code);
void add_planner_node_command(CLI::App& app, int& exit_code);
void add_launch_command(CLI::App& app, int& exit_code);
void add_crew_command(CLI::App& app, int& exit_code);
void add_fleet_command(CLI::App& app, int& exit_code);

}  // namespace linecrew::cli
