// Depth-first branch and bound: node expansion, limits, the transposition table, leaves.
#include <algorithm>
#include <bit>
#include <cmath>

#include "linecrew/check/objective.hpp"
#include "linecrew/check/validator.hpp"
#include "search.hpp"

namespace linecrew::planner::exact {

void Search::apply(const Child& c, const Level& level, std::vector<Cursor>& saved) {
  saved.clear();
  decided_ |= std::uint64_t{1} << c.task;
  if (c.left_out) {
    left_out_.push_back(c.task);
  } else {
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      const auto& [u, cur] = level.cursors[c.cursor_first + i];
      saved.push_back(cursors_[static_cast<std::size_t>(u)]);
      cursors_[static_cast<std::size_t>(u)] = cur;
    }
  }
  cost_ += c.cost;
  end_ = std::max(end_, c.end);
}

void Search::undo(const Child& c, const Level& level, const std::vector<Cursor>& saved) {
  decided_ &= ~(std::uint64_t{1} << c.task);
  if (c.left_out) {
    left_out_.pop_back();
  } else {
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      cursors_[static_cast<std::size_t>(level.cursors[c.cursor_first + i].first)] = saved[i];
    }
  }
  cost_ -= c.cost;
}

double Search::elapsed() const {
  return deadline_.elapsed();
}

bool Search::work_limit_hit() {
  if (exact_.block_limit > 0 && stats_.blocks_simulated >= exact_.block_limit) abort_ = true;
  if (deadline_.passed()) abort_ = stopped_for_time_ = true;
  return abort_;
}

bool Search::out_of_limits() {
  if (options_.node_limit > 0 && nodes_ >= options_.node_limit) return true;
  return work_limit_hit();
}

double Search::cut_threshold() const {
  if (!std::isfinite(best_)) return kInf;
  const double scale = std::max(1.0, std::abs(best_));
  return best_ - std::max(1e-9 * scale, options_.gap * std::abs(best_));
}

std::pair<std::uint64_t, std::uint64_t> Search::state_key() const {
  // Two independent 64-bit hashes of the exact state: the first indexes the table, the second
  // confirms the match (a false match needs both to collide).
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  std::uint64_t g = 0x13198a2e03707344ULL;
  auto put = [&](std::uint64_t v) {
    h = mix(h, v);
    g = mix(g ^ 0x5bd1e995ULL, v);
  };
  put(decided_);
  put(static_cast<std::uint64_t>(static_cast<std::int64_t>(last_task_)));
  put(last_mask_);
  for (const auto& c : cursors_) {
    put(std::bit_cast<std::uint64_t>(c.pos.x()));
    put(std::bit_cast<std::uint64_t>(c.pos.y()));
    put(std::bit_cast<std::uint64_t>(c.pos.z()));
    put(std::bit_cast<std::uint64_t>(c.time));
    put(std::bit_cast<std::uint64_t>(c.charge));
    put(static_cast<std::uint64_t>(static_cast<std::int64_t>(c.tool)) << 8 |
        static_cast<std::uint64_t>(c.landed | c.used << 1 | c.emergency << 2));
  }
  return {h, g};
}

void Search::report_progress() {
  if (!options_.progress) return;
  Progress p;
  p.incumbent = best_;
  // What is proven for the model: the root bound (the open nodes bound the space only).
  p.lower_bound = std::min(best_, model_bound_);
  p.nodes = nodes_;
  p.elapsed_seconds = elapsed();
  options_.progress(p);
}

model::Plan Search::rebuild_plan(std::size_t depth) {
  // Replay the blocks on the path (deterministic: same cursors, same floating-point operations
  // as when the children were generated).
  const std::vector<Cursor> keep = cursors_;
  cursors_ = initial_cursors_;
  for (auto& list : steps_) list.clear();
  SimResult replay;
  for (std::size_t d = 0; d < depth; ++d) {
    const Level& level = levels_[d];
    const Child& c = level.children[level.index];
    if (c.left_out) continue;
    ++generation_;  // replayed cursors differ from the node's: no cached prefixes
    const BlockSpec block{c.task, level.picks.data() + c.pick_first, static_cast<int>(c.pick_count),
                          c.team_size};
    simulate(block, level, replay, true);
    for (std::uint32_t i = 0; i < c.cursor_count; ++i) {
      const auto& [u, cur] = level.cursors[c.cursor_first + i];
      cursors_[static_cast<std::size_t>(u)] = cur;
    }
  }
  cursors_ = keep;
  ++generation_;
  add_forced_recharges();
  model::Plan plan;
  plan.version = options_.plan_version;
  plan.start_time = t0_;
  for (std::size_t u = 0; u < uavs_.size(); ++u) {
    if (!steps_[u].empty()) plan.uavs.push_back({uavs_[u].uav->id, steps_[u]});
  }
  std::vector<int> out = left_out_;
  std::sort(out.begin(), out.end());
  for (int t : out) {
    const TaskInfo& info = tasks_[static_cast<std::size_t>(t)];
    model::Unassignable entry{info.task->id, info.reason, info.detail};
    if (!info.forced_out) {
      entry.detail =
          "exact: no plan of the searched space places it more cheaply than the unassigned "
          "penalty";
    }
    plan.unassignable.push_back(std::move(entry));
  }
  return plan;
}

