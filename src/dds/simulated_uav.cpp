// One simulated UAV on an injected clock (see simulated_uav.hpp).
#include "linecrew/dds/simulated_uav.hpp"

#include <algorithm>
#include <stdexcept>
#include <variant>

#include "linecrew/io/json_reader.hpp"
#include "linecrew/sim/world_event.hpp"

namespace linecrew::dds {
namespace {
std::size_t index_of(const model::Scenario& scenario, const std::string& uav) {
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i)
    if (scenario.uavs[i].id == uav) return i;
  throw std::invalid_argument("dds: the scenario has no UAV \"" + uav + "\"");
}
}  // namespace

SimulatedUav::SimulatedUav(const model::Scenario& scenario, const std::string& uav,
                           const battery::BatteryModel& battery, double arrival_tolerance,
                           double max_step)
    : world_(sim::WorldState::from_scenario(scenario, battery)),
      index_(index_of(scenario, uav)),
      controller_(world_, index_, arrival_tolerance),
      max_step_(max_step) {
  if (!(max_step > 0.0)) throw std::invalid_argument("dds: world step must be > 0");
}

void SimulatedUav::advance_to(double now) {
  if (!started_) {
    started_ = true;
    time_ = now;
    return;
  }
  while (now - time_ > 1e-9) {
    const double dt = std::min(max_step_, now - time_);
    controller_.advance(dt);
    world_.advance_workers(dt);
    time_ += dt;
  }
}

// The simulator's world side of the same event (sim::apply_world_event). This node flies its
// own UAV only: a fault reaching it is addressed to it, whatever UAV it names.
void SimulatedUav::apply(const WorldFault& fault) {
  const std::string& self = body().spec->id;
  sim::Event event;
  std::vector<model::Vec3> task_places;
  std::visit(
      [&](const auto& f) {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, TaskCommandFailure>) {
          event.body = sim::TaskFailure{self, {}, f.reason};
          task_places = f.places;
        } else if constexpr (std::is_same_v<T, sim::WorkerMove>) {
          event.body = f;
        } else {
          T addressed = f;
          addressed.uav = self;
          event.body = std::move(addressed);
        }
      },
      fault);
  sim::apply_world_event(world_, &controller_, event, task_places);
}

nlohmann::json SimulatedUav::state_json() const {
  const sim::UavBody& b = body();
  return {{"position", {b.position.x(), b.position.y(), b.position.z()}},
          {"charge", b.charge},
          {"landed", b.landed},
          {"tool", b.has_tool ? nlohmann::json(b.tool) : nlohmann::json()},
          {"alive", b.alive},
          {"depleted", b.depleted},
          {"drain_factor", b.drain_factor},
          {"fault_energy", b.fault_energy},
          {"energy_used", b.energy_used},
          {"distance", b.distance},
          {"min_charge", b.min_charge},
          {"hover_wait", b.hover_wait},
          {"landed_wait", b.landed_wait}};
}

void SimulatedUav::restore_state(const nlohmann::json& state) {
  const io::JsonCursor c(state);
  c.expect_object();
  sim::UavBody b = body();
  b.position = c.at("position").as_vec3();
  b.charge = c.at("charge").as_number();
  b.landed = c.at("landed").as_bool();
  const io::JsonCursor tool = c.at("tool");
  b.has_tool = !tool.value().is_null();
  b.tool = b.has_tool ? tool.as_id() : std::string();
  b.alive = c.at("alive").as_bool();
  b.depleted = c.at("depleted").as_bool();
  b.drain_factor = c.at("drain_factor").positive();
  b.fault_energy = c.at("fault_energy").non_negative();
  b.energy_used = c.at("energy_used").non_negative();
  b.distance = c.at("distance").non_negative();
  b.min_charge = c.at("min_charge").as_number();
  b.hover_wait = c.at("hover_wait").non_negative();
  b.landed_wait = c.at("landed_wait").non_negative();
  c.finish();
  world_.uavs[index_] = std::move(b);
  if (!body().alive) controller_.fail_permanently();
}

}  // namespace linecrew::dds
