#pragma once
/// \file The world side of an event: what a fault or a worker's walk does to the simulated
/// world, in one place for every program that flies simulated UAVs (the simulator, a node
/// flying one simulated UAV on its own clock).

#include <vector>

#include "linecrew/model/geometry.hpp"
#include "linecrew/sim/events.hpp"
#include "linecrew/sim/simulated_controller.hpp"
#include "linecrew/sim/world_state.hpp"

namespace linecrew::sim {

/// What apply_world_event did, for the caller's own bookkeeping (links, traces).
struct WorldEventEffect {
  bool applied = false;  ///< it acted on the world (false: crew request, drop-out, unknown id)
  int uav = -1;          ///< index of the UAV it acted on, or -1
  bool battery_fault = false;  ///< a charge drop or a drain factor
  bool uav_down = false;       ///< the UAV stopped for good (a failure, or it fell after a drop)
};

/// Applies the world side of `event`: a worker starts walking its path; a UAV's charge drops
/// (below -check::kTolerance in the air it falls: depleted, permanent failure), its drain factor
/// is multiplied (compounding; the battery management system measures it: `Beacon::drain_factor`
/// is the body's `drain_factor` at beacon time), it fails for good, or its next task command
/// fails (armed on `controller`; `task_places`: the places of the task the event names, empty:
/// any task command). `controller`: the one of the UAV the event names (may be nullptr when
/// the caller does not fly that UAV: the event is then not applied). Crew requests and comm
/// drop-outs are not world events: nothing happens (the caller handles them).
WorldEventEffect apply_world_event(WorldState& world, SimulatedController* controller,
                                   const Event& event,
                                   const std::vector<model::Vec3>& task_places = {});

}  // namespace linecrew::sim
