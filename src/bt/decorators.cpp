// Decorators and SubTree. The exact rules are documented in docs/bt.md.
#include <limits>
#include <stdexcept>
#include <string>

#include "linecrew/bt/decorators/delay.hpp"
#include "linecrew/bt/decorators/entry_updated.hpp"
#include "linecrew/bt/decorators/force_failure.hpp"
#include "linecrew/bt/decorators/force_running.hpp"
#include "linecrew/bt/decorators/force_success.hpp"
#include "linecrew/bt/decorators/inverter.hpp"
#include "linecrew/bt/decorators/keep_running_until_failure.hpp"
#include "linecrew/bt/decorators/repeat.hpp"
#include "linecrew/bt/decorators/retry_until_successful.hpp"
#include "linecrew/bt/decorators/run_once.hpp"
#include "linecrew/bt/decorators/subtree.hpp"
#include "linecrew/bt/decorators/timeout.hpp"

namespace linecrew::bt {

namespace {
// Tolerance for comparing injected times (seconds).
constexpr double kTimeEpsilon = 1e-9;
}  // namespace

Status Inverter::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  switch (s) {
    case Status::Success:
      reset_child();
      return Status::Failure;
    case Status::Failure:
      reset_child();
      return Status::Success;
    default:
      return s;
  }
}

Status ForceSuccess::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  if (is_completed(s)) {
    reset_child();
    return Status::Success;
  }
  return s;
}

Status ForceFailure::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  if (is_completed(s)) {
    reset_child();
    return Status::Failure;
  }
  return s;
}

Status ForceRunning::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  if (s != Status::Running) reset_child();
  return Status::Running;
}

Status KeepRunningUntilFailure::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  switch (s) {
    case Status::Failure:
      reset_child();
      return Status::Failure;
    case Status::Success:
      reset_child();
      return Status::Running;
    default:
      return s;
  }
}

// Repeat ----------------------------------------------------------------------------------------
PortsList Repeat::provided_ports() {
  return {input_port<int>("num_cycles", "repetitions; -1 repeats forever")};
}

Status Repeat::tick() {
  const int cycles = require_input<int>("num_cycles");
  bool loop = count_ < cycles || cycles == -1;
  set_status(Status::Running);
  while (loop) {
    const Status before = child_->status();
    const Status s = child_->execute_tick();
    switch (s) {
      case Status::Success:
        ++count_;
        loop = count_ < cycles || cycles == -1;
        reset_child();
        // A child that finished synchronously yields: the next cycle starts next tick.
        if (before != Status::Running && loop) return Status::Running;
        break;
      case Status::Failure:
        count_ = 0;
        reset_child();
        return Status::Failure;
      case Status::Running:
        return Status::Running;
      case Status::Skipped:
      case Status::Idle:
        reset_child();
        return Status::Skipped;
    }
  }
  count_ = 0;
  return Status::Success;
}

void Repeat::halt() {
  count_ = 0;
  DecoratorNode::halt();
}

// RetryUntilSuccessful --------------------------------------------------------------------------
PortsList RetryUntilSuccessful::provided_ports() {
  return {input_port<int>("num_attempts", "attempts; -1 retries forever")};
}

Status RetryUntilSuccessful::tick() {
  int attempts = require_input<int>("num_attempts");
  bool loop = tries_ < attempts || attempts == -1;
  set_status(Status::Running);
  while (loop) {
    const Status before = child_->status();
    const Status s = child_->execute_tick();
    switch (s) {
      case Status::Success:
        tries_ = 0;
        reset_child();
        return Status::Success;
      case Status::Failure:
        ++tries_;
        // num_attempts is read again: the child may have changed it (as BT.CPP)
        attempts = require_input<int>("num_attempts");
        loop = tries_ < attempts || attempts == -1;
        reset_child();
        // A child that failed synchronously yields: the next attempt starts next tick.
        if (before != Status::Running && loop) return Status::Running;
        break;
      case Status::Running:
        return Status::Running;
      case Status::Skipped:
      case Status::Idle:
        reset_child();
        return Status::Skipped;
    }
  }
  tries_ = 0;
  return Status::Failure;
}

void RetryUntilSuccessful::halt() {
  tries_ = 0;
  DecoratorNode::halt();
}

