#pragma once
/// \file Dry run: tick a tree whose unregistered leaves follow a JSON script
/// (`linecrew bt run`, see docs/bt.md).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/bt/factory.hpp"
#include "linecrew/bt/status.hpp"
#include "linecrew/bt/tree.hpp"

namespace linecrew::bt {

/// A malformed dry-run script; what() is "SOURCE: /json/pointer: reason".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one scripted leaf returns, tick after tick (the last entry repeats).
struct LeafScript {
  bool condition = false;  ///< "kind": "condition" (else "action")
  std::vector<Status> returns;
};

/// A blackboard write applied before root tick `tick` (to the root blackboard, as a string).
struct BlackboardWrite {
  std::uint64_t tick = 0;
  std::string key;
  std::string value;
};

/// A parsed script. Every field is checked: unknown fields, wrong types and leaves the tree
/// does not use are errors naming their JSON pointer.
struct DryRunScript {
  std::map<std::string, LeafScript, std::less<>> leaves;
  std::vector<BlackboardWrite> blackboard;
  /// Injected time between root ticks, in ms ("tick_ms": tick k runs at (k-1) * tick_ms).
  /// Absent: the tree's clock is left alone (0, or what the caller sets).
  std::optional<double> tick_ms;
  std::string source = "<script>";
  /// Parses the JSON text; throws ScriptError.
  static DryRunScript parse(std::string_view json, const std::string& source = "<script>");
  /// Reads and parses a file; throws ScriptError.
  static DryRunScript parse_file(const std::filesystem::path& path);
};

/// One leaf event: event is "start", "run", "cond" (with status) or "halt".
struct ScriptEvent {
  std::string node;
  std::string event;
  std::optional<Status> status;
  bool operator==(const ScriptEvent&) const = default;
};

/// The outcome of one root tick.
struct TickRecord {
  std::uint64_t tick = 0;
  Status root = Status::Idle;
  std::vector<ScriptEvent> events;
  /// {"tick": 1, "root": "RUNNING", "events": [{"node": "A", "event": "start", "status": …}]}
  std::string to_json_line() const;
  /// Events as "A:start:SUCCESS" / "B:halt" strings (for tests).
  std::vector<std::string> event_strings() const;
};

/// A tree with scripted leaves. Every leaf whose type is not registered in the factory is
/// scripted by its name; a leaf missing from the script is a LoadError.
class DryRun {
 public:
  DryRun(Factory factory, DryRunScript script);
  DryRun(const DryRun&) = delete;  ///< leaves refer to this object: not copyable/movable
  DryRun& operator=(const DryRun&) = delete;
  /// Loads the tree (main_tree_to_execute or the only tree); throws LoadError, or ScriptError
  /// when a scripted leaf name is used by no leaf of the tree.
  void load_text(std::string_view xml, std::string source = "<text>");
  void load_file(const std::filesystem::path& path);
  /// Sets the clock, applies this tick's blackboard writes and ticks the root once.
  TickRecord tick();
  /// Called with each record as soon as its tick is done (records are not kept).
  using RecordSink = std::function<void(const TickRecord&)>;
  /// Ticks max_ticks times, or (nullopt) until the root is not RUNNING, at most
  /// kDefaultMaxTicks ticks; hands each record to `sink`. Returns the number of ticks done.
  std::uint64_t run(std::optional<std::uint64_t> max_ticks, const RecordSink& sink);
  /// Same, collecting the records (for tests and short runs).
  std::vector<TickRecord> run(std::optional<std::uint64_t> max_ticks = std::nullopt);
  /// Ticks done when no tick count is given and the root keeps RUNNING.
  static constexpr std::uint64_t kDefaultMaxTicks = 1000;
  const DryRunScript& script() const noexcept { return script_; }
  Tree& tree();
  Factory& factory() noexcept { return factory_; }

 private:
  void check_all_leaves_used() const;
  Factory factory_;
  DryRunScript script_;
  std::shared_ptr<std::vector<ScriptEvent>> sink_;
  std::set<std::string, std::less<>> used_;  ///< scripted leaf names the tree uses
  std::unique_ptr<Tree> tree_;
};

}  // namespace linecrew::bt
