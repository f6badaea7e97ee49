// Relay chains inside a crew block (split relay): when a member's charge ends its piece before
// the work does, the capable UAV that can be on station by the cut and work longest takes over
// exactly at the cut (offset and start continue, so start − offset is the block's origin for
// every piece) and the relieved member flies to recharge (the paper's Fig. 3). Cuts are taken in
// time order across slots.
#include <algorithm>
#include <cmath>

#include "engine.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

bool Engine::run_relays(BlockBuild& b) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  for (int guard = 0; guard < 64 * b.slots; ++guard) {
    int k = -1;
    for (int j = 0; j < b.slots; ++j) {
      if (b.reached[static_cast<std::size_t>(j)] >= task.duration - kEps) continue;
      if (k < 0 || b.cut[static_cast<std::size_t>(j)] < b.cut[static_cast<std::size_t>(k)]) k = j;
    }
    if (k < 0) break;
    const double at = b.cut[static_cast<std::size_t>(k)];
    const double offset = b.reached[static_cast<std::size_t>(k)];
    const int leaving = b.member[static_cast<std::size_t>(k)];
    Approach app;
    const int relief = best_relief(b, k, at, offset, leaving, app);
    if (relief < 0) {
      for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
        if (static_cast<int>(ui) == leaving || !capable(uavs_[ui], info)) continue;
        const double a = earliest_arrival(uavs_[ui], info, k, true, nullptr);
        if (std::isfinite(a) && a > at) b.lateness = std::min(b.lateness, a - at);
      }
      return false;
    }
    send_to_recharge(b, leaving, k);
    // The relief's approach does not depend on the leaving UAV's recharge.
    if (!place_piece(b, relief, k, at, offset, &app)) return false;
    b.member[static_cast<std::size_t>(k)] = relief;
  }
  return true;
}

int Engine::best_relief(const BlockBuild& b, int k, double at, double offset, int leaving,
                        Approach& best_app) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(b.task)];
  const auto& task = *info.task;
  const double rem = task.duration - offset;
  int best = -1;
  double best_work = 0.0;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) {
    if (static_cast<int>(ui) == leaving || !capable(uavs_[ui], info)) continue;
    ++nodes;
    Approach app = best_approach(uavs_[ui], b.task, k, at, offset);
    if (app.items.empty()) continue;
    const double w = std::min(rem, piece_capacity(uavs_[ui], info, k, app.charge_start));
    if (!(w > kEps) || (w < task.min_fragment && w < rem)) continue;
    if (w > best_work + 1e-9 ||
        (std::abs(w - best_work) <= 1e-9 && best >= 0 && app.distance < best_app.distance)) {
      best = static_cast<int>(ui);
      best_work = w;
      best_app = std::move(app);
    }
  }
  return best;
}

void Engine::send_to_recharge(BlockBuild& b, int leaving, int k) {
  const auto& task = *tasks_[static_cast<std::size_t>(b.task)].task;
  UavSched& old = uavs_[static_cast<std::size_t>(leaving)];
  int station = -1;
  nearest_station_dist(task.slot_position(k), &station);
  if (station < 0) return;
  Item rc;
  rc.kind = StepKind::recharge;
  rc.station = station;
  Cursor c = cursor_before(old, old.items.size());
  if (advance(old, c, rc)) {
    old.items.push_back(rc);
    b.extra_dist +=
        model::distance(task.slot_position(k), stations_[static_cast<std::size_t>(station)]);
  }
}

}  // namespace linecrew::planner::greedy
