// Faults for real: processes killed with SIGKILL and restarted, on loopback. Three inspection
// UAVs fly sixteen waypoints (tests/dds/data/faults_scenario.json) at 10× real time.
#include <regex>

#include "deployment.hpp"

namespace linecrew::testing {
namespace {

const fs::path kScenario = kTestData / "faults_scenario.json";
constexpr double kScale = 10.0;
constexpr int kTasks = 16;
const std::set<std::string> kFaultTriggers{"uav_lost", "uav_back", "battery_fault", "task_failed",
                                           "work_released"};

/// Counted successful outcomes per task in a planner trace (each should be 1).
std::map<std::string, int> counted_successes(const std::vector<nlohmann::json>& trace) {
  std::map<std::string, int> count;
  for (const auto& l : trace)
    if (l["type"] == "outcome" && l["outcome"] == "success" && l.contains("task") &&
        !l.contains("ignored"))
      ++count[l["task"].get<std::string>()];
  return count;
}

void expect_every_task_done_once(const nlohmann::json& summary,
                                 const std::vector<nlohmann::json>& trace) {
  ASSERT_TRUE(summary.is_object()) << "no summary";
  EXPECT_EQ(summary["tasks_done"], kTasks);
  EXPECT_EQ(summary["tasks_failed"], 0);
  for (const auto& [task, fate] : fates(summary)) EXPECT_EQ(fate, "done") << task;
  if (trace.empty()) return;
  const auto counted = counted_successes(trace);
  EXPECT_EQ(counted.size(), static_cast<std::size_t>(kTasks));
  for (const auto& [task, n] : counted) EXPECT_EQ(n, 1) << task;
}

class AgentFaults : public Deployment {
 protected:
  std::vector<Node*> start_fleet() {
    return {&start_agent(kScenario, "UAV-1", kScale), &start_agent(kScenario, "UAV-2", kScale),
            &start_agent(kScenario, "UAV-3", kScale)};
  }
};

// Killed and restarted within the watchdog: no replan for it (only task_finished), the restarted
// agent gets its queue from the transient-local topic, resumes from its on-board state, and the
// mission ends with every task done once.
TEST_F(AgentFaults, BriefKillIsAbsorbedAndTheQueueComesFromTheTopic) {
  auto agents = start_fleet();
  Node& planner = start_planner(kScenario, kScale, {"--watchdog", "30", "--exit-when-done"});
  ASSERT_TRUE(wait_for(*agents[1], R"(UAV-2: v\d+ step \d+ execute \S+ success)", 60));
  idle(0.3);  // into its next step
  kill_node(*agents[1]);
  Node& again = start_agent(kScenario, "UAV-2", kScale);
  const auto queue = wait_for(again, R"(UAV-2: queue v\d+ \([1-9]\d* steps\))", 10);
  ASSERT_TRUE(queue) << "the restarted agent got no queue";
  EXPECT_TRUE(wait_for(again, R"(UAV-2: v\d+ step \d+ execute \S+ success)", 60))
      << "the restarted agent did no more work";
  ASSERT_EQ(wait_exit(planner, 90), 0);
  const auto trace = this->trace();
  for (const auto& t : triggers(trace)) EXPECT_FALSE(kFaultTriggers.contains(t)) << t;
  for (const auto& l : trace) EXPECT_NE(l["type"], "uav_lost") << l.dump();
  expect_every_task_done_once(summary(), trace);
}

// Killed for longer than the watchdog: uav_lost, its work reassigned while the others go on;
// restarted later: uav_back and a new plan for it.
TEST_F(AgentFaults, LongKillLosesTheUavRestartBringsItBack) {
  auto agents = start_fleet();
  Node& planner = start_planner(kScenario, kScale, {"--exit-when-done"});
  ASSERT_TRUE(wait_for(*agents[1], R"(UAV-2: v\d+ step \d+ execute \S+ success)", 60));
  kill_node(*agents[1]);
  const auto lost = wait_for(planner, R"(UAV-2 uav_lost)", 10);
  ASSERT_TRUE(lost);
  ASSERT_TRUE(wait_for(planner, R"(plan v\d+:.* uav_lost)", 5, *lost));
  // The others go on with the work (theirs and the lost UAV's).
  const std::size_t mark1 = agents[0]->lines.size(), mark3 = agents[2]->lines.size();
  EXPECT_TRUE(wait_for(*agents[0], R"(execute \S+ success)", 30, mark1));
  EXPECT_TRUE(wait_for(*agents[2], R"(execute \S+ success)", 30, mark3));
  Node& again = start_agent(kScenario, "UAV-2", kScale);
  const auto back = wait_for(planner, R"(UAV-2 uav_back)", 15, *lost);
  ASSERT_TRUE(back) << "the restarted UAV was not heard again";
  EXPECT_TRUE(wait_for(planner, R"(plan v\d+:.* uav_back)", 5, *back));
  EXPECT_TRUE(wait_for(again, R"(UAV-2: queue v\d+)", 10));
  ASSERT_EQ(wait_exit(planner, 90), 0);
  const auto trace = this->trace();
  const auto t = triggers(trace);
  EXPECT_TRUE(t.contains("uav_lost"));
  EXPECT_TRUE(t.contains("uav_back"));
  expect_every_task_done_once(summary(), trace);
}

// The planner killed and restarted: the agents run their emergency protocol on its silence,
// the new planner rebuilds the fleet state from their beacons and the outcomes their writers
// replay (finished work known, never planned again), and they take its new plan.
TEST_F(AgentFaults, PlannerRestartResumesWithoutRedoingFinishedWork) {
  auto agents = start_fleet();
  Node& first = start_planner(kScenario, kScale, {"--exit-when-done"});
  std::size_t at = 0;
  for (int done = 0; done < 4; ++done) {  // a few tasks finished before the crash
    const auto line = wait_for(first, R"(task \S+ done)", 60, at);
    ASSERT_TRUE(line);
    at = *line + 1;
  }
  kill_node(first);
  for (Node* a : agents)
    ASSERT_TRUE(wait_for(*a, R"(emergency protocol)", 10)) << a->name << " did not notice";
  Node& second = start_planner(kScenario, kScale, {"--exit-when-done"}, "2");
  ASSERT_TRUE(wait_for(second, R"(resuming the mission)", 15));
  for (Node* a : agents) EXPECT_TRUE(wait_for(*a, R"(emergency over, new plan)", 15)) << a->name;
  ASSERT_EQ(wait_exit(second, 90), 0);
  const auto s = summary("2");
  expect_every_task_done_once(s, {});
  // No task was flown twice: each success reported exactly once over both planners' lives.
  const auto flown = successes();
  EXPECT_EQ(flown.size(), static_cast<std::size_t>(kTasks));
  for (const auto& [task, n] : flown) EXPECT_EQ(n, 1) << task << " was done " << n << " times";
}

}  // namespace
}  // namespace linecrew::testing
