// Fragment tasks (crew 1, split fragment) that no UAV can do in one go: one UAV does them in
// pieces separated by recharges, appended after its schedule; the UAV whose chain costs least
// wins. Each piece after the first carries `fragment_overhead`.
#include <algorithm>

#include "engine.hpp"
#include "linecrew/check/objective.hpp"

namespace linecrew::planner::greedy {

using model::StepKind;

bool Engine::plan_fragmented(int t) {
  Candidate best;
  for (std::size_t ui = 0; ui < uavs_.size(); ++ui) pieces_on(t, static_cast<int>(ui), best);
  if (best.uav < 0) return false;
  commit(best);
  return true;
}

bool Engine::pieces_on(int t, int ui, Candidate& best) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
  const auto& task = *info.task;
  const UavSched& u = uavs_[static_cast<std::size_t>(ui)];
  if (!capable(u, info)) return false;
  ++nodes;
  Cursor c = cursor_before(u, u.items.size());
  std::vector<Item> ins;
  if (info.tool >= 0 && !tool_prefix(u, c.tool, info.tool, ins)) return false;
  bool ok = true;
  for (auto& x : ins) ok = ok && advance(u, c, x);
  double offset = info.done;
  double type_cost = 0.0;
  const int station = best_station(task.slot_position(0), task.slot_position(0));
  for (int piece = 0; ok && piece < 64; ++piece) {
    const double overhead = piece > 0 ? task.fragment_overhead : 0.0;
    Item ex;
    ex.kind = StepKind::execute;
    ex.task = t;
    ex.offset = offset;
    ex.length = 0.0;
    Cursor probe = c;
    Item trial = ex;
    if (!advance(u, probe, trial)) {
      ok = false;
      break;
    }
    const double rem = task.duration - offset;
    const double cap = piece_capacity(u, info, 0, trial.charge_end) - overhead;
    const double w = std::min(rem, cap);
    if (!(w > kEps) || (w < task.min_fragment && w < rem)) {
      ok = false;
      break;
    }
    ex.length = w + overhead;
    ex.last_piece = w >= rem - kEps;
    if (ex.last_piece) ex.length = rem + overhead;
    ok = advance(u, c, ex);
    type_cost += check::fragment_type_cost(problem_, *u.uav, task, ex.length);
    ins.push_back(ex);
    if (ex.last_piece) break;
    offset += w;
    Item rc;
    rc.kind = StepKind::recharge;
    rc.station = station;
    ok = ok && station >= 0 && advance(u, c, rc);
    ins.push_back(rc);
  }
  if (!ok || ins.empty() || !ins.back().last_piece) return false;
  const double old_dist = u.items.empty() ? 0.0 : u.items.back().dist_cum;
  const double cost = weights_.type_cost * type_cost + completion_cost(info, ins.back().end) +
                      weights_.travel_distance * (c.dist - old_dist) +
                      weights_.makespan * (std::max(makespan_, c.max_exec_end) - makespan_);
  if (cost < best.cost - 1e-12) {
    best.cost = cost;
    best.uav = ui;
    best.pos = u.items.size();
    best.items = std::move(ins);
  }
  return true;
}

}  // namespace linecrew::planner::greedy
