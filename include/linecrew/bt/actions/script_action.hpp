#pragma once
/// \file Script (action) and ScriptCondition leaves: run a script parsed once at load.

#include "linecrew/bt/actions/action_node.hpp"
#include "linecrew/bt/actions/condition_node.hpp"
#include "linecrew/bt/script.hpp"

namespace linecrew::bt {

/// `<Script code="..."/>`: runs the statements, SUCCESS. The code must be the script text (a
/// {key} port is refused at load: scripts are parsed once).
class ScriptAction final : public SyncActionNode {
 public:
  explicit ScriptAction(NodeConfig config);
  /// Ports: code (string, required).
  static PortsList provided_ports();

 protected:
  Status on_tick() override;

 private:
  Script script_;
};

/// `<ScriptCondition code="..."/>`: SUCCESS when the script's value is true, else FAILURE.
class ScriptCondition final : public ConditionNode {
 public:
  explicit ScriptCondition(NodeConfig config);
  /// Ports: code (string, required).
  static PortsList provided_ports();

 protected:
  Status tick() override;

 private:
  Script script_;
};

/// Compiles the literal `code` port of a script node; throws with "attribute 'code', ...".
Script compile_code_port(const NodeConfig& config, const char* port_name = "code");

}  // namespace linecrew::bt
