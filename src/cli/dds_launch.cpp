// `linecrew launch SCENARIO [--events EVENTS] [--time-scale K]`: the whole deployment on this
// host, like `ros2 launch`: one planner-node and one agent-node per UAV as child processes, their
// output relayed with a prefix; the events file replayed on the mission clock the planner's
// beacon carries (crew gestures as crew requests over DDS, world faults to the agent they hit);
// once every event is replayed and mission control reports no work left, every child is stopped
// and the planner's summary printed.
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "dds_common.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/mission_clock.hpp"
#include "linecrew/dds/process.hpp"
#include "linecrew/dds/world_fault.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/sim/events_json.hpp"

namespace linecrew::cli {
namespace {

struct LaunchArgs {
  std::string scenario;
  std::string events;
  NodeOptions node;
  std::string trace;
  bool summary_json = false;
  bool network = false;
  double wait_agents = 10.0;
  bool repair = false;
};

struct Node {
  std::string name;  // "planner" or the UAV id
  std::unique_ptr<dds::ChildProcess> process;
};

std::string self_path() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

class Launcher {
 public:
  Launcher(const LaunchArgs& args, model::Scenario scenario, sim::EventTimeline events)
      : args_(args),
        scenario_(std::move(scenario)),
        events_(std::move(events)),
        clock_(scenario_.start_time, args.node.time_scale),
        origin_("launch-" + std::to_string(::getpid())),
        summary_path_(std::filesystem::temp_directory_path() /
                      ("linecrew-launch-" + std::to_string(::getpid()) + ".summary")) {}
  ~Launcher() { std::filesystem::remove(summary_path_); }

  int run();

 private:
  void start_children();
  void relay();
  void hear(dds::Transport& transport, double wall);
  void dispatch_due(dds::Transport& transport, double now);
  void dispatch(const sim::Event& event, dds::Transport& transport);
  bool mission_over() const;
  void say(const std::string& text) const {
    std::printf("[launch] t=%.1f %s\n", last_now_, text.c_str());
    std::fflush(stdout);
  }

