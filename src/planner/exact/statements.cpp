// What the exact planner says: the first incumbent, the returned plan, its status and bound.
// A status and a bound are statements about the model, not only about the searched space.
#include <algorithm>
#include <cmath>
#include <string>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "linecrew/util/format.hpp"
#include "search.hpp"

namespace linecrew::planner::exact {
void Search::decide_forced(bool proven) {
  // Tasks left out before the search: first those no plan of the model can hold, then (after
  // the model's root bound is taken) those no plan of the searched space can hold.
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const TaskInfo& info = tasks_[t];
    if (!info.forced_out || info.proven != proven) continue;
    decided_ |= std::uint64_t{1} << t;
    left_out_.push_back(static_cast<int>(t));
    cost_ += weights_.unassigned * info.task->priority;
    ++forced_out_;
    if (proven) ++proven_out_;
  }
  std::sort(left_out_.begin(), left_out_.end());
}

void Search::adopt_incumbent_proofs() {
  if (!exact_.incumbent || !exact_.trust_incumbent_proofs) return;
  using R = model::UnassignableReason;
  for (const auto& u : exact_.incumbent->unassignable) {
    if (u.reason != R::out_of_range && u.reason != R::no_capable_uav &&
        u.reason != R::tool_missing && u.reason != R::crew_unavailable)
      continue;
    for (auto& info : tasks_) {
      if (info.task->id != u.task || (info.forced_out && info.proven)) continue;
      info.forced_out = true;
      info.proven = true;
      info.reason = u.reason;
      info.detail = u.detail;
    }
  }
}

void Search::take_incumbent() {
  if (!exact_.incumbent) return;
  const model::Plan& given = *exact_.incumbent;
  if (!check::validate(problem_, given, battery_).empty()) return;
  best_ = check::evaluate(problem_, given, weights_, battery_).total;
  best_plan_ = given;
  best_plan_.version = options_.plan_version;
  have_plan_ = true;
  stats_.incumbent_used = true;
  int forced_listed = 0;
  int forced = 0;
  for (const auto& info : tasks_) {
    if (!info.forced_out) continue;
    ++forced;
    for (const auto& u : given.unassignable) forced_listed += u.task == info.task->id ? 1 : 0;
  }
  best_full_ =
      static_cast<int>(given.unassignable.size()) == forced_listed && forced_listed <= forced;
}

void Search::fallback_plan() {
  // Only when a limit stopped the search before its first leaf: leave every task out.
  model::Plan plan;
  plan.version = options_.plan_version;
  plan.start_time = t0_;
  for (auto& list : steps_) list.clear();
  add_forced_recharges();
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!steps_[u].empty()) plan.uavs.push_back({uavs_[u].uav->id, steps_[u]});
  }
  // Tasks the search did not reach are the limit's, named as the greedy names them: time_limit
  // when the time limit stopped it, other (with the limit named) for a node or block limit.
  const auto stopped =
      stopped_for_time_ ? model::UnassignableReason::time_limit : model::UnassignableReason::other;
  const std::string why =
      stopped_for_time_ ? "exact: stopped by the time limit of " +
                              util::format_significant(deadline_.limit()) + " s before placing it"
                        : "exact: stopped by the node or block limit before placing it";
  for (const auto& info : tasks_) {
    plan.unassignable.push_back({info.task->id, info.forced_out ? info.reason : stopped,
                                 info.forced_out ? info.detail : why});
  }
  best_ = check::evaluate(problem_, plan, weights_, battery_).total;
  best_plan_ = std::move(plan);
  best_full_ = forced_out_ == static_cast<int>(tasks_.size());
  have_plan_ = true;
}

PlanStatus Search::status(double lower_bound) const {
  const double tol = 1e-9 * std::max(1.0, std::abs(best_));
  // Meeting a bound of the model proves optimality, even when a limit stopped the search.
  if (proven_out_ == 0 && best_ <= lower_bound + tol) return PlanStatus::optimal;
  if (abort_) return best_full_ ? PlanStatus::feasible_time_limit : PlanStatus::no_solution_in_time;
  if (proven_out_ > 0) return PlanStatus::infeasible;  // some task no plan of the model holds
  const double space_bound = std::min({best_, gap_bound_, open_bound_});
  if (space_bound < best_ - tol) return PlanStatus::feasible_time_limit;  // stopped by the gap
  return PlanStatus::optimal_in_space;
}

PlanResult Search::result() {
  PlanResult result;
  result.plan = std::move(best_plan_);
  auto& s = result.stats;
  s.objective = best_;
  s.nodes = nodes_;
  s.elapsed_seconds = elapsed();
  stats_.limit_hit = stats_.limit_hit || abort_;
  stats_.model_bound = model_bound_;
  stats_.space_bound =
      abort_ ? std::min({best_, gap_bound_, open_bound_}) : std::min(best_, gap_bound_);
  s.lower_bound = std::min(best_, model_bound_);
  s.status = status(s.lower_bound);
  report_progress();
  return result;
}

PlanResult Search::run() {
  setup();
  end_ = t0_;
  levels_.resize(tasks_.size() + 1);
  prefix_.assign(uavs_.size() * (stations_.size() + 1) * (tools_.size() + 1), Prefix{});
  adopt_incumbent_proofs();
  decide_forced(true);
  take_incumbent();
  model_bound_ = bound();  // tasks outside the space still undecided: a bound of the model
  decide_forced(false);
  stats_.root_bound = bound();
  if (!out_of_limits()) dfs(0);
  if (!have_plan_) fallback_plan();
  return result();
}

}  // namespace linecrew::planner::exact
