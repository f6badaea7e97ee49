// One simulated UAV on an injected clock (see simulated_uav.hpp).
#include "linecrew/dds/simulated_uav.hpp"

#include <algorithm>
#include <stdexcept>

#include "linecrew/io/json_reader.hpp"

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

// As the simulator applies its world events (Simulator::Impl::apply_event).
void SimulatedUav::apply(const WorldFault& fault) {
  sim::UavBody& b = world_.uavs[index_];
  std::visit(
      [&](const auto& f) {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, sim::BatteryDrop>) {
          b.charge -= f.amount;
          b.fault_energy += f.amount;
          b.min_charge = std::min(b.min_charge, b.charge);
          if (b.charge <= 0.0 && !b.landed && b.alive) {
            b.depleted = true;
            controller_.fail_permanently();
          }
        } else if constexpr (std::is_same_v<T, sim::DrainFactor>) {
          b.drain_factor *= f.factor;
        } else if constexpr (std::is_same_v<T, sim::UavFailure>) {
          controller_.fail_permanently();
        } else if constexpr (std::is_same_v<T, TaskCommandFailure>) {
          controller_.arm_failure(f.places, f.reason);
        } else if constexpr (std::is_same_v<T, sim::WorkerMove>) {
          const int wi = world_.worker_index(f.worker);
          if (wi < 0) return;
          sim::WorkerBody& w = world_.workers[static_cast<std::size_t>(wi)];
          w.path = f.path;
          w.next = 0;
          w.speed = f.speed;
        }
      },
      fault);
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
