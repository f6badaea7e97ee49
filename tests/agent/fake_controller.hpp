#pragma once
// A scripted low-level controller for agent tests: commands finish after `polls_to_finish`
// polls (monitor and hold run until cancelled), effects are applied at once when they finish
// (teleport, tool picked, charged), and any command kind can be made to fail.

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "linecrew/agent/agent.hpp"
#include "linecrew/agent/controller.hpp"

namespace linecrew::agent {
/// Readable command kinds in gtest messages.
inline void PrintTo(CommandKind kind, std::ostream* os) {
  *os << to_string(kind);
}
}  // namespace linecrew::agent

namespace linecrew::testing {

class FakeController final : public agent::Controller {
 public:
  agent::Sensors state;
  double capacity = 100.0;
  int polls_to_finish = 2;
  std::map<agent::CommandKind, std::string> fail;  ///< kind -> failure reason
  std::vector<agent::Command> started;
  int cancels = 0;
  std::optional<agent::Command> current;

  void start(const agent::Command& c) override {
    current = c;
    polls_ = 0;
    started.push_back(c);
    if (c.kind != agent::CommandKind::land_and_charge && c.kind != agent::CommandKind::hold &&
        c.kind != agent::CommandKind::land) {
      state.landed = false;
    }
  }
  agent::CommandState poll() override {
    if (!current) return {agent::CommandStatus::idle, {}};
    if (auto it = fail.find(current->kind); it != fail.end()) {
      current.reset();
      return {agent::CommandStatus::failed, it->second};
    }
    using K = agent::CommandKind;
    if (current->kind == K::monitor || current->kind == K::hold) {
      return {agent::CommandStatus::running, {}};
    }
    if (++polls_ < polls_to_finish) return {agent::CommandStatus::running, {}};
    switch (current->kind) {
      case K::go_to:
        state.position = current->target;
        break;
      case K::pick_tool:
        state.has_tool = true;
        state.tool = current->tool;
        break;
      case K::drop_tool:
      case K::hand_over_tool:
        state.has_tool = false;
        state.tool.clear();
        break;
      case K::land_and_charge:
        state.landed = true;
        state.charge = capacity;
        break;
      case K::land:
        state.landed = true;
        break;
      default:
        break;
    }
    current.reset();
    return {agent::CommandStatus::succeeded, {}};
  }
  void cancel() override {
    ++cancels;
    current.reset();
  }
  agent::Sensors sensors() const override { return state; }

  /// Kinds of the commands started so far.
  std::vector<agent::CommandKind> kinds() const {
    std::vector<agent::CommandKind> out;
    for (const auto& c : started) out.push_back(c.kind);
    return out;
  }
  /// The first n kinds (fewer when fewer were started).
  std::vector<agent::CommandKind> first_kinds(std::size_t n) const {
    auto all = kinds();
    if (all.size() > n) all.resize(n);
    return all;
  }
  int count(agent::CommandKind kind) const {
    int n = 0;
    for (const auto& c : started) n += c.kind == kind ? 1 : 0;
    return n;
  }

 private:
  int polls_ = 0;
};

}  // namespace linecrew::testing
