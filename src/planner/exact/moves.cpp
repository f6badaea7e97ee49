// One UAV's movements inside a block: flights (check::leg_to, the timeline's rule), recharges,
// tool steps, the steps before a member's first piece, and a piece of work.
#include <algorithm>

#include "search.hpp"

namespace linecrew::planner::exact {

double Search::tt(int u, const Vec3& a, const Vec3& b) const {
  const double speed = uavs_[u].uav->speed;
  return speed > 0.0 ? model::distance(a, b) / speed : 0.0;
}

double Search::home_energy(int u, const Vec3& at) const {
  return check::landing_energy(*uavs_[u].uav, problem_.scenario.world, at, battery_);
}

int Search::nearest_station(const Vec3& at) const {
  int best = -1;
  for (std::size_t s = 0; s < stations_.size(); ++s) {
    if (best < 0 ||
        model::distance(at, stations_[s]) < model::distance(at, stations_[best]) - 1e-12) {
      best = static_cast<int>(s);
    }
  }
  return best;
}

bool Search::go(int u, Cursor& c, const Vec3& place, double start, double floor, double& dist,
                double& charge_start, double& arrival) const {
  const check::Leg leg =
      check::leg_to(*uavs_[u].uav, c.pos, place, c.time, c.charge, c.landed, start, battery_);
  arrival = c.time + leg.travel_time;  // the earliest arrival: what constrains a block's origin
  charge_start = leg.charge_at_start;
  dist += leg.distance;
  return leg.charge_at_arrival >= floor - kEps && charge_start >= floor - kEps;
}

bool Search::recharge(int u, Cursor& c, int station, std::vector<model::Step>* out,
                      double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  const Vec3& place = stations_[static_cast<std::size_t>(station)];
  const double start = c.time + tt(u, c.pos, place);
  double charge = 0.0;
  double arrival = 0.0;
  // A stranded start may spend its reserve on the way to its first recharge, down to 0 by the
  // validator's own rule (check::at_least): go() accepts floor − kEps.
  const double floor = c.emergency ? kEps - check::kTolerance : uav.battery.reserve;
  if (!go(u, c, place, start, floor, dist, charge, arrival)) return false;
  const double end = start + battery_.recharge_duration(uav, charge);
  if (out) {
    model::Step step;
    step.kind = model::StepKind::recharge;
    step.station = station_ids_[static_cast<std::size_t>(station)];
    step.start = start;
    step.end = end;
    out->push_back(std::move(step));
  }
  c.pos = place;
  c.time = end;
  c.charge = uav.battery.capacity;
  c.landed = true;
  c.emergency = false;
  return true;
}

bool Search::tool_step(int u, Cursor& c, int tool, bool pick, std::vector<model::Step>* out,
                       double& dist) const {
  const model::Uav& uav = *uavs_[u].uav;
  if (!tool_depot_[tool]) return false;
  const Vec3 place = *tool_depot_[tool];
  const double start = c.time + tt(u, c.pos, place);
  double charge = 0.0;
  double arrival = 0.0;
  if (!go(u, c, place, start, uav.battery.reserve, dist, charge, arrival)) return false;
  const double end = start + problem_.scenario.tool_handling_time;
  const double end_charge = charge - battery_.hover_energy(uav, end - start);
  if (end_charge < uav.battery.reserve + home_energy(u, place) - kEps) return false;
  if (out) {
    model::Step step;
    step.kind = pick ? model::StepKind::pick_tool : model::StepKind::drop_tool;
    step.tool = tools_[static_cast<std::size_t>(tool)];
    step.start = start;
    step.end = end;
    out->push_back(std::move(step));
  }
  c.pos = place;
  c.time = end;
  c.charge = end_charge;
  c.landed = false;
  c.tool = pick ? tool : -1;
  return true;
}

bool Search::prefix(int u, Cursor& c, int station, int tool, std::vector<model::Step>* out,
                    double& dist, bool& any, bool cacheable) {
  // A first member's steps before the viewpoint do not depend on the origin: cached per node
  // (cursors_ are fixed while a node's children are generated).
  Prefix* cached = nullptr;
  if (cacheable && !out) {
    cached = &prefix_[(static_cast<std::size_t>(u) * (stations_.size() + 1) +
                       static_cast<std::size_t>(station + 1)) *
                          (tools_.size() + 1) +
                      static_cast<std::size_t>(tool + 1)];
    if (cached->generation == generation_) {
      if (!cached->ok) return false;
      c = cached->cursor;
      dist += cached->dist;
      any = cached->steps;
      return true;
    }
  }
  double pre = 0.0;  // from zero, so a cached and a fresh prefix add the same value
  bool ok = true;
  any = false;
  if (station >= 0) {
    any = true;
    ok = recharge(u, c, station, out, pre);
  }
  if (ok && tool >= 0 && c.tool != tool) {
    any = true;
    if (c.tool >= 0) ok = tool_step(u, c, c.tool, false, out, pre);
    if (ok) ok = tool_step(u, c, tool, true, out, pre);
  }
  if (cached) *cached = {generation_, ok, any, c, pre};
  if (ok) dist += pre;
  return ok;
}

void Search::work_piece(int u, Cursor& c, const TaskInfo& info, int t, int slot, double offset,
                        double length, double start, double end_charge, SimResult& out,
                        std::vector<model::Step>* steps) const {
  const model::Task& task = *info.task;
  if (steps) {
    model::Step step;
    step.kind = model::StepKind::execute;
    step.task = task.id;
    step.slot = slot;
    step.offset = offset;
    step.length = length;
    step.start = start;
    step.end = start + length;
    steps->push_back(std::move(step));
  }
  if (task.duration > 0.0) {
    out.type_cost += type_cost_[static_cast<std::size_t>(u)][static_cast<std::size_t>(t)] *
                     std::min(1.0, length / task.duration);
  }
  out.end = std::max(out.end, start + length);
  c.pos = info.slots[static_cast<std::size_t>(slot)];
  c.time = start + length;
  c.charge = end_charge;
  c.landed = false;
  c.used = true;
  if (task.kind == model::TaskKind::deliver && info.tool >= 0 && c.tool == info.tool &&
      check::completes_task(task, offset, length, info.done)) {
    c.tool = -1;
  }
}

int Search::local_slot(SimResult& out, std::array<int, 32>& local_of, int u) const {
  auto& local = local_of[static_cast<std::size_t>(u)];
  if (local < 0) {
    local = out.count;
    out.uav[static_cast<std::size_t>(out.count)] = u;
    out.cursor[static_cast<std::size_t>(out.count)] = cursors_[static_cast<std::size_t>(u)];
    out.first_state[static_cast<std::size_t>(out.count)] = 0;
    ++out.count;
  }
  return local;
}

void Search::add_forced_recharges() {
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!uavs_[u].usable || !steps_[u].empty() || !initial_cursors_[u].emergency) continue;
    Cursor c = initial_cursors_[u];
    const int station = nearest_station(c.pos);
    double dist = 0.0;
    // The recharge fails only for a doomed UAV (no station reachable at all).
    if (station >= 0) recharge(static_cast<int>(u), c, station, &steps_[u], dist);
  }
}

}  // namespace linecrew::planner::exact
