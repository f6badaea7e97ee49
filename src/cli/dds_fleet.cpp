// `linecrew fleet`: a live terminal view of the mission over DDS — every UAV's state, charge,
// step, task and plan version as mission control reports them, with the UAVs' own beacons.
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "dds_common.hpp"
#include "linecrew/dds/cyclone_transport.hpp"

namespace linecrew::cli {
namespace {

struct FleetArgs {
  NodeOptions node;
  bool once = false;
  double wait = 10.0;
  double interval = 1.0;
};

struct View {
  std::optional<dds::MissionStatus> status;
  std::map<std::string, agent::Beacon> beacons;
};

std::string render(const View& v) {
  char line[256];
  std::string out;
  const dds::MissionStatus& s = *v.status;
  int fates[5] = {};
  for (const auto& t : s.tasks) ++fates[static_cast<int>(t.fate)];
  std::snprintf(line, sizeof line,
                "mission t=%.1f  plan v%" PRIu64
                "  replans %d  tasks: %d done, %d failed, %d "
                "unassignable, %d cancelled, %d open%s\n",
                s.time, s.plan_version, s.replans, fates[1], fates[2], fates[3], fates[4], fates[0],
                s.resolved ? "  (no work left)" : "");
  out += line;
  std::snprintf(line, sizeof line, "%-10s %-13s %8s %5s %-10s %-24s %5s %8s\n", "UAV", "state",
                "charge", "step", "kind", "task", "plan", "heard");
  out += line;
  for (const auto& u : s.uavs) {
    const auto b = v.beacons.find(u.uav);
    const int step = b == v.beacons.end() ? -1 : b->second.current_step;
    std::snprintf(line, sizeof line, "%-10s %-13s %8.1f %5s %-10s %-24s %5s %7.1fs\n",
                  u.uav.c_str(), std::string(to_string(u.state)).c_str(), u.charge,
                  step < 0 ? "-" : std::to_string(step).c_str(), u.current_kind.c_str(),
                  u.current_task.empty() ? "-" : u.current_task.c_str(),
                  ("v" + std::to_string(u.plan_version)).c_str(), s.time - u.last_heard);
    out += line;
  }
  return out;
}

int run_fleet(const FleetArgs& a) {
  install_stop_signals();
  dds::CycloneTransport transport(dds::Endpoints::observer(), {a.node.domain, ""});
  const bool tty = isatty(STDOUT_FILENO) != 0 && !a.once;
  View view;
  dds::Inbox inbox;
  const double give_up = wall_seconds() + a.wait;
  double next_draw = 0.0, first_status = 0.0;
  while (!stop_requested()) {
    transport.wait(std::chrono::milliseconds(50));
    inbox.clear();
    transport.poll(inbox);
    if (!inbox.statuses.empty()) view.status = inbox.statuses.back();
    for (const auto& b : inbox.beacons) view.beacons[b.uav] = b;
    if (!view.status) {
      if (wall_seconds() > give_up) {
        std::cerr << "error: no mission status within " << a.wait << " s on domain "
                  << a.node.domain << " (is planner-node running?)\n";
        return kInfeasible;
      }
      continue;
    }
    if (a.once) {
      // One view: with every UAV's beacon when they come soon (they are best-effort, 1 Hz).
      if (first_status == 0.0) first_status = wall_seconds();
      if (view.beacons.size() < view.status->uavs.size() && wall_seconds() < first_status + 1.5)
        continue;
      std::cout << render(view) << std::flush;
      return kOk;
    }
    if (wall_seconds() < next_draw) continue;
    next_draw = wall_seconds() + a.interval;
    std::cout << (tty ? "\033[H\033[2J" : "\n") << render(view) << std::flush;
  }
  return kOk;
}

}  // namespace

void add_fleet_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<FleetArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fleet", "Live view of a running mission (UAV, state, charge, task, plan version)");
  add_node_options(*cmd, args->node);
  cmd->add_flag("--once", args->once,
                "print one view as soon as the mission status arrives, then exit");
  cmd->add_option("--wait", args->wait, "wall seconds to wait for a mission status")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--interval", args->interval, "seconds between redraws")
      ->check(positive())
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      try {
        return run_fleet(*args);
      } catch (const dds::TransportError& e) {
        std::cerr << "error: DDS: " << e.what() << " (check CYCLONEDDS_URI and --domain)\n";
        return static_cast<int>(kBadInput);
      }
    });
  });
}

}  // namespace linecrew::cli
