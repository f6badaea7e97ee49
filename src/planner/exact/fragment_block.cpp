// Fragment blocks (BlockKind::fragment): one or more teams, each of one UAV per filled slot,
// work synchronised rounds (every member of a team starts and ends a round together, then all
// recharge at the station nearest their viewpoint); the teams work in parallel and their last
// rounds end together at the water level T, the least instant by which the teams' rounds hold
// the remaining work. Every piece but the first in offset order pays fragment_overhead.
#include <algorithm>
#include <cmath>

#include "search.hpp"

namespace linecrew::planner::exact {

namespace {
constexpr int kMaxRounds = 64;
}  // namespace

/// One round of one team as worked.
struct FragmentRound {
  int team = 0;
  double start = 0.0;
  double length = 0.0;
  double most = 0.0;
  double overhead = 0.0;
  std::array<std::int32_t, 32> step{};  ///< per member, index of its execute step (recording)
};

/// The state of one fragment block's simulation.
struct FragmentRun {
  FragmentRun(const BlockSpec& b, const Level& l, const TaskInfo& i, SimResult& o)
      : block(b), level(l), info(i), out(o) {}
  const BlockSpec& block;
  const Level& level;
  const TaskInfo& info;
  SimResult& out;
  int k = 0;
  int teams = 0;
  bool single_piece = false;
  int lead = 0;  ///< team whose first round is the first piece in offset order
  std::array<int, 32> local_of{};
  std::array<double, 32> first_start{};
  std::vector<FragmentRound> rounds;
  const Member& member(int j, int m) const {
    return level.members[level.chains[block.picks[j * k + m].chain].first];
  }
  int uav(int j, int m) const { return member(j, m).uav; }
  int slot(int j, int m) const { return block.picks[j * k + m].slot; }
  const Vec3& vp(int j, int m) const { return info.slots[static_cast<std::size_t>(slot(j, m))]; }
  Cursor& cursor(int j, int m) const {
    return out.cursor[static_cast<std::size_t>(local_of[static_cast<std::size_t>(uav(j, m))])];
  }
};

namespace {

/// Work the rounds hold by instant T (each round clipped at T, less its overhead).
double useful_by(const std::vector<FragmentRound>& rounds, double T) {
  double sum = 0.0;
  for (const auto& r : rounds) sum += std::max(0.0, std::min(r.most, T - r.start) - r.overhead);
  return sum;
}

/// The least T at which useful_by reaches `need` (piecewise linear, nondecreasing), or NaN.
double water_level(const std::vector<FragmentRound>& rounds, double need) {
  std::vector<double> points;
  for (const auto& r : rounds) {
    points.push_back(r.start + r.overhead);
    points.push_back(r.start + r.most);
  }
  std::sort(points.begin(), points.end());
  if (points.empty()) return std::nan("");
  double prev = points.front();
  double prev_work = useful_by(rounds, prev);
  for (double p : points) {
    const double work = useful_by(rounds, p);
    if (work >= need - 1e-12) {
      if (work <= prev_work) return p;
      return prev + (need - prev_work) * (p - prev) / (work - prev_work);
    }
    prev = p;
    prev_work = work;
  }
  return std::nan("");
}

}  // namespace

bool Search::fragment_prefixes(FragmentRun& run, bool record) {
  const model::Task& task = *run.info.task;
  for (int j = 0; j < run.teams; ++j) {
    double start = task.arrival_time;
    for (int m = 0; m < run.k; ++m) {
      const int u = run.uav(j, m);
      const auto li = static_cast<std::size_t>(local_slot(run.out, run.local_of, u));
      Cursor& c = run.out.cursor[li];
      bool any = false;
      std::vector<model::Step>* steps = record ? &steps_[static_cast<std::size_t>(u)] : nullptr;
      if (!prefix(u, c, run.member(j, m).station, run.info.tool, steps, run.out.dist, any, true))
        return false;
      run.out.first_state[li] =
          !any && current_task_[static_cast<std::size_t>(u)] == run.block.task &&
                  uavs_[u].state->current_slot == run.slot(j, m)
              ? 1
              : 2;
      start = std::max(start, c.time + tt(u, c.pos, run.vp(j, m)));
    }
    run.first_start[static_cast<std::size_t>(j)] = start;
    if (run.first_start[static_cast<std::size_t>(j)] <
        run.first_start[static_cast<std::size_t>(run.lead)])
      run.lead = j;
  }
  return true;
}

double Search::fragment_most(const FragmentRun& run, int j, const std::array<Cursor, 32>& team,
                             double start) const {
  double most = kInf;
  for (int m = 0; m < run.k; ++m) {
    const int u = run.uav(j, m);
    const model::Uav& uav = *uavs_[u].uav;
    Cursor probe = team[static_cast<std::size_t>(m)];
    double dist = 0.0;
    double charge = 0.0;
    double arrival = 0.0;
    if (!go(u, probe, run.vp(j, m), start, uav.battery.reserve, dist, charge, arrival)) return -1.0;
    const double spare = charge - uav.battery.reserve - home_energy(u, run.vp(j, m));
    most = std::min(most, spare > 0.0 ? battery_.work_seconds_for(uav, spare) : 0.0);
  }
  return most;
}

void Search::fragment_work(FragmentRun& run, int j, std::array<Cursor, 32>& team,
                           FragmentRound& round, bool commit, bool record) {
  SimResult scratch;
  SimResult& acc = commit ? run.out : scratch;
  for (int m = 0; m < run.k; ++m) {
    const int u = run.uav(j, m);
    const model::Uav& uav = *uavs_[u].uav;
    Cursor& c = team[static_cast<std::size_t>(m)];
    double charge = 0.0;
    double arrival = 0.0;
    double dist = 0.0;
    go(u, c, run.vp(j, m), round.start, uav.battery.reserve, dist, charge, arrival);
    if (commit) run.out.dist += dist;
    std::vector<model::Step>* steps = record ? &steps_[static_cast<std::size_t>(u)] : nullptr;
    if (steps) round.step[static_cast<std::size_t>(m)] = static_cast<std::int32_t>(steps->size());
    // Offsets are set once every round is known (fragment_offsets); only a single-piece
    // deliver task needs its real offset here, and its only piece starts at `done`.
    work_piece(u, c, run.info, run.block.task, run.slot(j, m), run.info.done, round.length,
               round.start, charge - battery_.work_energy(uav, round.length), acc, steps);
  }
}

bool Search::fragment_walk(FragmentRun& run, int j, double T, bool commit, bool record) {
  // Rounds of team j from the cursors after its prefix: each starts when every member is at its
  // viewpoint and lasts min(most, T − start); then every member recharges and comes back.
  const model::Task& task = *run.info.task;
  std::array<Cursor, 32> team{};
  for (int m = 0; m < run.k; ++m) team[static_cast<std::size_t>(m)] = run.cursor(j, m);
  double start = run.first_start[static_cast<std::size_t>(j)];
  double held = 0.0;
  bool any = false;
  for (int r = 0; r < kMaxRounds && (commit || held < run.info.remaining); ++r) {
    FragmentRound round;
    round.team = j;
    round.start = start;
    round.overhead = (j == run.lead && r == 0) ? 0.0 : task.fragment_overhead;
    round.most = fragment_most(run, j, team, start);
    round.length = std::min(round.most, T - start);
    if (round.length - round.overhead <= check::kTolerance) break;
    if (run.single_piece && round.length < run.info.remaining - kEps) return false;
    fragment_work(run, j, team, round, commit, record);
    run.rounds.push_back(round);
    any = true;
    held += round.length - round.overhead;
    // Cut by T, or ending at T: the team's last round.
    if (round.length < round.most - kEps || start + round.most >= T - kEps || run.single_piece)
      break;
    double next = -kInf;
    for (int m = 0; m < run.k && std::isfinite(start); ++m) {
      const int u = run.uav(j, m);
      Cursor& c = team[static_cast<std::size_t>(m)];
      const int station = run.info.slot_station[static_cast<std::size_t>(run.slot(j, m))];
      std::vector<model::Step>* steps = record ? &steps_[static_cast<std::size_t>(u)] : nullptr;
      double dist = 0.0;
      if (station < 0 || !recharge(u, c, station, steps, dist)) start = kInf;
      if (commit) run.out.dist += dist;
      next = std::max(next, c.time + tt(u, c.pos, run.vp(j, m)));
    }
    if (!std::isfinite(start)) break;
    start = next;
  }
  if (commit) {
    for (int m = 0; m < run.k; ++m) run.cursor(j, m) = team[static_cast<std::size_t>(m)];
  }
  return any;
}

bool Search::fragment_offsets(FragmentRun& run, bool record) {
  // Offset order: the lead's first round, then by start; the shortest other round goes last
  // (the only piece exempt from min_fragment) and takes the exact remainder.
  auto& rounds = run.rounds;
  std::stable_sort(rounds.begin(), rounds.end(),
                   [&](const FragmentRound& a, const FragmentRound& b) {
                     const bool a_lead = a.overhead == 0.0 && a.team == run.lead;
                     const bool b_lead = b.overhead == 0.0 && b.team == run.lead;
                     if (a_lead != b_lead) return a_lead;
                     return a.start < b.start;
                   });
  if (rounds.size() > 2) {
    auto shortest = std::min_element(rounds.begin() + 1, rounds.end(),
                                     [](const FragmentRound& a, const FragmentRound& b) {
                                       return a.length - a.overhead < b.length - b.overhead;
                                     });
    std::rotate(shortest, shortest + 1, rounds.end());
  }
  const model::Task& task = *run.info.task;
  double offset = run.info.done;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    FragmentRound& r = rounds[i];
    const bool last = i + 1 == rounds.size();
    double useful = r.length - r.overhead;
    if (last) {
      useful = task.duration - offset;
      if (useful <= check::kTolerance ||
          std::abs(useful + r.overhead - r.length) > check::kTolerance)
        return false;
    } else if (useful < task.min_fragment - kEps) {
      return false;
    }
    if (record) {
      for (int m = 0; m < run.k; ++m) {
        model::Step& step = steps_[static_cast<std::size_t>(run.uav(r.team, m))]
                                  [static_cast<std::size_t>(r.step[static_cast<std::size_t>(m)])];
        step.offset = offset;
        step.length = useful + r.overhead;
        step.end = step.start + step.length;
      }
    }
    offset += useful;
  }
  return true;
}

