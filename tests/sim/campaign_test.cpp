// Invariants over campaigns of seeded missions with random faults, crew requests (new, update,
// cancel), walking workers and failures during drop-outs; every trace line is parsed. ~100
// missions per agent by default; the full 1000 per agent in SimCampaignFull.* with
// LINECREW_FULL_PROPERTY_TESTS=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "linecrew/check/tolerance.hpp"
#include "linecrew/model/lowering.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/fault_generator.hpp"
#include "linecrew/sim/simulator.hpp"
#include "linecrew/util/rng.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

int trigger_count(const sim::Summary& s, const char* name) {
  const auto it = s.triggers.find(name);
  return it == s.triggers.end() ? 0 : it->second;
}

/// Checks every trace line as it is written: one JSON object with a time and a type, times
/// never going back.
class CheckingSink final : public sim::TraceSink {
 public:
  void write_line(std::string_view line) override {
    ++lines_;
    // Valid JSON (checked without building a document: the campaign writes millions of lines),
    // starting with its time, as every trace line does.
    constexpr std::string_view head = "{\"t\":";
    if (!nlohmann::json::accept(line) || line.substr(0, head.size()) != head) {
      ADD_FAILURE() << "bad trace line: " << line;
      return;
    }
    const std::string rest(line.substr(head.size(), 32));
    const double t = std::strtod(rest.c_str(), nullptr);
    if (t < last_)
      ADD_FAILURE() << "trace line out of time order (after t=" << last_ << "): " << line;
    last_ = std::max(last_, t);
    if (line.find("\"type\":\"end\"") != std::string_view::npos) ++ends_;
    if (line.find("\"type\":\"outcome\"") != std::string_view::npos &&
        line.find("worker out of reach") != std::string_view::npos)
      ++chases_given_up_;
  }
  std::uint64_t lines() const { return lines_; }
  int ends() const { return ends_; }
  /// Hand-overs an agent gave up because their worker walked away (a failure outcome).
  int chases_given_up() const { return chases_given_up_; }

 private:
  double last_ = -std::numeric_limits<double>::infinity();
  std::uint64_t lines_ = 0;
  int ends_ = 0;
  int chases_given_up_ = 0;
};

