// `linecrew crew new|update|cancel`: the crew's gestures, sent to mission control over DDS.
// Waits for the planner's answer: exit 0 accepted, 2 refused (the reason is printed) or a bad
// action file, 1 when no planner answers in time.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "dds_common.hpp"
#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/io/json.hpp"

namespace linecrew::cli {
namespace {

struct CrewArgs {
  std::string target;  // action file (new / update) or action id (cancel)
  NodeOptions node;
  double timeout = 10.0;
};

model::Action read_action_file(const std::string& path) {
  try {
    return io::action_from_json(io::read_json_file(path));
  } catch (const io::InputError& e) {
    throw FileInputError{path, e};
  }
}

int send_request(dds::CrewRequest request, const CrewArgs& a) {
  install_stop_signals();
  dds::CycloneTransport transport(dds::Endpoints::crew(), {a.node.domain, ""});
  request.origin = "crew-" + std::to_string(::getpid());
  request.request_id = 1;
  transport.send(request);  // reliable, transient-local: a planner that appears later gets it
  dds::Inbox inbox;
  const double until = wall_seconds() + a.timeout;
  while (!stop_requested() && wall_seconds() < until) {
    transport.wait(std::chrono::milliseconds(50));
    transport.poll(inbox);
    for (const auto& reply : inbox.crew_replies) {
      if (reply.origin != request.origin || reply.request_id != request.request_id) continue;
      if (reply.accepted) {
        std::cout << "accepted: " << to_string(request.kind) << " " << request.action.id << "\n";
        return kOk;
      }
      std::cerr << "error: refused: " << to_string(request.kind) << " " << request.action.id << ": "
                << reply.detail << "\n";
      return kBadInput;
    }
    inbox.crew_replies.clear();
  }
  std::cerr << "error: no planner answered within " << a.timeout << " s on domain " << a.node.domain
            << " (is planner-node running?)\n";
  return kInfeasible;
}

void add_gesture(CLI::App& crew, int& exit_code, const char* name, dds::CrewRequestKind kind,
                 const char* help, const char* target_help) {
  auto args = std::make_shared<CrewArgs>();
  CLI::App* cmd = crew.add_subcommand(name, help);
  cmd->add_option(kind == dds::CrewRequestKind::cancel_action ? "action_id" : "action",
                  args->target, target_help)
      ->required();
  add_node_options(*cmd, args->node);
  cmd->add_option("--timeout", args->timeout, "wall seconds to wait for the planner's answer")
      ->check(positive())
      ->capture_default_str();
  cmd->callback([args, kind, &exit_code] {
    exit_code = run_reporting_input_errors(std::cerr, [&] {
      dds::CrewRequest request;
      request.kind = kind;
      if (kind == dds::CrewRequestKind::cancel_action) {
        request.action.id = args->target;
      } else {
        request.action = read_action_file(args->target);
      }
      try {
        return send_request(std::move(request), *args);
      } catch (const dds::TransportError& e) {
        std::cerr << "error: DDS: " << e.what() << " (check CYCLONEDDS_URI and --domain)\n";
        return static_cast<int>(kBadInput);
      }
    });
  });
}

}  // namespace

void add_crew_command(CLI::App& app, int& exit_code) {
  CLI::App* crew =
      app.add_subcommand("crew", "The crew's gestures, sent to a running planner-node");
  crew->require_subcommand(1);
  add_gesture(*crew, exit_code, "new", dds::CrewRequestKind::new_action, "Ask for a new action",
              "action JSON file (one action as in scenarios)");
  add_gesture(*crew, exit_code, "update", dds::CrewRequestKind::update_action,
              "Change an action: its unfinished work is replaced, finished work kept",
              "action JSON file (the action's new definition, same id)");
  add_gesture(*crew, exit_code, "cancel", dds::CrewRequestKind::cancel_action,
              "Cancel an action's unfinished work", "id of the action");
}

}  // namespace linecrew::cli
