#pragma once
/// \file LoopInt / LoopDouble / LoopString / LoopBool: run the child once per queue element.

#include <deque>
#include <memory>
#include <string>
#include <string_view>

#include "linecrew/bt/decorators/decorator_node.hpp"

namespace linecrew::bt {

/// A queue shared through the blackboard; the loop pops it in place (BT.CPP's SharedQueue).
template <class T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

/// "1;2;3" -> a queue (each element converted with Convert<T>; empty text -> empty queue).
template <class T>
struct Convert<SharedQueue<T>> {
  static SharedQueue<T> from_string(std::string_view text) {
    auto queue = std::make_shared<std::deque<T>>();
    while (!text.empty()) {
      const std::size_t cut = text.find(';');
      queue->push_back(T(Convert<T>::from_string(text.substr(0, cut))));
      if (cut == std::string_view::npos) break;
      text.remove_prefix(cut + 1);
    }
    return queue;
  }
};

/// Pops the front of `queue` into `value` and ticks the child, once per element, as BT.CPP
/// 4.x: RUNNING while elements remain (also after the child succeeds), FAILURE when the child
/// fails, and `if_empty` (default SUCCESS) once the queue is empty and the child is not
/// running. A literal `queue="1;2;3"` is copied afresh each time the node starts; a {key} entry
/// holding a SharedQueue<T> is popped in place; one holding text is parsed when the node starts.
template <class T>
class LoopNode final : public DecoratorNode {
 public:
  explicit LoopNode(NodeConfig config) : DecoratorNode(std::move(config)) {}
  /// Ports: queue (inout SharedQueue<T>), if_empty (status, default SUCCESS), value (output T).
  static PortsList provided_ports() {
    return {
        inout_port<SharedQueue<T>>("queue", "elements, e.g. 1;2;3 or {key}"),
        input_port<Status>("if_empty", "status once the queue is empty").with_default("SUCCESS"),
        output_port<T>("value", "the current element")};
  }

 protected:
  Status tick() override {
    if (status() == Status::Idle) start();
    bool popped = false;
    if (!child_running_ && queue_ && !queue_->empty()) {
      T value = std::move(queue_->front());
      queue_->pop_front();
      set_output("value", std::move(value));
      popped = true;
    }
    if (!popped && !child_running_) {
      return get_input<Status>(std::size_t{1}).value_or(Status::Success);
    }
    set_status(Status::Running);
    const Status s = child_->execute_tick();
    child_running_ = s == Status::Running;
    if (is_completed(s)) reset_child();
    return s == Status::Failure ? Status::Failure : Status::Running;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  void start() {
    child_running_ = false;
    const PortBinding& port = ports().front();
    if (port.kind == PortBinding::Kind::Literal) {
      const auto* fixed = std::any_cast<SharedQueue<T>>(&port.literal);
      queue_ = fixed != nullptr && *fixed ? std::make_shared<std::deque<T>>(**fixed) : nullptr;
    } else if (port.kind == PortBinding::Kind::Entry) {
      const std::any& v = port.entry->value;
      if (const auto* shared = std::any_cast<SharedQueue<T>>(&v)) {
        queue_ = *shared;
      } else if (const auto* text = std::any_cast<std::string>(&v)) {
        queue_ = Convert<SharedQueue<T>>::from_string(*text);
      } else {
        queue_ = nullptr;  // unset: the queue is empty
      }
    }
  }

  SharedQueue<T> queue_;
  bool child_running_ = false;
};

}  // namespace linecrew::bt