/// Checks one seeded mission; returns how many of its replans kept the plan in force
/// (planner::repair succeeded).
int check_mission(std::uint64_t seed, sim::AgentKind agent) {
  // One mission in three repairs the plan in force instead of replanning (MissionConfig::repair).
  const bool repair = seed % 3 == 1;
  SCOPED_TRACE("mission seed " + std::to_string(seed) + ", agent " +
               std::string(sim::to_string(agent)) + (repair ? ", repair" : ""));
  util::Rng rng(seed);
  const int uavs = static_cast<int>(rng.integer(3, 6));
  const int tasks = static_cast<int>(rng.integer(4, 12));
  const model::Scenario scenario = testing::sim_scenario(seed, uavs, tasks);
  sim::FaultOptions faults;
  faults.seed = seed;
  faults.horizon = 400;
  faults.battery_drops = static_cast<int>(rng.integer(0, 2));
  faults.drain_faults = static_cast<int>(rng.integer(0, 1));
  faults.short_dropouts = static_cast<int>(rng.integer(0, 2));
  faults.long_dropouts = static_cast<int>(rng.integer(0, 1));
  faults.uav_failures = static_cast<int>(rng.integer(0, 1));
  faults.task_failures = static_cast<int>(rng.integer(0, 2));
  faults.new_actions = static_cast<int>(rng.integer(0, 2));
  faults.cancellations = static_cast<int>(rng.integer(0, 1));
  faults.updates = static_cast<int>(rng.integer(0, 1));
  faults.worker_moves = static_cast<int>(rng.integer(0, 1));
  faults.failures_in_dropout = static_cast<int>(rng.integer(0, 1));
  // One mission in five has crew gestures only: no injected fault of any kind.
  const bool fault_free = seed % 5 == 0;
  if (fault_free) {
    faults.battery_drops = faults.drain_faults = faults.short_dropouts = faults.long_dropouts = 0;
    faults.uav_failures = faults.task_failures = faults.failures_in_dropout = 0;
  }
  const sim::EventTimeline events = sim::generate_faults(scenario, faults);
  sim::SimConfig config = testing::fast_config();
  config.seed = seed;
  config.agent = agent;
  config.mission.repair = repair;
  CheckingSink trace;
  sim::Simulator simulator(scenario, events, config, nullptr, &trace);
  simulator.set_validate_plans(true);  // every plan, against the fleet state it was made from
  const sim::Summary s = simulator.run();
  EXPECT_EQ(s.plan_violations, 0);
  EXPECT_EQ(trace.ends(), 1);  // every mission ends, with one summary line
  EXPECT_GT(trace.lines(), 0u);
  if (fault_free) {
    EXPECT_EQ(trigger_count(s, "battery_fault"), 0) << "spurious battery fault";
    EXPECT_EQ(trigger_count(s, "uav_lost"), 0);
  }

  // Every requested task is accounted for exactly once.
  std::set<std::string> requested;
  for (const auto& t : model::lower_tasks(scenario)) requested.insert(t.id);
  int new_actions = 0, cancels = 0, updates = 0, battery = 0, long_dropouts = 0, short_dropouts = 0,
      failures = 0, task_failures = 0;
  std::set<std::string> faulted;
  for (const auto& e : events.events) {
    if (e.time > s.end_time) continue;  // never applied
    switch (e.kind()) {
      case sim::EventKind::new_action:
        ++new_actions;
        for (const auto& t : model::lower(std::get<sim::NewAction>(e.body).action, scenario.world))
          requested.insert(t.id);
        break;
      case sim::EventKind::cancel_action:
        ++cancels;
        break;
      case sim::EventKind::update_action:
        ++updates;
        break;
      case sim::EventKind::battery_drop:
        ++battery, faulted.insert(std::get<sim::BatteryDrop>(e.body).uav);
        break;
      case sim::EventKind::drain_factor:
        ++battery, faulted.insert(std::get<sim::DrainFactor>(e.body).uav);
        break;
      case sim::EventKind::comm_dropout: {
        const auto& d = std::get<sim::CommDropout>(e.body);
        (d.until - e.time > faults.long_limit - 1e-9 ? long_dropouts : short_dropouts)++;
        break;
      }
      case sim::EventKind::uav_failure:
        ++failures;
        break;
      case sim::EventKind::task_failure:
        ++task_failures;
        break;
      default:
        break;
    }
  }
  // An image taken by a UAV that was destroyed before it could report it never reached anyone,
  // so the task is rightly imaged again: allow one extra image then.
  int destroyed = 0;
  for (const auto& u : s.uavs) destroyed += u.failed ? 1 : 0;
  std::set<std::string> reported;
  for (const auto& t : s.tasks) {
    EXPECT_TRUE(reported.insert(t.task).second) << "reported twice: " << t.task;
    if (t.fate != sim::TaskFate::done) {
      EXPECT_FALSE(t.reason.empty()) << t.task;
    }
    if (t.fate == sim::TaskFate::cancelled) {
      EXPECT_GT(cancels + updates, 0) << t.task;
    }
    if (t.task.find("/wp") != std::string::npos) {
      EXPECT_LE(t.images, 1 + (destroyed > 0 ? 1 : 0)) << "imaged twice: " << t.task;
      if (t.fate == sim::TaskFate::done) {
        EXPECT_GE(t.images, 1) << t.task;
      }
    }
  }
  EXPECT_EQ(reported, requested);
  EXPECT_FALSE(s.timed_out);

  // Charge never below zero except on a UAV that got an injected battery fault.
  for (const auto& u : s.uavs) {
    if (!faulted.count(u.uav)) {
      EXPECT_GE(u.min_charge, 0.0) << u.uav;
    }
  }
  int walks = 0;
  for (const auto& e : events.events)
    if (e.time <= s.end_time && e.kind() == sim::EventKind::worker_move) ++walks;
  if (fault_free) {
    // Without faults no UAV dips below its reserve: plans keep the execution allowance (one
    // control tick) above it. A monitor following a walking worker flies where no plan sent it;
    // the agent checks that against the landing margin, which tolerates 1 % of the capacity.
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      const auto& battery = scenario.uavs[i].battery;
      const double floor =
          battery.reserve - (walks > 0 ? 0.01 * battery.capacity : check::kTolerance);
      EXPECT_GE(s.uavs[i].min_charge, floor) << s.uavs[i].uav << " (worker walks: " << walks << ")";
    }
  }

  // Replans and their triggers match the events.
  EXPECT_EQ(trigger_count(s, "initial"), 1);
  EXPECT_EQ(trigger_count(s, "new_action"), new_actions);
  EXPECT_EQ(trigger_count(s, "action_cancelled"), cancels);
  EXPECT_EQ(trigger_count(s, "action_updated"), updates);
  // A hand-over whose worker walks away is given up by the agent (bounded chase): a failure
  // too, and only where a worker walked.
  int worker_moves = 0;
  for (const auto& e : events.events)
    if (e.time <= s.end_time && e.kind() == sim::EventKind::worker_move) ++worker_moves;
  if (worker_moves == 0) {
    EXPECT_EQ(trace.chases_given_up(), 0);
  }
  EXPECT_LE(trigger_count(s, "task_failed"), task_failures + trace.chases_given_up());
  // A drop-out can also make a plan infeasible: agents pause images while the planner is silent.
  EXPECT_LE(trigger_count(s, "battery_fault"), 2 * (battery + short_dropouts + long_dropouts));
  int depleted = 0;
  for (const auto& u : s.uavs) depleted += u.depleted ? 1 : 0;
  EXPECT_LE(trigger_count(s, "uav_lost"), long_dropouts + failures + depleted);
  // A UAV also asks for a plan after its own battery emergency (landing margin crossed after a
  // battery fault, or by a monitor following a walking worker beyond its plan): mission control
  // replans that as uav_back, once per emergency (not on every beacon while it lasts).
  const int margin_emergencies = battery + worker_moves * uavs;
  EXPECT_LE(trigger_count(s, "uav_back"), long_dropouts + margin_emergencies);
  if (long_dropouts + failures + depleted == 0) {
    EXPECT_EQ(trigger_count(s, "uav_lost"), 0);
  }
  if (long_dropouts + margin_emergencies == 0) {
    EXPECT_EQ(trigger_count(s, "uav_back"), 0);
  }
  int total = 0;
  for (const auto& [name, count] : s.triggers) total += count;
  EXPECT_GE(total, s.replans + 1);  // every plan had at least one trigger
  int repaired = 0;
  for (const auto& r : simulator.replans()) repaired += r.repaired ? 1 : 0;
  if (!config.mission.repair) {
    EXPECT_EQ(repaired, 0);
  }
  return repaired;
}

