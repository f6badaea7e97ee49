// Script, ScriptCondition, Precondition and UnsetBlackboard.
#include <stdexcept>
#include <string>

#include "linecrew/bt/actions/script_action.hpp"
#include "linecrew/bt/actions/unset_blackboard.hpp"
#include "linecrew/bt/decorators/precondition.hpp"

namespace linecrew::bt {

Script compile_code_port(const NodeConfig& config, const char* port_name) {
  for (const PortBinding& b : config.ports) {
    if (b.name != port_name) continue;
    if (b.kind != PortBinding::Kind::Literal) {
      throw std::invalid_argument(std::string("attribute '") + port_name +
                                  "' must be the script itself, not a blackboard key " + b.text +
                                  " (scripts are parsed once, when the tree is loaded)");
    }
    try {
      return Script::compile(b.text, config.blackboard, config.enums);
    } catch (const ScriptParseError& e) {
      throw std::invalid_argument(std::string("attribute '") + port_name + "', " + e.what());
    }
  }
  throw std::invalid_argument(std::string("missing required port '") + port_name + "'");
}

namespace {
/// A script error while ticking names the node.
template <class Fn>
auto with_node(const TreeNode& node, const Script& script, Fn&& fn) {
  try {
    return fn();
  } catch (const ScriptRuntimeError& e) {
    throw ScriptRuntimeError("node '" + node.path() + "' (" + node.type_id() + "), script \"" +
                             script.code() + "\": " + e.what());
  }
}
}  // namespace

ScriptAction::ScriptAction(NodeConfig config)
    : SyncActionNode(config), script_(compile_code_port(config)) {}

PortsList ScriptAction::provided_ports() {
  return {input_port<std::string>("code", "statements run at every tick")};
}

Status ScriptAction::on_tick() {
  with_node(*this, script_, [this] { return script_.evaluate(); });
  return Status::Success;
}

ScriptCondition::ScriptCondition(NodeConfig config)
    : ConditionNode(config), script_(compile_code_port(config)) {}

PortsList ScriptCondition::provided_ports() {
  return {input_port<std::string>("code", "SUCCESS when true")};
}

Status ScriptCondition::tick() {
  return with_node(*this, script_, [this] { return script_.evaluate_bool(); }) ? Status::Success
                                                                               : Status::Failure;
}

Precondition::Precondition(NodeConfig config)
    : DecoratorNode(config), script_(compile_code_port(config, "if")) {}

PortsList Precondition::provided_ports() {
  return {input_port<std::string>("if", "the child is ticked while this is true"),
          input_port<Status>("else", "status when the condition is false").with_default("FAILURE")};
}

Status Precondition::tick() {
  if (!child_running_ && !with_node(*this, script_, [this] { return script_.evaluate_bool(); })) {
    return get_input<Status>(std::size_t{1}).value_or(Status::Failure);
  }
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  child_running_ = s == Status::Running;
  if (is_completed(s)) reset_child();
  return s;
}

void Precondition::halt() {
  child_running_ = false;
  DecoratorNode::halt();
}

UnsetBlackboard::UnsetBlackboard(NodeConfig config) : SyncActionNode(std::move(config)) {
  const PortBinding& key = ports().front();
  if (key.kind == PortBinding::Kind::Literal) target_ = blackboard()->get_or_create_entry(key.text);
}

PortsList UnsetBlackboard::provided_ports() {
  return {input_port<std::string>("key", "name of the entry to clear, or {k}")};
}

Status UnsetBlackboard::on_tick() {
  std::shared_ptr<Blackboard::Entry> target = target_;
  if (!target) {
    const auto name = ports().front().read<std::string>();
    if (!name) {
      throw std::runtime_error("UnsetBlackboard '" + path() + "': key " + ports().front().text +
                               " holds no key name");
    }
    target = blackboard()->find_entry(*name);
  }
  if (target && target->value.has_value()) {
    target->value.reset();
    ++target->sequence;
  }
  return Status::Success;
}

}  // namespace linecrew::bt
