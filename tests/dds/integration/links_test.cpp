// Faults on real links: every agent in a network namespace of its own, joined to the planner's
// by a veth pair. Link cuts with `ip link set down`, random loss and duplication with tc netem
// (or nftables where the kernel has no netem). Skipped with the reason when namespaces cannot
// be made (not root, no iproute2).
#include <regex>

#include "deployment.hpp"

namespace linecrew::testing {
namespace {

const fs::path kScenario = kTestData / "faults_scenario.json";
constexpr double kScale = 5.0;
constexpr int kTasks = 16;

class Links : public Deployment {
 protected:
  void SetUp() override {
    Deployment::SetUp();
    if (IsSkipped()) return;
    if (const auto why = NetLab::unavailable()) GTEST_SKIP() << "network namespaces: " << *why;
    lab = std::make_unique<NetLab>(3);
    ASSERT_TRUE(lab->ok()) << "could not build the test network";
  }
  std::vector<Node*> start_fleet() {
    return {&start_agent(kScenario, "UAV-1", kScale, 1),
            &start_agent(kScenario, "UAV-2", kScale, 2),
            &start_agent(kScenario, "UAV-3", kScale, 3)};
  }
};

// A brief cut is absorbed; a long one starts the agent's emergency protocol and the planner's
// uav_lost; the link back brings an awaiting-plan beacon, uav_back and a new plan.
TEST_F(Links, BriefCutAbsorbedLongCutEmergencyAndReassignmentThenANewPlan) {
  auto agents = start_fleet();
  Node& planner = start_planner(kScenario, kScale, {"--exit-when-done"});
  ASSERT_TRUE(wait_for(*agents[1], R"(UAV-2: v\d+ step \d+ execute \S+ success)", 60));

  ASSERT_TRUE(lab->set_link(2, false));  // 0.3 s wall = 1.5 s of mission: below both timeouts
  idle(0.3);
  ASSERT_TRUE(lab->set_link(2, true));
  idle(2.0);
  EXPECT_FALSE(wait_for(planner, R"(UAV-2 uav_lost)", 0)) << "a brief cut declared the UAV lost";
  EXPECT_FALSE(wait_for(*agents[1], R"(emergency protocol)", 0));

  const std::size_t mark = planner.lines.size();
  ASSERT_TRUE(lab->set_link(2, false));  // 4 s wall = 20 s of mission
  EXPECT_TRUE(wait_for(*agents[1], R"(emergency protocol)", 5));
  const auto lost = wait_for(planner, R"(UAV-2 uav_lost)", 5, mark);
  EXPECT_TRUE(lost);
  EXPECT_TRUE(wait_for(planner, R"(plan v\d+:.* uav_lost)", 5, mark));
  idle(3.0);
  const std::size_t agent_mark = agents[1]->lines.size();
  ASSERT_TRUE(lab->set_link(2, true));
  // Back: the agent ends its emergency with the first newer queue that reaches it (one sent
  // while it was cut is delivered now, or the plan made when it is heard again; when the
  // planner's beacon comes first it says "awaiting a plan" and waits), and the planner hears
  // it again (uav_back) and plans with it.
  const auto back = wait_for(planner, R"(UAV-2 uav_back)", 10, mark);
  EXPECT_TRUE(back);
  if (back) {
    EXPECT_TRUE(wait_for(planner, R"(plan v\d+:.* uav_back)", 5, *back));
  }
  EXPECT_TRUE(wait_for(*agents[1], R"(emergency over, new plan)", 10, agent_mark));
  std::cout << "awaiting-plan beacon before the new plan: "
            << (wait_for(*agents[1], R"(awaiting a plan)", 0, agent_mark) ? "yes" : "no") << "\n";
  ASSERT_EQ(wait_exit(planner, 120), 0);
  const auto s = summary();
  EXPECT_EQ(s["tasks_done"], kTasks);
  const auto t = triggers(trace());
  EXPECT_EQ(t.count("uav_lost"), 1u);
  EXPECT_EQ(t.count("uav_back"), 1u);
}

// 20 % loss and 10 % duplication on every link for the whole mission: no outcome lost, none
// counted twice — every outcome an agent sent reached mission control exactly once.
TEST_F(Links, LossAndDuplicationLoseNoOutcomeAndCountNoneTwice) {
  const auto how = lab->impair(20, 10);
  if (!how) GTEST_SKIP() << "neither tc netem nor nftables can impair links here";
  std::cout << "impairing links with " << *how << "\n";
  auto agents = start_fleet();
  Node& planner = start_planner(kScenario, kScale, {"--exit-when-done"});
  ASSERT_EQ(wait_exit(planner, 150), 0);
  idle(0.5);
  const auto s = summary();
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["tasks_done"], kTasks);
  EXPECT_EQ(s["tasks_failed"], 0);
  // What the agents sent (their logs) against what mission control heard (its trace).
  std::multiset<std::string> sent, heard;
  const std::regex re(R"((UAV-\d): v(\d+) step (\d+) )");
  for (Node* a : agents)
    for (const auto& line : a->lines) {
      std::smatch m;
      if (std::regex_search(line, m, re))
        sent.insert(m[1].str() + "/" + m[2].str() + "/" + m[3].str());
    }
  for (const auto& l : trace())
    if (l["type"] == "outcome")
      heard.insert(l["uav"].get<std::string>() + "/" + std::to_string(l["version"].get<int>()) +
                   "/" + std::to_string(l["step"].get<int>()));
  EXPECT_FALSE(sent.empty());
  EXPECT_EQ(sent, heard);
  for (const auto& key : heard) EXPECT_EQ(heard.count(key), 1u) << key;
}

}  // namespace
}  // namespace linecrew::testing
