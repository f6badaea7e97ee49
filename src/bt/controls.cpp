// Control nodes. The exact rules are documented in docs/bt.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "linecrew/bt/controls/fallback.hpp"
#include "linecrew/bt/controls/if_then_else.hpp"
#include "linecrew/bt/controls/parallel.hpp"
#include "linecrew/bt/controls/parallel_all.hpp"
#include "linecrew/bt/controls/reactive_fallback.hpp"
#include "linecrew/bt/controls/reactive_sequence.hpp"
#include "linecrew/bt/controls/sequence.hpp"
#include "linecrew/bt/controls/sequence_with_memory.hpp"
#include "linecrew/bt/controls/switch_node.hpp"
#include "linecrew/bt/controls/try_catch.hpp"
#include "linecrew/bt/controls/while_do_else.hpp"

namespace linecrew::bt {

// Sequence ------------------------------------------------------------------------------------
template <bool Yield>
Status Sequence::run() {
  const std::size_t n = children_.size();
  if (status() == Status::Idle) all_skipped_ = true;
  set_status(Status::Running);
  while (index_ < n) {
    TreeNode& child = *children_[index_];
    // AsyncSequence: a child that finished in the tick it started in yields.
    const bool started_now = Yield && child.status() == Status::Idle;
    const Status s = child.execute_tick();
    if (s == Status::Success) {
      all_skipped_ = false;
      ++index_;
      if (Yield && started_now && index_ < n) return Status::Running;
    } else if (s == Status::Running) {
      return Status::Running;
    } else if (s == Status::Failure) {
      reset_children_to(index_);  // the later children were not ticked since the last reset
      index_ = 0;
      return Status::Failure;
    } else {  // SKIPPED (execute_tick() rejects IDLE)
      ++index_;
    }
  }
  reset_children();
  index_ = 0;
  return all_skipped_ ? Status::Skipped : Status::Success;
}

Status Sequence::tick() {
  return run<false>();
}

Status AsyncSequence::tick() {
  return run<true>();
}

void Sequence::halt() {
  // Children after index_ have not been ticked since the last reset: IDLE already.
  const std::size_t last = index_;
  index_ = 0;
  reset_children_to(last);
}

// Fallback ------------------------------------------------------------------------------------
template <bool Yield>
Status Fallback::run() {
  const std::size_t n = children_.size();
  if (status() == Status::Idle) all_skipped_ = true;
  set_status(Status::Running);
  while (index_ < n) {
    TreeNode& child = *children_[index_];
    const bool started_now = Yield && child.status() == Status::Idle;
    const Status s = child.execute_tick();
    if (s == Status::Failure) {
      all_skipped_ = false;
      ++index_;
      if (Yield && started_now && index_ < n) return Status::Running;
    } else if (s == Status::Running) {
      return Status::Running;
    } else if (s == Status::Success) {
      reset_children_to(index_);  // the later children were not ticked since the last reset
      index_ = 0;
      return Status::Success;
    } else {
      ++index_;
    }
  }
  reset_children();
  index_ = 0;
  return all_skipped_ ? Status::Skipped : Status::Failure;
}

Status Fallback::tick() {
  return run<false>();
}

Status AsyncFallback::tick() {
  return run<true>();
}

void Fallback::halt() {
  // Children after index_ have not been ticked since the last reset: IDLE already.
  const std::size_t last = index_;
  index_ = 0;
  reset_children_to(last);
}

// SequenceWithMemory --------------------------------------------------------------------------
Status SequenceWithMemory::tick() {
  const std::size_t n = children_.size();
  if (status() == Status::Idle) all_skipped_ = true;
  set_status(Status::Running);
  while (index_ < n) {
    switch (children_[index_]->execute_tick()) {
      case Status::Running:
        return Status::Running;
      case Status::Failure:
        // Keep index_: the next tick re-ticks the failed child. Reset it and the later ones.
        halt_children_from(index_);
        return Status::Failure;
      case Status::Success:
        all_skipped_ = false;
        ++index_;
        break;
      case Status::Skipped:
      case Status::Idle:
        ++index_;
        break;
    }
  }
  reset_children();
  index_ = 0;
  return all_skipped_ ? Status::Skipped : Status::Success;
}

void SequenceWithMemory::halt() {
  // BT.CPP 4.x: the memory survives a halt (index_ is not reset).
  ControlNode::halt();
}

// Reactive ------------------------------------------------------------------------------------
namespace {
// `touched`: children after it have not been ticked since they were last halted, so they are
// IDLE and need no halt (it only saves reading them). Raised before a child is ticked, lowered
// only once the halts are done, so an exception leaves it on the safe side.
template <Status Continue, Status Stop>
Status reactive_tick(std::span<TreeNode* const> children, ReactiveRule rule,
                     std::uint32_t& touched) {
  const std::size_t n = children.size();
  const auto halt_up_to_touched = [&](std::size_t except) {
    ControlNode::halt_range(children, 0, touched, except);
  };
  bool all_skipped = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > touched) touched = static_cast<std::uint32_t>(i);
    const Status s = children[i]->execute_tick();
    if (s == Status::Running) {
      if (rule == ReactiveRule::V4) {
        halt_up_to_touched(i);
      } else {
        ControlNode::halt_range(children, i + 1, touched);
      }
      touched = static_cast<std::uint32_t>(i);  // V3: the earlier ones keep their status
      return Status::Running;
    }
    if (s == Stop) {
      halt_up_to_touched(n);
      touched = 0;
      return Stop;
    }
    if (s == Continue) {
      all_skipped = false;
    } else {  // SKIPPED
      children[i]->halt_node();
    }
  }
  halt_up_to_touched(n);
  touched = 0;
  return all_skipped ? Status::Skipped : Continue;
}
}  // namespace