void run_campaign(std::uint64_t first, std::uint64_t count, sim::AgentKind agent) {
  int repaired = 0;
  std::uint64_t missions = 0;
  for (const std::uint64_t seed : testing::campaign_seeds(first, first + count - 1)) {
    repaired += check_mission(seed, agent);
    ++missions;
    if (::testing::Test::HasFailure()) return;  // one failing mission is enough to look at
  }
  // The repair path is taken, not only asked for (it falls back to a full replan by itself).
  if (missions >= 10) {
    EXPECT_GT(repaired, 0);
  }
  std::cerr << "campaign: " << missions << " missions, " << repaired << " repaired plans\n";
}

// Every campaign runs with both agents: the behavior-tree agent (the default) and the plan
// follower (the reference executor).
class SimCampaign : public ::testing::TestWithParam<sim::AgentKind> {};
class SimCampaignFull : public ::testing::TestWithParam<sim::AgentKind> {};

TEST_P(SimCampaign, HundredSeededMissionsKeepTheInvariants) {
  run_campaign(1, 100, GetParam());
}

TEST_P(SimCampaignFull, ThousandSeededMissionsKeepTheInvariants) {
  const char* full = std::getenv("LINECREW_FULL_PROPERTY_TESTS");
  if (!full || std::string(full) != "1") GTEST_SKIP() << "set LINECREW_FULL_PROPERTY_TESTS=1";
  run_campaign(1, 1000, GetParam());
}

// Fault-free repaired missions on generated fleets with many stations: a plan kept in force
// may hold a recharge at another station for a UAV already full where it landed. Skipping it
// there left the UAV short of the plan by the flight, a spurious battery fault (2 in each of
// these two missions before the behavior tree went and topped up).
TEST(SimCampaignRepair, RepairedFleetMissionsRaiseNoSpuriousBatteryFault) {
  for (const std::uint64_t seed : {2, 3}) {
    SCOPED_TRACE("generated 20 UAVs x 200 tasks, seed " + std::to_string(seed));
    planner::GeneratorOptions g;
    g.uavs = 20;
    g.tasks = 200;
    g.seed = seed;
    sim::SimConfig config;
    config.max_time = 3600.0;
    config.mission.repair = true;
    sim::Simulator simulator(planner::generate_scenario(g), sim::EventTimeline{}, config);
    const sim::Summary s = simulator.run();
    int repaired = 0;
    for (const auto& r : simulator.replans()) repaired += r.repaired ? 1 : 0;
    EXPECT_GT(repaired, 100);  // (the repair path is taken)
    EXPECT_EQ(trigger_count(s, "battery_fault"), 0) << "spurious battery fault";
    EXPECT_EQ(s.tasks_done, 200);
    EXPECT_FALSE(s.timed_out);
  }
}

