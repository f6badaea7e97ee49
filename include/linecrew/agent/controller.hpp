#pragma once
/// \file The low-level controller interface: what an Agent Behavior Manager asks of the
/// autopilot. Asynchronous (start / poll / cancel) so behavior-tree leaves never block.
/// The simulator implements it; a real autopilot plugs in the same way.

#include <string>
#include <string_view>

#include "linecrew/model/geometry.hpp"

namespace linecrew::agent {

/// The commands a UAV's low-level layer executes, one at a time.
enum class CommandKind {
  go_to,       ///< fly to `target`
  take_image,  ///< take one image at the current place of `target` (a waypoint), `duration` s
  /// Hold `target` (a viewpoint) watching `worker` for `duration` s of work (ends on its own,
  /// like take_image), or until cancelled when `duration` is 0.
  monitor,
  pick_tool,        ///< pick `tool` at the depot where the UAV is
  drop_tool,        ///< drop `tool` at the depot where the UAV is
  hand_over_tool,   ///< hand `tool` to `worker`, `duration` s
  land_and_charge,  ///< land at `station` (where the UAV is) and charge to full
  /// Hover (or stay landed) where it is until cancelled, or with `duration` > 0 for that many
  /// seconds from when it is started, then succeed (the end of a wait at its planned time). With
  /// `station` set: land there and stay landed (a landed wait).
  hold,
  /// Land where the UAV is, station or not, and stay landed; succeeds once landed. Nothing is
  /// charged: the agent's last resort when no station is within reach (docs/agent.md "Landing
  /// margin").
  land,
};

std::string_view to_string(CommandKind kind);

/// One command with its arguments (unused ones stay empty).
struct Command {
  CommandKind kind = CommandKind::hold;
  model::Vec3 target = model::Vec3::Zero();
  std::string tool;
  std::string worker;
  std::string station;
  double duration = 0.0;
  bool operator==(const Command&) const = default;
};

/// Progress of the current command.
enum class CommandStatus { idle, running, succeeded, failed };

std::string_view to_string(CommandStatus status);

/// What poll() reports.
struct CommandState {
  CommandStatus status = CommandStatus::idle;
  std::string failure_reason;  ///< when failed
};

/// What the UAV senses of itself.
struct Sensors {
  model::Vec3 position = model::Vec3::Zero();
  double charge = 0.0;
  bool has_tool = false;
  std::string tool;
  bool landed = false;
};

/// A UAV's low-level controller. start() replaces any running command (the caller cancels
/// first when it cares); poll() never blocks; cancel() stops the current command at once.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual void start(const Command& command) = 0;
  virtual CommandState poll() = 0;
  virtual void cancel() = 0;
  virtual Sensors sensors() const = 0;
  /// The sensors into `out`, as `out = sensors()` (the default) would leave it. An agent reads
  /// them every tick into the same object: a controller may override this to fill it in place.
  virtual void read_sensors(Sensors& out) const { out = sensors(); }
};

}  // namespace linecrew::agent