ReactiveSequence::ReactiveSequence(NodeConfig config)
    : ControlNode(config), rule_(config.reactive_rule) {}

Status ReactiveSequence::tick() {
  set_status(Status::Running);
  return reactive_tick<Status::Success, Status::Failure>(children_, rule_, touched_);
}

void ReactiveSequence::halt() {
  reset_children_to(touched_);
  touched_ = 0;
}

ReactiveFallback::ReactiveFallback(NodeConfig config)
    : ControlNode(config), rule_(config.reactive_rule) {}

Status ReactiveFallback::tick() {
  set_status(Status::Running);
  return reactive_tick<Status::Failure, Status::Success>(children_, rule_, touched_);
}

void ReactiveFallback::halt() {
  reset_children_to(touched_);
  touched_ = 0;
}

// Parallel ------------------------------------------------------------------------------------
namespace {
int resolve_threshold(int t, int n) {
  return t < 0 ? std::max(n + t + 1, 0) : t;
}
}  // namespace

PortsList Parallel::provided_ports() {
  return {
      input_port<int>("success_count", "successes needed; negative: N+t+1").with_default("-1"),
      input_port<int>("failure_count", "failures that fail; negative: N+t+1").with_default("1")};
}

Status Parallel::tick() {
  const int n = static_cast<int>(children_.size());
  const int raw_success = get_input<int>(std::size_t{0}).value_or(-1);
  const int success_threshold = resolve_threshold(raw_success, n);
  const int failure_threshold = resolve_threshold(get_input<int>(std::size_t{1}).value_or(1), n);
  if (n < success_threshold) {
    throw std::logic_error("Parallel '" + path() +
                           "': fewer children than success_count, it can never succeed");
  }
  if (n < failure_threshold) {
    throw std::logic_error("Parallel '" + path() +
                           "': fewer children than failure_count, it can never fail");
  }
  if (done_.size() != children_.size()) done_.assign(children_.size(), 0);
  set_status(Status::Running);
  int skipped = 0;
  for (int i = 0; i < n; ++i) {
    if (done_[static_cast<std::size_t>(i)] != 0) continue;
    switch (children_[static_cast<std::size_t>(i)]->execute_tick()) {
      case Status::Success:
        done_[static_cast<std::size_t>(i)] = 1;
        ++successes_;
        break;
      case Status::Failure:
        done_[static_cast<std::size_t>(i)] = 1;
        ++failures_;
        break;
      case Status::Skipped:
      case Status::Idle:
        ++skipped;
        break;
      case Status::Running:
        break;
    }
    // With a negative success_count, children skipped in this tick count as successes against
    // the resolved threshold (BT.CPP 4.x).
    if (successes_ >= success_threshold ||
        (raw_success < 0 && successes_ + skipped >= success_threshold)) {
      halt();
      return Status::Success;
    }
    if (n - failures_ < success_threshold || failures_ >= failure_threshold) {
      halt();
      return Status::Failure;
    }
  }
  return skipped == n ? Status::Skipped : Status::Running;
}

