// `linecrew validate`: exit codes and messages, run as a subprocess.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

namespace {

const std::filesystem::path kData = std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data";

std::string path(const std::string& relative) {
  return (kData / relative).string();
}

class ValidateCli : public linecrew::testing::CliTest {
 protected:
  ValidateCli() : CliTest("linecrew_validate_") {}
};

TEST_F(ValidateCli, FeasiblePlanExitsZero) {
  const int code = run("validate " + path("scenarios/single_inspect.json") + " " +
                       path("plans/single_inspect_plan.json"));
  EXPECT_EQ(code, 0) << out << err;
  EXPECT_NE(out.find("feasible"), std::string::npos);
  EXPECT_NE(out.find("makespan: 7"), std::string::npos) << out;
}

TEST_F(ValidateCli, InfeasiblePlanExitsOneAndListsViolations) {
  const int code =
      run("validate " + path("scenarios/two_uavs.json") + " " + path("plans/two_uavs_plan.json"));
  EXPECT_EQ(code, 1) << out << err;
  EXPECT_NE(out.find("uav U2 step 2"), std::string::npos) << out;
  EXPECT_NE(out.find("infeasible"), std::string::npos);
}

TEST_F(ValidateCli, StateAndJsonOutput) {
  const int code = run("validate " + path("scenarios/single_inspect.json") + " " +
                       path("plans/single_inspect_plan.json") + " --state " +
                       path("plans/single_inspect_state.json") + " --objective makespan --json");
  EXPECT_EQ(code, 1) << out << err;  // the state leaves too little charge
  const auto report = nlohmann::json::parse(out);
  EXPECT_FALSE(report.at("feasible").get<bool>());
  EXPECT_EQ(report.at("violations").at(0).at("rule"), "battery");
  EXPECT_EQ(report.at("objective").at("total").get<double>(), 7.0);  // makespan only
}

TEST_F(ValidateCli, MalformedInputExitsTwoWithPointer) {
  int code =
      run("validate " + path("bad/zero_capacity.json") + " " + path("plans/two_uavs_plan.json"));
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err, "error: " + path("bad/zero_capacity.json") +
                     ": /uavs/1/battery/capacity: must be > 0\n");
  code = run("validate " + path("scenarios/two_uavs.json") + " /nonexistent/plan.json");
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err, "error: /nonexistent/plan.json: cannot open: No such file or directory\n");
  code = run("validate " + path("scenarios/two_uavs.json") + " " +
             path("plans/two_uavs_plan.json") + " --objective fast");
  EXPECT_EQ(code, 2);
  code =
      run("validate " + path("scenarios/single_inspect.json") + " " +
          path("plans/single_inspect_plan.json") + " --state " + path("scenarios/two_uavs.json"));
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(": /time: missing required field"), std::string::npos) << err;
}

}  // namespace
