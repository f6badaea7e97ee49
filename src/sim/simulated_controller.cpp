// Simulated low-level controller: kinematics and battery drain of one UAV per world step.
#include "linecrew/sim/simulated_controller.hpp"

#include <algorithm>
#include <utility>

#include "linecrew/check/timeline.hpp"

namespace linecrew::sim {
namespace {
using agent::CommandKind;
using agent::CommandStatus;

bool is_task_command(CommandKind kind) {
  return kind == CommandKind::take_image || kind == CommandKind::monitor ||
         kind == CommandKind::hand_over_tool;
}
}  // namespace

SimulatedController::SimulatedController(WorldState& world, std::size_t uav,
                                         double arrival_tolerance)
    : world_(&world), index_(uav), tolerance_(arrival_tolerance) {}

void SimulatedController::start(const agent::Command& command) {
  UavBody& body = world_->uavs[index_];
  command_ = command;
  status_ = body.alive ? CommandStatus::running : CommandStatus::failed;
  failure_reason_ = body.alive ? std::string() : std::string("uav failed");
  elapsed_ = 0.0;
  worker_ = command.worker.empty() ? -1 : world_->worker_index(command.worker);
  if (command.kind == CommandKind::monitor && worker_ >= 0) {
    monitor_offset_ = command.target - world_->workers[static_cast<std::size_t>(worker_)].position;
  }
  if (command.kind == CommandKind::land_and_charge) {
    charge_start_ = body.charge;
    charge_total_ = world_->battery->recharge_duration(*body.spec, body.charge);
    at_station_ = at_station(body.position);
  }
  if (status_ == CommandStatus::running && armed_ > 0 && is_task_command(command.kind)) {
    bool match = armed_places_.empty();
    for (const auto& place : armed_places_) match = match || (place - command.target).norm() <= 0.5;
    if (match) {
      --armed_;
      finish(false, armed_reason_);
    }
  }
}

agent::CommandState SimulatedController::poll() {
  agent::CommandState state;
  state.status = status_;
  if (status_ == CommandStatus::failed) state.failure_reason = failure_reason_;
  return state;
}

void SimulatedController::cancel() {
  if (status_ == CommandStatus::running) status_ = CommandStatus::idle;
  command_ = agent::Command{};
}

agent::Sensors SimulatedController::sensors() const {
  agent::Sensors sensors;
  read_sensors(sensors);
  return sensors;
}

void SimulatedController::read_sensors(agent::Sensors& out) const {
  const UavBody& body = world_->uavs[index_];
  out.position = body.position;
  out.charge = body.charge;
  out.has_tool = body.has_tool;
  out.tool = body.tool;  // reuses out's storage
  out.landed = body.landed;
}

void SimulatedController::arm_failure(std::vector<model::Vec3> places, std::string reason) {
  ++armed_;
  armed_places_ = std::move(places);
  armed_reason_ = std::move(reason);
}

void SimulatedController::fail_permanently() {
  UavBody& body = world_->uavs[index_];
  body.alive = false;
  body.landed = true;
  if (status_ == CommandStatus::running) finish(false, "uav failed");
}

bool SimulatedController::at_station(const model::Vec3& at) const {
  for (const auto& station : world_->scenario->world.stations)
    if (model::distance(at, station.position) <= kStationRadius) return true;
  return false;
}

void SimulatedController::carry(double rest) {
  // At most one step: a command that ends at once (already there) does not pile steps up.
  carry_ = std::clamp(rest, 0.0, step_);
}

void SimulatedController::finish(bool ok, std::string reason) {
  status_ = ok ? CommandStatus::succeeded : CommandStatus::failed;
  failure_reason_ = std::move(reason);
}

void SimulatedController::drain(double energy) {
  UavBody& body = world_->uavs[index_];
  energy *= body.drain_factor;
  body.charge -= energy;
  body.energy_used += energy;
  // Rounding of a flight planned to exactly 0 is not a fall (one tolerance: check::kTolerance).
  if (body.charge < 0.0 && body.charge >= -check::kTolerance) body.charge = 0.0;
  if (body.charge < body.min_charge) body.min_charge = body.charge;
  if (body.charge < -check::kTolerance && !body.landed && body.alive) {
    // Out of energy in the air: the UAV goes down and is gone for the mission.
    body.depleted = true;
    fail_permanently();
  }
}

double SimulatedController::move_toward(const model::Vec3& target, double dt) {
  UavBody& body = world_->uavs[index_];
  const model::Vec3 to = target - body.position;
  const double gap = to.norm();
  if (gap <= tolerance_) return 0.0;
  const double reach = body.spec->speed * dt;
  if (gap <= reach) {
    body.position = target;
    body.distance += gap;
    return gap / body.spec->speed;
  }
  body.position += to * (reach / gap);
  body.distance += reach;
  return dt;
}

void SimulatedController::advance(double dt) {
  UavBody& body = world_->uavs[index_];
  if (!body.alive) return;
  step_ = dt;
  const model::Uav& spec = *body.spec;
  const battery::BatteryModel& battery = *world_->battery;
  if (status_ != CommandStatus::running) {
    // No command: hover where it is (or stay landed), which is what a real autopilot does; the
    // rest of the step in which the last command ended too.
    dt += std::exchange(carry_, 0.0);
    if (!body.landed) {
      body.hover_wait += dt;
      drain(battery.hover_energy(spec, dt));
    } else {
      body.landed_wait += dt;
    }
    return;
  }
  // The next command started right away: it runs from where the last one ended within its
  // step, so the plan's timeline does not slip by a step at every command.
  const double carried = std::exchange(carry_, 0.0);
  if (elapsed_ == 0.0) started_carry_ = carried;  // the command's first step
  dt += carried;
  elapsed_ += dt;
  switch (command_.kind) {
    case CommandKind::go_to: {
      if (body.landed) body.landed = false;  // take off
      const double moving = move_toward(command_.target, dt);
      if ((command_.target - body.position).norm() <= tolerance_) {
        drain(battery.travel_energy(spec, moving));
        finish(true);
        carry(dt - moving);
      } else {
        drain(battery.travel_energy(spec, moving) + battery.hover_energy(spec, dt - moving));
      }
      break;
    }
    case CommandKind::take_image: {
      // The duration is the step's work: it ends at its exact time within the step.
      const double used = std::min(dt, std::max(0.0, command_.duration - (elapsed_ - dt)));
      drain(battery.work_energy(spec, used));
      if (elapsed_ >= command_.duration - 1e-9) {
        world_->images.push_back({index_, command_.target});
        finish(true);
        carry(dt - used);
      }
      break;
    }
    case CommandKind::monitor: {
      // With a duration the work ends at its exact time within the step, as an image does (a
      // monitor ended on the next tick would work up to a tick longer than planned); without
      // one it runs until cancelled.
      const bool timed = command_.duration > 0.0;
      const double used =
          timed ? std::min(dt, std::max(0.0, command_.duration - (elapsed_ - dt))) : dt;
      double moving = 0.0;
      if (worker_ >= 0) {
        // Keep the viewpoint's offset from the worker as they walk.
        const model::Vec3 target =
            world_->workers[static_cast<std::size_t>(worker_)].position + monitor_offset_;
        moving = move_toward(target, used);
      }
      drain(battery.travel_energy(spec, moving) + battery.work_energy(spec, used - moving));
      if (timed && elapsed_ >= command_.duration - 1e-9) {
        finish(true);
        carry(dt - used);
      }
      break;
    }
    case CommandKind::hand_over_tool: {
      double moving = 0.0;
      if (worker_ >= 0) {
        // Reach the worker where they are now (they may have walked since the plan).
        const model::Vec3& at = world_->workers[static_cast<std::size_t>(worker_)].position;
        if ((at - body.position).norm() > 1.0) {
          moving = move_toward(at, dt);
          elapsed_ -= moving;  // hand-over time counts only at the worker
        }
      }
      const double work = dt - moving;
      const double used = std::min(work, std::max(0.0, command_.duration - (elapsed_ - work)));
      drain(battery.travel_energy(spec, moving) + battery.work_energy(spec, used));
      if (elapsed_ >= command_.duration - 1e-9) {
        carry(work - used);
        if (!body.has_tool || body.tool != command_.tool) {
          finish(false, "tool not carried");
        } else {
          body.has_tool = false;
          body.tool.clear();
          finish(true);
        }
      }
      break;
    }
    case CommandKind::pick_tool:
    case CommandKind::drop_tool: {
      // Tool handling hovers at the depot, and ends at its exact time within the step.
      const double used = std::min(dt, std::max(0.0, command_.duration - (elapsed_ - dt)));
      drain(battery.hover_energy(spec, used));
      if (elapsed_ >= command_.duration - 1e-9) {
        carry(dt - used);
        if (command_.kind == CommandKind::pick_tool) {
          body.has_tool = true;
          body.tool = command_.tool;
        } else {
          body.has_tool = false;
          body.tool.clear();
        }
        finish(true);
      }
      break;
    }
    case CommandKind::land_and_charge: {
      body.landed = true;
      if (!at_station_) {
        // Landed away from every station: there is nothing to charge from; it never succeeds.
        body.landed_wait += dt;
        break;
      }
      const double fixed = spec.battery.recharge_fixed_time;
      const double charging = charge_total_ - fixed;
      if (elapsed_ >= charge_total_ - 1e-9) {
        body.charge = spec.battery.capacity;
        finish(true);
      } else if (elapsed_ > fixed && charging > 0.0) {
        const double share = (elapsed_ - fixed) / charging;
        body.charge = charge_start_ + (spec.battery.capacity - charge_start_) * share;
      }
      break;
    }
    case CommandKind::land: {
      body.landed = true;  // where it is: no charging
      body.landed_wait += dt;
      finish(true);
      break;
    }
    case CommandKind::hold: {
      if (!command_.station.empty()) body.landed = true;
      // With a duration it ends that long after it was started, within the step: the part of
      // the step carried over from the last command (before the start) is held too.
      const double until = command_.duration + started_carry_;
      const bool timed = command_.duration > 0.0;
      const double used = timed ? std::min(dt, std::max(0.0, until - (elapsed_ - dt))) : dt;
      if (body.landed) {
        body.landed_wait += used;
      } else {
        body.hover_wait += used;
        drain(battery.hover_energy(spec, used));
      }
      if (timed && elapsed_ >= until - 1e-9) {
        finish(true);
        carry(dt - used);
      }
      break;
    }
  }
}

}  // namespace linecrew::sim
