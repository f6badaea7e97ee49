#pragma once
/// \file Observers of status changes: interface, recording observer, JSON-lines observer.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/bt/status.hpp"

namespace linecrew::bt {

class TreeNode;

/// One status change of one node during root tick `tick`.
struct StatusChange {
  std::uint64_t tick;
  const TreeNode* node;
  std::string_view path;  ///< e.g. "MainTree/Sequence/GoTo"
  std::string_view name;
  Status from;
  Status to;
};

/// Called synchronously on every status change of a tree it is attached to
/// (Tree::set_observer). With none attached the cost is one null-pointer check per change.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_status_change(const StatusChange& change) = 0;
};

/// Stores every change (for tests and the simulator).
class RecordingObserver final : public Observer {
 public:
  /// An owned copy of a StatusChange.
  struct Event {
    std::uint64_t tick;
    std::string path;
    std::string name;
    Status from;
    Status to;
    bool operator==(const Event&) const = default;
  };
  void on_status_change(const StatusChange& change) override;
  const std::vector<Event>& events() const noexcept { return events_; }
  void clear() noexcept { events_.clear(); }
  /// Events as "tick path FROM->TO" lines, handy in test assertions.
  std::vector<std::string> lines() const;

 private:
  std::vector<Event> events_;
};

/// Writes one JSON object per change:
/// {"tick":1,"uid":3,"path":"MainTree/Seq/A","name":"A","from":"IDLE","to":"RUNNING"}
class JsonLinesObserver final : public Observer {
 public:
  explicit JsonLinesObserver(std::ostream& out) : out_(&out) {}
  void on_status_change(const StatusChange& change) override;

 private:
  std::ostream* out_;
};

}  // namespace linecrew::bt