// Fault-free long-work missions: a replan rebalances parallel fragment pieces while a UAV is
// imaging its piece, and gives it less work than it was doing. Both executors kept the first
// length (U10 imaged 250 s past its new end in seed 1) and fell below the plan's charge: a
// spurious battery fault in each of these three missions.
TEST(SimCampaignLong, ShortenedFragmentPiecesEndOnTimeAndRaiseNoBatteryFault) {
  for (const sim::AgentKind agent :
       {sim::AgentKind::behavior_tree, sim::AgentKind::plan_follower}) {
    for (const std::uint64_t seed : {1, 2, 3}) {
      SCOPED_TRACE("long family, 10 UAVs x 30 tasks, seed " + std::to_string(seed) + ", " +
                   std::string(sim::to_string(agent)));
      planner::GeneratorOptions g;
      g.family = planner::ScenarioFamily::long_work;
      g.uavs = 10;
      g.tasks = 30;
      g.seed = seed;
      sim::SimConfig config;
      config.max_time = 30000.0;
      config.agent = agent;
      const sim::Summary s = sim::simulate(planner::generate_scenario(g), {}, config);
      EXPECT_EQ(trigger_count(s, "battery_fault"), 0) << "spurious battery fault";
      EXPECT_EQ(s.tasks_failed, 0);
      EXPECT_EQ(s.tasks_done + s.tasks_unassignable, 30);
      EXPECT_FALSE(s.timed_out);
    }
  }
}

// A repair keeps the plan in force; on long work, crew blocks kept behind a late one pushed the
// rest of the mission back by hours (this one ended at 26 658 s against 21 954 s with full
// replans). A repaired plan that ends much later than the plan in force now gives way to a full
// replan (planner::repair).
TEST(SimCampaignRepair, LongWorkRepairsThatPushTheMissionBackGiveWayToFullReplans) {
  planner::GeneratorOptions g;
  g.family = planner::ScenarioFamily::long_work;
  g.uavs = 10;
  g.tasks = 30;
  g.seed = 6;
  const model::Scenario scenario = planner::generate_scenario(g);
  sim::SimConfig config;
  config.max_time = 120000.0;
  const sim::Summary full = sim::simulate(scenario, {}, config);
  config.mission.repair = true;
  sim::Simulator simulator(scenario, sim::EventTimeline{}, config);
  const sim::Summary repaired = simulator.run();
  int kept = 0;
  for (const auto& r : simulator.replans()) kept += r.repaired ? 1 : 0;
  EXPECT_GT(kept, 0);  // (the repair path is taken)
  EXPECT_EQ(repaired.tasks_done, full.tasks_done);
  EXPECT_EQ(repaired.tasks_failed, 0);
  EXPECT_LE(repaired.mission_time, 1.1 * full.mission_time);
}

std::string agent_name(const ::testing::TestParamInfo<sim::AgentKind>& info) {
  return std::string(sim::to_string(info.param));
}

TEST(SimCampaignSeeds, AllSeedsOrAnEvenSpreadUnderTheLimit) {
  // CI's sanitized stage sets LINECREW_CAMPAIGN_LIMIT; this test sets its own and restores it.
  const char* outer = std::getenv("LINECREW_CAMPAIGN_LIMIT");
  const std::string saved = outer ? outer : "";
  unsetenv("LINECREW_CAMPAIGN_LIMIT");
  EXPECT_EQ(testing::campaign_seeds(1, 100).size(), 100U);
  setenv("LINECREW_CAMPAIGN_LIMIT", "25", 1);
  const auto seeds = testing::campaign_seeds(1, 100);
  EXPECT_EQ(seeds.size(), 25U);
  EXPECT_EQ(seeds.front(), 1U);
  EXPECT_EQ(seeds.back(), 97U);  // every 4th: the whole range's shapes stay in
  const auto few = testing::campaign_seeds(1, 40);
  EXPECT_EQ(few.size(), 20U);
  EXPECT_EQ(few.back(), 39U);  // the landing-margin campaign's big missions (seeds > 30) stay in
  EXPECT_EQ(testing::campaign_seeds(5, 20).size(), 16U);  // under the limit: all
  if (outer) {
    setenv("LINECREW_CAMPAIGN_LIMIT", saved.c_str(), 1);
  } else {
    unsetenv("LINECREW_CAMPAIGN_LIMIT");
  }
}

INSTANTIATE_TEST_SUITE_P(Agents, SimCampaign,
                         ::testing::Values(sim::AgentKind::behavior_tree,
                                           sim::AgentKind::plan_follower),
                         agent_name);
INSTANTIATE_TEST_SUITE_P(Agents, SimCampaignFull,
                         ::testing::Values(sim::AgentKind::behavior_tree,
                                           sim::AgentKind::plan_follower),
                         agent_name);

}  // namespace
}  // namespace linecrew