void Parallel::halt() {
  std::fill(done_.begin(), done_.end(), std::uint8_t{0});
  successes_ = 0;
  failures_ = 0;
  ControlNode::halt();
}

// ParallelAll ---------------------------------------------------------------------------------
PortsList ParallelAll::provided_ports() {
  return {input_port<int>("max_failures", "failures that make it fail; negative: N+t+1")
              .with_default("1")};
}

Status ParallelAll::tick() {
  const int n = static_cast<int>(children_.size());
  const int max_failures = resolve_threshold(get_input<int>(std::size_t{0}).value_or(1), n);
  if (n < max_failures) {
    throw std::logic_error("ParallelAll '" + path() +
                           "': fewer children than max_failures, it can never fail");
  }
  if (done_.size() != children_.size()) done_.assign(children_.size(), 0);
  set_status(Status::Running);
  int skipped = 0;
  int completed = 0;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (done_[i] != 0) {
      ++completed;
      continue;
    }
    switch (children_[i]->execute_tick()) {
      case Status::Success:
        done_[i] = 1;
        ++completed;
        break;
      case Status::Failure:
        done_[i] = 1;
        ++completed;
        ++failures_;
        break;
      case Status::Skipped:
      case Status::Idle:
        ++skipped;
        break;
      case Status::Running:
        break;
    }
  }
  if (skipped == n) return Status::Skipped;
  if (skipped + completed >= n) {
    const Status result = failures_ >= max_failures ? Status::Failure : Status::Success;
    halt();
    return result;
  }
  return Status::Running;
}

void ParallelAll::halt() {
  std::fill(done_.begin(), done_.end(), std::uint8_t{0});
  failures_ = 0;
  ControlNode::halt();
}

// IfThenElse ----------------------------------------------------------------------------------
Status IfThenElse::tick() {
  const std::size_t n = children_.size();
  set_status(Status::Running);
  if (branch_ == 0) {
    const Status c = children_[0]->execute_tick();
    if (c == Status::Running) return Status::Running;
    if (c == Status::Success) {
      branch_ = 1;
    } else if (c == Status::Failure && n == 3) {
      branch_ = 2;
    } else {  // FAILURE without ELSE branch, or SKIPPED condition
      reset_children();
      return c;
    }
  }
  const Status s = children_[branch_]->execute_tick();
  if (s == Status::Running) return Status::Running;
  reset_children();
  branch_ = 0;
  return s;
}

void IfThenElse::halt() {
  branch_ = 0;
  ControlNode::halt();
}

// WhileDoElse ---------------------------------------------------------------------------------
Status WhileDoElse::tick() {
  const std::size_t n = children_.size();
  set_status(Status::Running);
  const Status c = children_[0]->execute_tick();
  if (c == Status::Running) return Status::Running;
  Status s = Status::Failure;
  if (c == Status::Success) {
    if (n == 3) halt_child(2);
    s = children_[1]->execute_tick();
  } else if (c == Status::Failure) {
    if (n == 3) {
      halt_child(1);
      s = children_[2]->execute_tick();
    }
  } else {  // SKIPPED condition
    s = Status::Skipped;
  }
  if (s == Status::Running) return Status::Running;
  reset_children();
  return s;
}

void WhileDoElse::halt() {
  ControlNode::halt();
}

// Switch --------------------------------------------------------------------------------------
SwitchNode::SwitchNode(NodeConfig config, int cases)
    : ControlNode(config), cases_(cases), enums_(std::move(config.enums)) {}

PortsList SwitchNode::ports_for(int cases) {
  PortsList ports{input_port<std::string>("variable", "value compared with the cases")};
  for (int i = 1; i <= cases; ++i) {
    ports.push_back(input_port<std::string>("case_" + std::to_string(i)));
  }
  return ports;
}

