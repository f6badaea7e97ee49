// The world side of an event (faults, worker walks), shared by every simulated-UAV program.
#include "linecrew/sim/world_event.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "linecrew/check/timeline.hpp"

namespace linecrew::sim {
namespace {

void start_walk(WorldState& world, const WorkerMove& move, WorldEventEffect& effect) {
  const int wi = world.worker_index(move.worker);
  if (wi < 0) return;
  WorkerBody& w = world.workers[static_cast<std::size_t>(wi)];
  w.path = move.path;
  w.next = 0;
  w.speed = move.speed;
  effect.applied = true;
}

template <typename Fault>
void apply_fault(UavBody& b, SimulatedController& controller, const Fault& fault,
                 const std::vector<model::Vec3>& task_places, WorldEventEffect& effect) {
  effect.applied = true;
  if constexpr (std::is_same_v<Fault, BatteryDrop>) {
    b.charge -= fault.amount;
    b.fault_energy += fault.amount;
    b.min_charge = std::min(b.min_charge, b.charge);
    effect.battery_fault = true;
    if (b.charge < -check::kTolerance && !b.landed && b.alive) {
      b.depleted = true;
      controller.fail_permanently();
      effect.uav_down = true;
    }
  } else if constexpr (std::is_same_v<Fault, DrainFactor>) {
    b.drain_factor *= fault.factor;
    effect.battery_fault = true;
  } else if constexpr (std::is_same_v<Fault, UavFailure>) {
    controller.fail_permanently();
    effect.uav_down = true;
  } else if constexpr (std::is_same_v<Fault, TaskFailure>) {
    controller.arm_failure(task_places, fault.reason);
  }
}

}  // namespace

WorldEventEffect apply_world_event(WorldState& world, SimulatedController* controller,
                                   const Event& event,
                                   const std::vector<model::Vec3>& task_places) {
  WorldEventEffect effect;
  std::visit(
      [&](const auto& body) {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, WorkerMove>) {
          start_walk(world, body, effect);
        } else if constexpr (std::is_same_v<T, BatteryDrop> || std::is_same_v<T, DrainFactor> ||
                             std::is_same_v<T, UavFailure> || std::is_same_v<T, TaskFailure>) {
          effect.uav = world.uav_index(body.uav);
          if (effect.uav < 0 || !controller) return;
          apply_fault(world.uavs[static_cast<std::size_t>(effect.uav)], *controller, body,
                      task_places, effect);
        }
      },
      event.body);
  return effect;
}

}  // namespace linecrew::sim