// RunOnce ---------------------------------------------------------------------------------------
PortsList RunOnce::provided_ports() {
  return {input_port<bool>("then_skip", "after the first run: SKIPPED (true) or the cached status")
              .with_default("true")};
}

Status RunOnce::tick() {
  if (done_) {
    return get_input<bool>(std::size_t{0}).value_or(true) ? Status::Skipped : result_;
  }
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  if (is_completed(s)) {
    done_ = true;
    result_ = s;
    reset_child();
  }
  return s;
}

// Timeout ---------------------------------------------------------------------------------------
PortsList Timeout::provided_ports() {
  return {input_port<double>("msec", "deadline in milliseconds of injected time")};
}

Status Timeout::tick() {
  if (!started_) {
    const double msec = require_input<double>("msec");
    if (!(msec >= 0.0)) throw std::runtime_error("Timeout '" + path() + "': msec must be >= 0");
    started_ = true;
    // msec = 0 means "no timer", as BT.CPP (which only arms its timer for msec > 0).
    deadline_ = msec > 0.0 ? now() + msec / 1000.0 : std::numeric_limits<double>::infinity();
    set_status(Status::Running);
  } else if (now() + kTimeEpsilon >= deadline_) {
    started_ = false;
    reset_child();  // halts the RUNNING child
    return Status::Failure;
  }
  const Status s = child_->execute_tick();
  if (is_completed(s)) {  // a skipped child leaves the timer armed, as BT.CPP
    started_ = false;
    reset_child();
  }
  return s;
}

void Timeout::halt() {
  started_ = false;
  DecoratorNode::halt();
}

// Delay -----------------------------------------------------------------------------------------
PortsList Delay::provided_ports() {
  return {input_port<double>("delay_msec", "delay in milliseconds of injected time")};
}

Status Delay::tick() {
  if (!started_) {
    const double msec = require_input<double>("delay_msec");
    if (!(msec >= 0.0)) {
      throw std::runtime_error("Delay '" + path() + "': delay_msec must be >= 0");
    }
    started_ = true;
    due_ = now() + msec / 1000.0;
    set_status(Status::Running);
  }
  if (now() + kTimeEpsilon < due_) return Status::Running;
  const Status s = child_->execute_tick();
  if (is_completed(s)) {
    started_ = false;
    reset_child();
  }
  return s;
}

void Delay::halt() {
  started_ = false;
  DecoratorNode::halt();
}

// SubTree ---------------------------------------------------------------------------------------
Status SubTreeNode::tick() {
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  if (is_completed(s)) reset_child();
  return s;
}

}  // namespace linecrew::bt

namespace linecrew::bt {

// EntryUpdated -----------------------------------------------------------------------------------
EntryWatch::EntryWatch(const TreeNode& node) {
  const PortBinding& port = node.ports().front();
  entry_ = port.kind == PortBinding::Kind::Entry
               ? port.entry
               : node.blackboard()->get_or_create_entry(port.text);
  // seen_ = 0 ("never written"): a value written before the first tick counts as an update.
}

bool EntryWatch::consume_update() noexcept {
  if (entry_->sequence == seen_) return false;
  seen_ = entry_->sequence;
  return true;
}

EntryUpdated::EntryUpdated(NodeConfig config, Status if_not_updated)
    : DecoratorNode(std::move(config)), watch_(*this), if_not_updated_(if_not_updated) {}

PortsList EntryUpdated::provided_ports() {
  return {input_port<std::string>("entry", "the blackboard entry watched: {key} or a key name")};
}

Status EntryUpdated::tick() {
  if (!child_running_ && !watch_.consume_update()) return if_not_updated_;
  set_status(Status::Running);
  const Status s = child_->execute_tick();
  child_running_ = s == Status::Running;
  if (is_completed(s)) reset_child();
  return s;
}

void EntryUpdated::halt() {
  child_running_ = false;
  DecoratorNode::halt();
}

WasEntryUpdated::WasEntryUpdated(NodeConfig config)
    : SyncActionNode(std::move(config)), watch_(*this) {}

PortsList WasEntryUpdated::provided_ports() {
  return EntryUpdated::provided_ports();
}

Status WasEntryUpdated::on_tick() {
  return watch_.consume_update() ? Status::Success : Status::Failure;
}

}  // namespace linecrew::bt
