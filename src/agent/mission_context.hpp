#pragma once
// Internal: the state shared by the agent and its leaf nodes. Leaves read and change the
// mission only through it, so the bookkeeping (current step, outcomes, controller ownership)
// lives in one place.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "linecrew/agent/agent_config.hpp"
#include "linecrew/agent/controller.hpp"
#include "linecrew/agent/messages.hpp"
#include "linecrew/bt/blackboard.hpp"

namespace linecrew::bt {
class Factory;
class TreeNode;
}  // namespace linecrew::bt

namespace linecrew::agent::detail {

/// Blackboard keys the agent keeps up to date for the tree (see docs/agent.md).
namespace keys {
inline constexpr const char* place = "place";
inline constexpr const char* step_start = "step_start";
inline constexpr const char* step_end = "step_end";
inline constexpr const char* step_length = "step_length";
inline constexpr const char* task_tool = "task_tool";
inline constexpr const char* worker = "worker";
inline constexpr const char* station = "station";
inline constexpr const char* tool_depot = "tool_depot";
inline constexpr const char* charging_spot = "charging_spot";
inline constexpr const char* charging_station = "charging_station";
inline constexpr const char* home = "home";
inline constexpr const char* home_station = "home_station";
inline constexpr const char* drop_tool = "drop_tool";
inline constexpr const char* drop_depot = "drop_depot";
}  // namespace keys

class MissionContext {
 public:
  MissionContext(const AgentConfig& config, Controller& controller);

  const AgentConfig& config;
  Controller& controller;
  bt::Blackboard::Ptr blackboard = bt::Blackboard::create();

  TaskQueue queue;
  std::size_t index = 0;  ///< current step; == queue.steps.size() when idle
  double now = 0.0;
  bool emergency = false;
  std::string emergency_reason;
  bool link_ok = true;
  bool low_battery = false;  ///< latched below enough_charge until full
  /// Planner silence longer than config.pause_after: discrete work waits.
  bool paused = false;
  /// The station chosen when the agent last had to land on its own (config.stations).
  std::optional<std::pair<std::string, model::Vec3>> refuge;
  std::string last_failure;  ///< reason of the last failed action (for ReportStepFailure)
  /// Failed own tool drops during the current step (see AgentConfig::max_own_drop_attempts).
  int own_drop_failures = 0;
  std::vector<TaskOutcome> outcomes;

  // --- queries -----------------------------------------------------------------------
  const QueuedStep* current() const;
  bool idle() const { return current() == nullptr; }
  bool mission_over() const { return queue.plan_version > 0 && !emergency && idle(); }
  bool is_current(model::StepKind kind) const;
  bool is_current_task(model::TaskKind kind) const;
  Sensors sensors() const { return controller.sensors(); }
  bool near(const model::Vec3& target) const;
  bool battery_full() const;
  /// Seconds of work done on the current step (relative to its offset).
  double progress() const;
  /// Tool the current step needs or handles (execute: the task's tool; pick/drop: the tool).
  std::string current_tool() const;
  /// Where `tool` is picked / dropped: a pick/drop step of the queue, else the configured
  /// depot; nullopt when unknown.
  std::optional<model::Vec3> depot_of(const std::string& tool) const;
  /// The carried tool when it is wrong or unneeded for the queue ahead (see NeedToDropTool).
  std::optional<std::string> tool_to_drop() const;

  // --- step bookkeeping ----------------------------------------------------------------
  /// The current step's work starts now (TakeImage, MonitorWorker, DeliverTool).
  void begin_work();
  /// Reports the current step and moves to the next one.
  void complete_step();
  void fail_step(const std::string& reason);
  /// An outcome for step `i` of the queue with the given work done.
  TaskOutcome outcome_for(std::size_t i, OutcomeKind kind, double work_done,
                          const std::string& reason) const;
  void reset_work();
  /// The current step's work is dropped (a pause): its progress goes back to zero.
  void stop_work() {
    work_started_.reset();
    work_base_ = 0.0;
  }
  /// Seconds a pick / drop takes now: config.tool_handling_time, at least the planned length
  /// of a current pick_tool / drop_tool step.
  double tool_handling_duration() const;
  /// Picks the refuge (nearest configured station) when none is chosen; no-op without stations.
  void choose_refuge();
  /// Rebases the progress when a new queue keeps the current step (its offset may differ).
  void rebase_work(double old_offset, double new_offset);
  /// Writes the blackboard keys for the current step (call after any change of step).
  void publish();
  /// Latches / clears the low-battery state from the current charge.
  void update_battery();

  // --- controller ownership: one command at a time, cancelled only by its owner ---------
  void start(const bt::TreeNode* owner, const Command& command);
  CommandState poll() { return controller.poll(); }
  void cancel(const bt::TreeNode* owner);
  void cancel_any();
  /// Forgets a command that finished by itself (nothing to cancel).
  void release(const bt::TreeNode* owner) {
    if (owner_ == owner) owner_ = nullptr;
  }
  const bt::TreeNode* command_owner() const { return owner_; }

 private:
  const bt::TreeNode* owner_ = nullptr;
  std::optional<double> work_started_;
  double work_base_ = 0.0;

 private:
  /// publish() writes the same keys every tick: keep their entries instead of looking them up.
  template <class T>
  void put(std::size_t slot, const char* key, T&& value) {
    auto& entry = published_[slot];
    if (!entry) entry = blackboard->get_or_create_entry(key);
    bt::detail::write_any(entry->value, std::forward<T>(value));
    ++entry->sequence;
  }
  std::array<std::shared_ptr<bt::Blackboard::Entry>, 12> published_{};
};

/// Registers every mission leaf type in `factory`, bound to `ctx`.
void register_mission_leaves(bt::Factory& factory, MissionContext& ctx);

/// True when two steps ask for the same work (kind, task, slot, place, worker, tool,
/// station); times, offsets and lengths may differ.
bool same_work(const QueuedStep& a, const QueuedStep& b, double tolerance);

}  // namespace linecrew::agent::detail