  const LaunchArgs& args_;
  model::Scenario scenario_;
  sim::EventTimeline events_;
  dds::MissionClock clock_;
  std::string origin_;
  std::filesystem::path summary_path_;
  std::vector<Node> agents_;
  Node planner_;
  std::vector<model::Action> new_actions_;  // for the places of later task failures
  std::size_t next_event_ = 0;
  std::uint64_t requests_ = 0, replies_ = 0;
  double last_dispatch_ = -1e300, last_now_ = 0.0;
  std::optional<dds::MissionStatus> status_;
};

void Launcher::start_children() {
  const std::string exe = self_path();
  const std::string domain = std::to_string(args_.node.domain);
  const std::string scale = std::to_string(args_.node.time_scale);
  for (const auto& uav : scenario_.uavs) {
    agents_.push_back({uav.id, std::make_unique<dds::ChildProcess>(std::vector<std::string>{
                                   exe, "agent-node", args_.scenario, "--uav", uav.id, "--domain",
                                   domain, "--time-scale", scale, "--faults-stdin"})});
  }
  std::vector<std::string> argv{exe,
                                "planner-node",
                                args_.scenario,
                                "--domain",
                                domain,
                                "--time-scale",
                                scale,
                                "--summary-file",
                                summary_path_.string(),
                                "--wait-agents",
                                std::to_string(args_.wait_agents)};
  if (!args_.trace.empty()) argv.insert(argv.end(), {"-o", args_.trace});
  if (args_.summary_json) argv.push_back("--summary");
  if (args_.repair) argv.push_back("--repair");
  planner_ = {"planner", std::make_unique<dds::ChildProcess>(argv)};
}

void Launcher::relay() {
  auto relay_one = [](const Node& node) {
    for (const auto& line : node.process->read_lines())
      std::printf("[%s] %s\n", node.name.c_str(), line.c_str());
  };
  relay_one(planner_);
  for (const auto& a : agents_) relay_one(a);
  std::fflush(stdout);
}

void Launcher::hear(dds::Transport& transport, double wall) {
  dds::Inbox inbox;
  transport.poll(inbox);
  for (const auto& pb : inbox.planner_beacons) clock_.sync(pb.time, wall);
  for (const auto& reply : inbox.crew_replies) {
    if (reply.origin != origin_) continue;
    ++replies_;
    if (!reply.accepted)
      say("crew request " + std::to_string(reply.request_id) + " refused: " + reply.detail);
  }
  if (!inbox.statuses.empty()) status_ = inbox.statuses.back();
}

void Launcher::dispatch(const sim::Event& event, dds::Transport& transport) {
  dds::CrewRequest request{origin_, requests_ + 1, dds::CrewRequestKind::new_action, {}};
  bool crew = true;
  if (const auto* e = std::get_if<sim::NewAction>(&event.body)) {
    request.action = e->action;
    new_actions_.push_back(e->action);
  } else if (const auto* u = std::get_if<sim::UpdateAction>(&event.body)) {
    request.kind = dds::CrewRequestKind::update_action;
    request.action = u->action;
  } else if (const auto* c = std::get_if<sim::CancelAction>(&event.body)) {
    request.kind = dds::CrewRequestKind::cancel_action;
    request.action.id = c->action;
  } else {
    crew = false;
  }
  if (crew) {
    transport.send(request);
    ++requests_;
    say("crew " + std::string(to_string(request.kind)) + " " + request.action.id);
    return;
  }
  for (const auto& agent : agents_) {
    const auto fault = dds::world_fault_for(event, agent.name, scenario_, new_actions_);
    if (!fault) continue;
    agent.process->write_input(dds::to_json(*fault).dump() + "\n");
    say("fault " + std::string(to_string(event.kind())) + " -> " + agent.name);
  }
}

void Launcher::dispatch_due(dds::Transport& transport, double now) {
  while (next_event_ < events_.events.size() && events_.events[next_event_].time <= now) {
    dispatch(events_.events[next_event_], transport);
    ++next_event_;
    last_dispatch_ = now;
  }
}

bool Launcher::mission_over() const {
  // Every event replayed and answered, and a status issued a beacon period after the last one
  // says no work is left.
  return next_event_ == events_.events.size() && replies_ >= requests_ && status_ &&
         status_->plan_version > 0 && status_->resolved && status_->time >= last_dispatch_ + 1.0;
}

int Launcher::run() {
  dds::CycloneTransport transport(dds::Endpoints::launcher(), {args_.node.domain, ""});
  start_children();
  int code = kInternalError;
  while (true) {
    relay();
    const double wall = wall_seconds();
    hear(transport, wall);
    if (clock_.running()) {
      last_now_ = clock_.now(wall);
      dispatch_due(transport, last_now_);
    }
    if (const auto exited = planner_.process->poll_exit()) {
      code = *exited;
      say("planner exited with " + std::to_string(code));
      break;
    }
    if (stop_requested() || mission_over()) {
      say(stop_requested() ? "stopping (signal)" : "mission over: stopping the nodes");
      code = planner_.process->stop(std::chrono::seconds(60));
      break;
    }
    transport.wait(std::chrono::milliseconds(10));
  }
  for (auto& a : agents_) a.process->close_input();  // agents stop when the launcher's pipe closes
  std::vector<std::pair<std::string, int>> failed_agents;
  for (auto& a : agents_) {
    const int agent_code = a.process->stop(std::chrono::seconds(5));
    if (agent_code != 0) failed_agents.emplace_back(a.name, agent_code);
  }
  relay();
  // An agent that crashed or had to be killed is said, not hidden behind the planner's summary.
  for (const auto& [name, agent_code] : failed_agents)
    say("agent " + name + " exited with " + std::to_string(agent_code));
  std::ifstream summary(summary_path_);
  if (summary) std::cout << summary.rdbuf();
  return code;
}

int run_launch(const LaunchArgs& args) {
  model::Scenario scenario = read_scenario_file(args.scenario);
  sim::EventTimeline events;
  if (!args.events.empty()) {
    try {
      events = sim::load_events(args.events, scenario);
    } catch (const io::InputError& e) {
      throw FileInputError{args.events, e};
    }
  }
  // One host: unless told to use the network, every node stays on loopback.
  if (!args.network && std::getenv("CYCLONEDDS_URI") == nullptr)
    ::setenv("CYCLONEDDS_URI",
             dds::loopback_config(static_cast<int>(scenario.uavs.size()) + 8).c_str(), 1);
  install_stop_signals();
  Launcher launcher(args, std::move(scenario), std::move(events));
  return launcher.run();
}

}  // namespace

void add_launch_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<LaunchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "launch", "Run a mission as separate processes: planner-node + one agent-node per UAV");
  cmd->add_option("scenario", args->scenario, "scenario JSON")->required();
  cmd->add_option("--events", args->events, "event timeline JSON, replayed on the mission clock");
  add_node_options(*cmd, args->node);
  cmd->add_option("-o,--output", args->trace, "the planner's JSON-lines trace");
  cmd->add_flag("--summary", args->summary_json, "print the summary as JSON");
  cmd->add_flag("--repair", args->repair, "the planner-node's --repair");
  cmd->add_flag("--network", args->network,
                "use Cyclone's own network settings (default: loopback only, unless "
                "CYCLONEDDS_URI is set)");
  cmd->add_option("--wait-agents", args->wait_agents,
                  "wall seconds the planner waits for every agent before planning")
      ->check(non_negative())
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      try {
        return run_launch(*args);
      } catch (const dds::TransportError& e) {
        std::cerr << "error: DDS: " << e.what() << " (check CYCLONEDDS_URI and --domain)\n";
        return static_cast<int>(kBadInput);
      }
    });
  });
}

}  // namespace linecrew::cli
