// `linecrew validate`: exit codes and messages, run as a subprocess.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <nlohmann/json.hpp>

namespace {

const std::filesystem::path kData = std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data";

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto tag = std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto out = dir / ("linecrew_cli_" + tag + ".out");
  const auto err = dir / ("linecrew_cli_" + tag + ".err");
  const std::string cmd =
      std::string(LINECREW_CLI_PATH) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

std::string path(const std::string& relative) {
  return (kData / relative).string();
}

TEST(ValidateCli, FeasiblePlanExitsZero) {
  const CliRun r = run("validate " + path("scenarios/single_inspect.json") + " " +
                       path("plans/single_inspect_plan.json"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("feasible"), std::string::npos);
  EXPECT_NE(r.out.find("makespan: 7"), std::string::npos) << r.out;
}

TEST(ValidateCli, InfeasiblePlanExitsOneAndListsViolations) {
  const CliRun r =
      run("validate " + path("scenarios/two_uavs.json") + " " + path("plans/two_uavs_plan.json"));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("uav U2 step 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos);
}

TEST(ValidateCli, StateAndJsonOutput) {
  const CliRun r = run("validate " + path("scenarios/single_inspect.json") + " " +
                       path("plans/single_inspect_plan.json") + " --state " +
                       path("plans/single_inspect_state.json") + " --objective makespan --json");
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // the state leaves too little charge
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_FALSE(report.at("feasible").get<bool>());
  EXPECT_EQ(report.at("violations").at(0).at("rule"), "battery");
  EXPECT_EQ(report.at("objective").at("total").get<double>(), 7.0);  // makespan only
}

TEST(ValidateCli, MalformedInputExitsTwoWithPointer) {
  CliRun r =
      run("validate " + path("bad/zero_capacity.json") + " " + path("plans/two_uavs_plan.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: " + path("bad/zero_capacity.json") +
                       ": /uavs/1/battery/capacity: must be > 0\n");
  r = run("validate " + path("scenarios/two_uavs.json") + " /nonexistent/plan.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: /nonexistent/plan.json: cannot open file\n");
  r = run("validate " + path("scenarios/two_uavs.json") + " " + path("plans/two_uavs_plan.json") +
          " --objective fast");
  EXPECT_EQ(r.code, 2);
  r = run("validate " + path("scenarios/single_inspect.json") + " " +
          path("plans/single_inspect_plan.json") + " --state " + path("scenarios/two_uavs.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(": /time: missing required field"), std::string::npos) << r.err;
}

}  // namespace
