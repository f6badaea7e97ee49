// Planner CPU with a big fleet over Cyclone DDS on loopback: one `linecrew planner-node` process
// and 50 agents (the behavior-tree agent flying the simulated UAV, 1 Hz beacons, 10 Hz ticks)
// in this process, a generated 50-UAV / 100-task mission. Reports the planner process's CPU
// (user + system, from /proc) per second of mission over a window after the start-up, and the
// replans it made meanwhile. A small driver: the quantity is another process's CPU.
//
//   dds_planner_load [UAVS] [TASKS] [TIME_SCALE] [WINDOW_MISSION_S]   (50 100 2 60)
//
// The 50 agents share one DDS participant here (each its own AgentNode and simulated UAV; the
// planner sees 50 beacon and queue instances, as from 50 hosts). Traffic stays on loopback.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "linecrew/dds/agent_node.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/mission_clock.hpp"
#include "linecrew/dds/process.hpp"
#include "linecrew/dds/simulated_uav.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"

namespace {
using namespace linecrew;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// User + system CPU seconds of process `pid` so far.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::atof(f.c_str());
    if (i == 15) stime = std::atof(f.c_str());
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Fleet {
  const model::Scenario& scenario;
  dds::CycloneTransport link;
  std::vector<std::unique_ptr<dds::SimulatedUav>> uavs;
  std::vector<std::unique_ptr<dds::AgentNode>> nodes;
  Fleet(const model::Scenario& s, std::uint32_t domain)
      : scenario(s), link(dds::Endpoints::agent(""), {domain, ""}) {
    for (const auto& u : s.uavs) {
      uavs.push_back(
          std::make_unique<dds::SimulatedUav>(s, u.id, battery::default_battery_model()));
      nodes.push_back(std::make_unique<dds::AgentNode>(dds::agent_node_config(s, u.id),
                                                       uavs.back()->controller(), link));
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int uavs = argc > 1 ? std::atoi(argv[1]) : 50;
  const int tasks = argc > 2 ? std::atoi(argv[2]) : 100;
  const double scale = argc > 3 ? std::atof(argv[3]) : 2.0;
  const double window = argc > 4 ? std::atof(argv[4]) : 60.0;
  if (std::getenv("CYCLONEDDS_URI") == nullptr)
    setenv("CYCLONEDDS_URI", dds::loopback_config(uavs + 8).c_str(), 1);
  const model::Scenario scenario =
      planner::generate_scenario({.uavs = uavs, .tasks = tasks, .seed = 1});
  const auto path =
      std::filesystem::temp_directory_path() / ("dds_load_" + std::to_string(getpid()) + ".json");
  io::write_json_file(path, io::to_json(scenario));
  const std::uint32_t domain = 100 + static_cast<std::uint32_t>(getpid() % 50);

  Fleet fleet(scenario, domain);
  dds::ChildProcess planner({LINECREW_CLI_PATH, "planner-node", path.string(), "--domain",
                             std::to_string(domain), "--time-scale", std::to_string(scale)});
  dds::MissionClock clock(scenario.start_time, scale);
  dds::Inbox inbox;
  double next_tick = scenario.start_time, next_idle = 0.0;
  double t1 = -1, cpu1 = 0, cpu2 = 0;
  int replans_at_t1 = 0, replans = 0;
  const std::regex plan_line(R"(plan v\d+)");
  const double give_up = now_s() + 60 + 3 * window / scale;
  while (now_s() < give_up) {
    for (const auto& line : planner.read_lines()) replans += std::regex_search(line, plan_line);
    const double wall = now_s();
    inbox.clear();
    fleet.link.poll(inbox);
    for (const auto& pb : inbox.planner_beacons) clock.sync(pb.time, wall);
    for (auto& node : fleet.nodes) node->receive(inbox);
    if (!clock.running()) {
      if (wall >= next_idle) {
        for (auto& node : fleet.nodes) node->send_beacon(scenario.start_time);
        next_idle = wall + 1.0 / scale;
      }
      fleet.link.wait(std::chrono::milliseconds(10));
      continue;
    }
    const double now = clock.now(wall);
    if (now >= next_tick) {
      for (std::size_t i = 0; i < fleet.nodes.size(); ++i) {
        fleet.uavs[i]->advance_to(now);
        fleet.nodes[i]->step(now);
      }
      next_tick = std::max(next_tick + 0.1, now);
    }
    if (t1 < 0 && now >= scenario.start_time + 10.0) {  // start-up and the first plans are over
      t1 = now;
      cpu1 = cpu_seconds(planner.pid());
      replans_at_t1 = replans;
    }
    if (t1 >= 0 && now >= t1 + window) {
      cpu2 = cpu_seconds(planner.pid());
      std::printf(
          "%d UAVs, %d tasks, 1 Hz beacons, 10 Hz agent ticks, planner 10 Hz ticks, time scale "
          "%g\n",
          uavs, tasks, scale);
      std::printf(
          "planner CPU %.3f s over %.0f s of mission: %.1f ms per mission second; %d plans "
          "in the window\n",
          cpu2 - cpu1, now - t1, 1e3 * (cpu2 - cpu1) / (now - t1), replans - replans_at_t1);
      planner.stop(std::chrono::seconds(20));
      std::filesystem::remove(path);
      return 0;
    }
    const double sleep = clock.wall_at(next_tick, wall) - now_s();
    if (sleep > 0)
      fleet.link.wait(std::chrono::nanoseconds(static_cast<std::int64_t>(sleep * 1e9)));
  }
  std::fprintf(stderr, "the mission did not run long enough (planner silent?)\n");
  std::filesystem::remove(path);
  return 1;
}
