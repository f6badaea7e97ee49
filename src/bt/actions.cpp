// Built-in leaves.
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
  if (key == nullptr) return;
  if (key->kind == PortBinding::Kind::Entry) {
    target_ = key->entry;
  } else if (key->kind == PortBinding::Kind::Literal && blackboard()) {
    target_ = blackboard()->get_or_create_entry(key->text);
  }
}

PortsList SetBlackboard::provided_ports() {
  return {input_port<std::string>("value", "value to write"),
          inout_port<std::string>("output_key", "destination: {key} or a key name")};
}

Status SetBlackboard::on_tick() {
  auto value = get_input<std::string>(std::size_t{0});
  if (!value || !target_) return Status::Failure;
  detail::write_any(target_->value, *std::move(value));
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