namespace {
// Complete text -> int: a registered enum name or a decimal integer (no sign '+', no blanks).
bool switch_int(std::string_view text, const ScriptingEnums* enums, long long& out) {
  if (enums != nullptr) {
    if (auto it = enums->find(text); it != enums->end()) {
      out = it->second;
      return true;
    }
  }
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

bool switch_real(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}
}  // namespace

bool switch_case_matches(std::string_view variable, std::string_view case_value,
                         const ScriptingEnums* enums) {
  if (variable == case_value) return true;
  long long a = 0;
  long long b = 0;
  if (switch_int(variable, enums, a) && switch_int(case_value, enums, b) && a == b) return true;
  double x = 0.0;
  double y = 0.0;
  constexpr double kEpsilon = std::numeric_limits<float>::epsilon();
  return switch_real(variable, x) && switch_real(case_value, y) && std::abs(x - y) <= kEpsilon;
}

Status SwitchNode::tick() {
  if (static_cast<int>(children_.size()) != cases_ + 1) {
    throw std::logic_error("Switch" + std::to_string(cases_) + " '" + path() + "' needs " +
                           std::to_string(cases_ + 1) + " children");
  }
  int match = cases_;
  if (auto variable = get_input<std::string>(std::size_t{0})) {
    for (int i = 0; i < cases_; ++i) {
      auto value = get_input<std::string>(static_cast<std::size_t>(i + 1));
      if (value && switch_case_matches(*variable, *value, enums_.get())) {
        match = i;
        break;
      }
    }
  }
  if (running_ != -1 && running_ != match) halt_child(static_cast<std::size_t>(running_));
  set_status(Status::Running);
  const Status s = children_[static_cast<std::size_t>(match)]->execute_tick();
  if (s == Status::Running) {
    running_ = match;
  } else if (s == Status::Skipped) {
    running_ = -1;  // as BT.CPP: a skipped case makes the Switch skipped, nothing to reset
  } else {
    reset_children();
    running_ = -1;
  }
  return s;
}

void SwitchNode::halt() {
  running_ = -1;
  ControlNode::halt();
}

}  // namespace linecrew::bt

namespace linecrew::bt {

// TryCatch ------------------------------------------------------------------------------------
PortsList TryCatch::provided_ports() {
  return {input_port<bool>("catch_on_halt", "run the catch child when halted in the try block")
              .with_default("false")};
}

Status TryCatch::run_catch() {
  const Status s = children_.back()->execute_tick();
  if (s == Status::Running) return Status::Running;
  reset_children();
  index_ = 0;
  in_catch_ = false;
  return Status::Failure;  // whatever the catch child returned
}

Status TryCatch::tick() {
  if (status() == Status::Idle) {
    all_skipped_ = true;
    in_catch_ = false;
  }
  set_status(Status::Running);
  if (in_catch_) return run_catch();
  const std::size_t try_count = children_.size() - 1;
  while (index_ < try_count) {
    switch (children_[index_]->execute_tick()) {
      case Status::Running:
        return Status::Running;
      case Status::Failure:
        reset_children();
        index_ = 0;
        in_catch_ = true;
        return run_catch();  // the catch child starts in the same tick
      case Status::Success:
        all_skipped_ = false;
        ++index_;
        break;
      case Status::Skipped:
      case Status::Idle:
        ++index_;
        break;
    }
  }
  reset_children();
  index_ = 0;
  return all_skipped_ ? Status::Skipped : Status::Success;
}

void TryCatch::halt() {
  const bool catch_on_halt = get_input<bool>(std::size_t{0}).value_or(false);
  if (catch_on_halt && !in_catch_ && status() == Status::Running) {
    for (std::size_t i = 0; i + 1 < children_.size(); ++i) halt_child(i);
    // Best-effort cleanup: the catch child gets one tick and is halted if still running.
    if (children_.back()->execute_tick() == Status::Running) halt_child(children_.size() - 1);
  }
  index_ = 0;
  in_catch_ = false;
  ControlNode::halt();
}

}  // namespace linecrew::bt
