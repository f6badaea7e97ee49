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

}  // namespace
}  // namespace linecrew