bool Search::simulate_fragment(const BlockSpec& block, const Level& level, SimResult& out,
                               bool record) {
  const TaskInfo& info = tasks_[static_cast<std::size_t>(block.task)];
  FragmentRun run{block, level, info, out};
  run.k = block.team_size;
  if (run.k <= 0 || block.count % run.k != 0) return false;
  run.teams = block.count / run.k;
  // A deliver task hands its tool over with the piece that completes it: one piece only.
  run.single_piece = info.task->kind == model::TaskKind::deliver && info.tool >= 0;
  if (run.single_piece && run.teams > 1) return false;
  run.local_of.fill(-1);
  out.reset();
  if (!fragment_prefixes(run, record)) return false;
  // 1. Full rounds of every team (on copies of the cursors), then the water level.
  for (int j = 0; j < run.teams; ++j) fragment_walk(run, j, kInf, false, false);
  const double T = water_level(run.rounds, info.remaining);
  if (std::isnan(T)) return false;
  // 2. The rounds as worked up to T: cursors advanced, costs summed, steps recorded.
  run.rounds.clear();
  for (int j = 0; j < run.teams; ++j) {
    if (!fragment_walk(run, j, T, true, record)) return false;  // a team with nothing to do
  }
  if (!fragment_offsets(run, record)) return false;
  out.filled = run.k;
  finish_cost(block, out);
  return true;
}

}  // namespace linecrew::planner::exact