void Search::leaf(std::size_t depth) {
  ++stats_.leaves;
  const double mine = cost_ + weights_.makespan * (end_ - t0_);
  const double tol = 1e-9 * std::max(1.0, std::abs(best_));
  // The own cost never exceeds evaluate() (checked below whenever a leaf is evaluated), so a
  // leaf whose own cost does not beat the incumbent cannot either.
  if (!exact_.evaluate_every_leaf && mine >= best_ - tol) return;
  model::Plan plan = rebuild_plan(depth);
  ++stats_.leaves_evaluated;
  const double value = check::evaluate(problem_, plan, weights_, battery_).total;
  if (mine > value + check::kTolerance * std::max(1.0, std::abs(value))) ++stats_.bound_violations;
  if (value >= best_ - tol) return;
  if (!check::validate(problem_, plan, battery_).empty()) {
    ++stats_.invalid_leaves;
    return;
  }
  best_ = value;
  best_plan_ = std::move(plan);
  have_plan_ = true;
  best_full_ = static_cast<int>(left_out_.size()) == forced_out_;
}

void Search::expand(std::size_t depth, Level& level) {
  level.clear();
  ++generation_;  // the prefix cache is valid for this node's cursors only
  for (std::size_t t = 0; t < tasks_.size() && !abort_; ++t) {
    if (decided_ & (std::uint64_t{1} << t)) continue;
    const auto chain_begin = static_cast<std::uint32_t>(level.chains.size());
    enumerate_chains(static_cast<int>(t), level);
    enumerate_blocks(static_cast<int>(t), chain_begin,
                     static_cast<std::uint32_t>(level.chains.size()), level);
    // Partial-order reduction: blocks on disjoint UAVs commute; keep only ascending task order
    // (a left-out block shares no UAV).
    if (last_task_ > static_cast<int>(t)) continue;
    Child out;
    out.task = static_cast<int>(t);
    out.left_out = true;
    out.cost = weights_.unassigned * tasks_[t].task->priority;
    level.children.push_back(out);
  }
  const double end_at_node = end_;
  std::size_t i = 0;
  for (auto& c : level.children) {
    if ((++i & 255) == 0 && work_limit_hit()) break;
    apply(c, level, level.saved);
    c.bound = bound();
    undo(c, level, level.saved);
    end_ = end_at_node;
  }
  std::stable_sort(level.children.begin(), level.children.end(),
                   [](const Child& a, const Child& b) { return a.bound < b.bound; });
  active_ = depth + 1;
}

bool Search::table_dominated() {
  if (!exact_.transposition_table) return false;
  const auto [key, check] = state_key();
  const double ms = end_;
  auto it = table_.find(key);
  if (it == table_.end()) {
    if (table_.size() < kTableLimit) table_.emplace(key, Entry{check, cost_, ms});
  } else if (it->second.check != check) {
    it->second = {check, cost_, ms};  // a different state with the same index: replace
  } else if (it->second.cost <= cost_ + 1e-12 && it->second.ms <= ms + 1e-12) {
    ++stats_.pruned_table;
    return true;
  } else if (cost_ <= it->second.cost && ms <= it->second.ms) {
    it->second.cost = cost_;
    it->second.ms = ms;
  }
  return false;
}

void Search::dfs(std::size_t depth) {
  ++nodes_;
  if (out_of_limits()) {
    abort_ = true;
    return;
  }
  if (options_.progress) {
    const double now = options_.clock ? elapsed() : static_cast<double>(nodes_);
    const double every = options_.clock ? 0.25 : 20000.0;
    if (now - last_report_ >= every) {
      last_report_ = now;
      report_progress();
    }
  }
  if (std::popcount(decided_) == static_cast<int>(tasks_.size())) {
    leaf(depth);
    return;
  }
  Level& level = levels_[depth];
  expand(depth, level);
  if (abort_) {
    level.index = level.children.size();
    active_ = depth;
    return;
  }
  const double end_at_node = end_;
  const int last_task_before = last_task_;
  const std::uint32_t last_mask_before = last_mask_;
  const std::size_t n = level.children.size();
  for (std::size_t i = 0; i < n && !abort_; ++i) {
    level.index = i;
    const Child& c = level.children[i];
    if (c.bound >= cut_threshold()) {
      stats_.pruned_bound += n - i;
      if (c.bound < best_ - 1e-9 * std::max(1.0, std::abs(best_)))
        gap_bound_ = std::min(gap_bound_, c.bound);
      if (left_out_.size() == static_cast<std::size_t>(forced_out_)) cover_pruned_ = true;
      break;
    }
    apply(c, level, level.saved);
    last_task_ = c.task;
    last_mask_ = c.mask;
    if (!table_dominated()) {
      dfs(depth + 1);
      active_ = depth + 1;
    }
    undo(c, level, level.saved);
    end_ = end_at_node;
    last_task_ = last_task_before;
    last_mask_ = last_mask_before;
    if (abort_) open_bound_ = std::min(open_bound_, c.bound);
  }
  level.index = n;
  active_ = depth;
}

}  // namespace linecrew::planner::exact
