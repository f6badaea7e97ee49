#pragma once
// Internal: the state shared by the agent and its leaf nodes. Leaves read and change the
// mission only through it, so the bookkeeping (current step, outcomes, controller ownership)
// lives in one place.

#include <any>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "linecrew/agent/agent_config.hpp"
#include "linecrew/agent/controller.hpp"
#include "linecrew/agent/landing_margin.hpp"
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
  /// The station chosen when the agent last had to land on its own: an element of
  /// config.stations (which outlives the context), or null.
  const StationPlace* refuge = nullptr;
  std::string last_failure;  ///< reason of the last failed action (for ReportStepFailure)
  /// Failed own tool drops during the current step (see AgentConfig::max_own_drop_attempts).
  int own_drop_failures = 0;
  std::vector<TaskOutcome> outcomes;
  /// The landing-margin arithmetic; empty when the configuration gives no battery.
  std::optional<LandingMargin> landing;
  /// Set by a leaf whose unplanned activity would cross the landing margin: the agent starts
  /// the emergency protocol ("battery critical") right after the tick. Holds the reason.
  std::string margin_short;
  /// Plan version for which the agent last started the protocol on its own margin check (at
  /// most once per plan: a planner that keeps sending nothing cannot make it loop).
  std::optional<std::uint64_t> margin_reported;

  // --- queries -----------------------------------------------------------------------
  const QueuedStep* current() const {
    return index < queue.steps.size() ? &queue.steps[index] : nullptr;
  }
  bool idle() const { return current() == nullptr; }
  bool mission_over() const { return queue.plan_version > 0 && !emergency && idle(); }
  bool is_current(model::StepKind kind) const;
  bool is_current_task(model::TaskKind kind) const;
  /// The controller's sensors as this tick sees them: read once, then again only after a call
  /// that may change the controller (start, poll, cancel) or a new tick (forget_sensors()).
  const Sensors& sensors() const {
    if (!sensors_fresh_) {
      controller.read_sensors(sensors_);
      sensors_fresh_ = true;
    }
    return sensors_;
  }
  /// The next sensors() reads the controller again (called at the start of every tick).
  void forget_sensors() noexcept { sensors_fresh_ = false; }
  bool near(const model::Vec3& target) const;
  bool battery_full() const;
  /// Seconds of work done on the current step (relative to its offset).
  double progress() const;
  /// Tool the current step needs or handles (execute: the task's tool; pick/drop: the tool).
  const std::string& current_tool() const;
  /// Where `tool` is picked / dropped: a pick/drop step of the queue, else the configured
  /// depot; nullopt when unknown.
  std::optional<model::Vec3> depot_of(const std::string& tool) const;
  /// The carried tool when it is wrong or unneeded for the queue ahead (see NeedToDropTool).
  std::optional<std::string> tool_to_drop() const;

  // --- landing margin (all true / harmless without a configured battery) -------------------
  /// The UAV now, as the margin check sees it (progress of the current step included).
  MarginState margin_state() const;
  /// The queue from the current step on.
  std::span<const QueuedStep> remaining() const;
  /// Energy the continuous checks tolerate below the margin (AgentConfig::margin_noise).
  double margin_noise() const { return config.margin_noise * config.capacity; }
  /// Whether a detour to `target` with `hover_seconds` there, then the rest of the queue, keeps
  /// the reserve (and, with `on_time`, leaves the current step no later than it already is);
  /// else false with the reason in `why`.
  bool detour_fits(const model::Vec3& target, double hover_seconds, bool on_time,
                   std::string& why) const;
  /// Slack of the rest of the queue from here (LandingMargin::walk); +inf without a battery.
  double queue_slack() const;
  /// Airborne, and the charge no longer covers reserve + the flight to the nearest station
  /// (beyond the noise): the UAV must go straight to a station.
  bool short_of_landing_margin() const;
  /// Not at `target`, and not even the flight straight there is covered (landed away from a
  /// station this stays true: the UAV must not take off).
  bool out_of_reach(const model::Vec3& target) const;
  /// A leaf's unplanned activity would cross the margin: the protocol starts after this tick.
  void report_margin_short(std::string why) {
    if (margin_short.empty()) margin_short = std::move(why);
  }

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
  /// The controller reports the current step's `length` seconds of work done (a timed
  /// monitor): progress is that length, whatever the tick grid measured.
  void finish_work(double length) {
    work_started_.reset();
    work_base_ = length;
  }
  /// The current step's work is dropped (a pause): its progress goes back to zero.
  void stop_work() {
    work_started_.reset();
    work_base_ = 0.0;
    run_from_.reset();
  }
  /// Work offset at which the current step's uninterrupted run began (TaskOutcome::run_from):
  /// below its offset when a new queue re-based the running step, else its offset.
  double run_from() const;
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
  CommandState poll() {
    CommandState state = controller.poll();
    forget_sensors();
    return state;
  }
  void cancel(const bt::TreeNode* owner);
  void cancel_any();
  /// Forgets a command that finished by itself (nothing to cancel).
  void release(const bt::TreeNode* owner) {
    if (owner_ == owner) owner_ = nullptr;
  }
  const bt::TreeNode* command_owner() const { return owner_; }

 private:
  const bt::TreeNode* owner_ = nullptr;
  mutable Sensors sensors_;
  mutable bool sensors_fresh_ = false;
  std::optional<double> work_started_;
  double work_base_ = 0.0;
  /// Set while the current step continues a run begun under an earlier queue: where it began.
  std::optional<double> run_from_;

 private:
  /// One key publish() writes and keeps its last value of: its entry (kept instead of a lookup
  /// per tick; a plain pointer: the root blackboard never drops an entry, and `blackboard`
  /// outlives these slots) and the entry's sequence right after our last write. While that
  /// sequence is the entry's, the entry holds exactly our last write.
  struct PublishedEntry {
    bt::Blackboard::Entry* entry = nullptr;
    std::uint64_t sequence = 0;  ///< entry->sequence after our last write
  };
  /// Writes `value` to `key` as a write of the blackboard does (value, then sequence + 1), but
  /// leaves the stored value alone when it is bit-identical to our last write (`last`) and
  /// nobody wrote the entry since (its sequence is still ours). The sequence is bumped either
  /// way, so watchers (WasEntryUpdated, SkipUnlessUpdated) still see a write every publish.
  template <class T>
  void put(PublishedEntry& slot, T& last, const char* key, const std::type_identity_t<T>& value) {
    if (!claim(slot, key) || !same_bits(last, value)) {
      bt::detail::write_any(slot.entry->value, value);
      last = value;
    }
    slot.sequence = ++slot.entry->sequence;
  }
  /// A double, which std::any stores inline: compared with what the entry holds, so no copy
  /// and no sequence check are needed (whoever wrote it, an equal double is the same write).
  void put(bt::Blackboard::Entry*& slot, const char* key, double value) {
    if (slot == nullptr) slot = blackboard->get_or_create_entry(key).get();
    const double* stored = std::any_cast<double>(&slot->value);
    if (stored == nullptr || !same_bits(*stored, value)) bt::detail::write_any(slot->value, value);
    ++slot->sequence;
  }
  /// A key whose value is known to equal our last write `last` (same PublishBasis): only the
  /// sequence moves, unless something else wrote the entry since (then our value is written
  /// again, as put() would). `last` is not read otherwise.
  template <class T>
  void put_again(PublishedEntry& slot, const T& last, const char* key) {
    if (!claim(slot, key)) bt::detail::write_any(slot.entry->value, last);
    slot.sequence = ++slot.entry->sequence;
  }
  /// Finds the entry on first use; true when it still holds our last write.
  bool claim(PublishedEntry& slot, const char* key) {
    if (slot.entry == nullptr) {
      slot.entry = blackboard->get_or_create_entry(key).get();
      return false;
    }
    return slot.entry->sequence == slot.sequence;
  }
  /// Writes `value` once, when the entry holds none (drop_tool, drop_depot: NeedToDropTool's).
  template <class T>
  void put_once(bt::Blackboard::Entry*& slot, const char* key, T&& value) {
    if (slot == nullptr) slot = blackboard->get_or_create_entry(key).get();
    if (slot->value.has_value()) return;
    bt::detail::write_any(slot->value, std::forward<T>(value));
    ++slot->sequence;
  }
  /// Equality that tells -0.0 from 0.0 (and a NaN is never equal): the stored value must be
  /// exactly what a write would have stored.
  static bool same_bits(double a, double b) noexcept {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  }
  static bool same_bits(const model::Vec3& a, const model::Vec3& b) noexcept {
    return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
  }
  static bool same_bits(const std::string& a, const std::string& b) noexcept { return a == b; }

  /// What publish()'s string keys, the depot of task_tool and the Vec3 keys not taken from the
  /// position are computed from, besides the constant configuration: the queue (a new one
  /// always has a newer plan version or no steps: steps are never changed in place), the
  /// current step and the refuge.
  struct PublishBasis {
    const QueuedStep* step = nullptr;
    std::uint64_t plan_version = 0;
    std::size_t steps = 0;
    const StationPlace* refuge = nullptr;
    bool operator==(const PublishBasis&) const = default;
  };
  /// publish() with a new basis: every value worked out and compared with our last write.
  void publish_changed(const QueuedStep* step, const model::Vec3& position);
  /// publish() under the basis of the last one: only the keys taken from the position or the
  /// time are compared; the others' sequences move (their values are our last writes).
  void publish_same(const QueuedStep* step, const model::Vec3& position);

  /// The basis of the last publish() (nothing before the first one).
  std::optional<PublishBasis> basis_;
  /// depot_of(current_tool()) at basis_.
  std::optional<model::Vec3> basis_depot_;

  /// What publish() touches on every call, side by side (a few cache lines per UAV): the
  /// entries and our sequences, in publish()'s order, which is also the order the keys are
  /// created in. The last values (`last_`) are read only when they may have changed.
  struct PublishedSlots {
    PublishedEntry home, home_station, place;
    bt::Blackboard::Entry* step_start = nullptr;
    bt::Blackboard::Entry* step_end = nullptr;
    bt::Blackboard::Entry* step_length = nullptr;
    PublishedEntry task_tool, worker, station, tool_depot, charging_spot, charging_station;
    bt::Blackboard::Entry* drop_tool = nullptr;
    bt::Blackboard::Entry* drop_depot = nullptr;
  };
  PublishedSlots slots_;
  /// Our last write of each key publish() keeps a copy of (Vec3 and string values live in
  /// their own allocations: an unchanged one is compared here, not there).
  struct PublishedValues {
    model::Vec3 home = model::Vec3::Zero();
    model::Vec3 place = model::Vec3::Zero();
    model::Vec3 tool_depot = model::Vec3::Zero();
    model::Vec3 charging_spot = model::Vec3::Zero();
    std::string home_station, task_tool, worker, station, charging_station;
  };
  PublishedValues last_;
};

/// Registers every mission leaf type in `factory`, bound to `ctx`.
void register_mission_leaves(bt::Factory& factory, MissionContext& ctx);

/// True when two steps ask for the same work (kind, task, slot, place, worker, tool,
/// station); times, offsets and lengths may differ.
bool same_work(const QueuedStep& a, const QueuedStep& b, double tolerance);

}  // namespace linecrew::agent::detail
