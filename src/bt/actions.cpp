// Built-in leaves.
#include <optional>
#include <stdexcept>
#include <string>

#include "linecrew/bt/actions/action_node.hpp"
#include "linecrew/bt/actions/set_blackboard.hpp"
#include "linecrew/bt/actions/sleep.hpp"

namespace linecrew::bt {

void SyncActionNode::throw_running_returned() const {
  throw std::logic_error("synchronous action '" + path() + "' (" + type_id() +
                         ") returned RUNNING");
}

SetBlackboard::SetBlackboard(NodeConfig config) : SyncActionNode(std::move(config)) {
  const PortBinding* key = port("output_key");
  if (key != nullptr && key->kind == PortBinding::Kind::Literal && blackboard()) {
    target_key_ = key->text;
    target_ = blackboard()->get_or_create_entry(target_key_);
  }
}

PortsList SetBlackboard::provided_ports() {
  return {input_port<std::string>("value", "value to write, or {key} to copy an entry"),
          inout_port<std::string>("output_key", "name of the destination entry, or {key}")};
}

Status SetBlackboard::on_tick() {
  const PortBinding& key_port = ports()[1];
  if (key_port.kind == PortBinding::Kind::Entry) {
    // The destination is named by the value of the remapped entry (looked up again only when
    // that name changes).
    const auto* name = std::any_cast<std::string>(&key_port.entry->value);
    std::optional<std::string> converted;
    if (name == nullptr) {
      converted = detail::any_to_string(key_port.entry->value);
      if (!converted) {
        throw std::runtime_error("SetBlackboard '" + path() + "': output_key " + key_port.text +
                                 " holds no key name");
      }
      name = &*converted;
    }
    if (!target_ || *name != target_key_) {
      target_key_ = *name;
      target_ = blackboard()->get_or_create_entry(target_key_);
    }
  }
  if (!target_) return Status::Failure;
  const PortBinding& value = ports()[0];
  if (value.kind == PortBinding::Kind::Entry) {
    if (!value.entry->value.has_value()) return Status::Failure;
    if (value.entry != target_) target_->value = value.entry->value;
  } else {
    detail::write_any(target_->value, value.text);
  }
  ++target_->sequence;
  return Status::Success;
}

PortsList Sleep::provided_ports() {
  return {input_port<double>("msec", "milliseconds of injected time")};
}

Status Sleep::on_start() {
  const double msec = require_input<double>("msec");
  due_ = now() + msec / 1000.0;
  return msec <= 0.0 ? Status::Success : Status::Running;
}

Status Sleep::on_running() {
  return now() + 1e-9 >= due_ ? Status::Success : Status::Running;
}

}  // namespace linecrew::bt
