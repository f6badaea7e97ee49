// `linecrew plan` / `generate`: refused requests and bad option values are clear errors (exit 2),
// never a crash.
#include <gtest/gtest.h>

#include "support/cli_runner.hpp"

namespace linecrew {
namespace {

class PlanCli : public testing::CliTest {
 protected:
  PlanCli() : CliTest("linecrew_plan_") {}
};

TEST_F(PlanCli, ExactPlannerBeyondItsSizeSaysSoAndExitsTwo) {
  ASSERT_EQ(run("generate --uavs 40 --tasks 100 --seed 1 -o " + file("big.json")), 0) << err;
  EXPECT_EQ(run("plan " + file("big.json") + " --planner exact --time-limit 1"), 2);
  EXPECT_NE(err.find("error: exact planner: at most 64 tasks (this problem has 100)"),
            std::string::npos)
      << err;
  // The greedy planner takes it.
  const int greedy = run("plan " + file("big.json"));
  EXPECT_TRUE(greedy == 0 || greedy == 1) << err;
  EXPECT_NE(out.find("valid: yes"), std::string::npos) << out;
}

TEST_F(PlanCli, OutOfRangeOptionValuesNameTheOptionPlainly) {
  EXPECT_EQ(run("generate --uavs 0 --tasks 3"), 2);
  EXPECT_NE(err.find("--uavs: must be a number >= 1, got 0"), std::string::npos) << err;
  ASSERT_EQ(run("generate --uavs 2 --tasks 3 -o " + file("s.json")), 0) << err;
  EXPECT_EQ(run("plan " + file("s.json") + " --time-limit -1"), 2);
  EXPECT_NE(err.find("--time-limit: must be a number >= 0, got -1"), std::string::npos) << err;
}

TEST_F(PlanCli, TimeLimitStoppingConstructionIsReportedTaskByTask) {
  // A limit far below one clock tick apart (1 ns) passes before the first task is tried: a
  // valid empty plan, every task listed with reason time_limit, exit 1 (unassignable work).
  ASSERT_EQ(run("generate --uavs 3 --tasks 30 --seed 1 -o " + file("s.json")), 0) << err;
  EXPECT_EQ(run("plan " + file("s.json") + " --time-limit 1e-9 -o " + file("p.json")), 1) << err;
  EXPECT_NE(out.find("planner: greedy (feasible_time_limit)"), std::string::npos) << out;
  EXPECT_NE(out.find("tasks: 30, unassignable: 30"), std::string::npos) << out;
  EXPECT_NE(out.find("time limit: stopped before trying 30 task(s)"), std::string::npos) << out;
  EXPECT_NE(out.find(": time_limit (construction stopped by the time limit of 1e-09 s"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("valid: yes"), std::string::npos) << out;
  // The plan file says the same and passes the validator.
  EXPECT_EQ(run("validate " + file("s.json") + " " + file("p.json")), 0) << out << err;
  // No limit (0): everything is tried again.
  run("plan " + file("s.json") + " --time-limit 0");
  EXPECT_EQ(out.find("time_limit"), std::string::npos) << out;
  EXPECT_NE(out.find("planner: greedy (heuristic)"), std::string::npos) << out;
}

}  // namespace
}  // namespace linecrew
