// Runs the built `linecrew bt run` on tests/data/bt and checks the exact JSON lines.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

namespace {
struct Result {
  int code = -1;
  std::string out;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(LINECREW_CLI_PATH) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kData = std::string(LINECREW_SOURCE_DIR) + "/tests/data/bt/";
}  // namespace

TEST(CliBtRun, PrintsOneJsonLinePerTick) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  const Result r = run("bt run " + kData + "patrol.xml --script " + kData + "patrol.json");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(
      r.out,
      R"({"tick": 1, "root": "RUNNING", "events": [{"node": "BatteryOk", "event": "cond", "status": "SUCCESS"}, {"node": "GoTo", "event": "start", "status": "RUNNING"}]}
{"tick": 2, "root": "RUNNING", "events": [{"node": "BatteryOk", "event": "cond", "status": "FAILURE"}, {"node": "GoTo", "event": "halt"}, {"node": "ReturnHome", "event": "start", "status": "RUNNING"}]}
{"tick": 3, "root": "RUNNING", "events": [{"node": "BatteryOk", "event": "cond", "status": "FAILURE"}, {"node": "ReturnHome", "event": "run", "status": "SUCCESS"}, {"node": "Land", "event": "start", "status": "RUNNING"}]}
{"tick": 4, "root": "SUCCESS", "events": [{"node": "BatteryOk", "event": "cond", "status": "FAILURE"}, {"node": "Land", "event": "run", "status": "SUCCESS"}]}
)");
}

TEST(CliBtRun, TicksOptionAndBlackboard) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  const Result r =
      run("bt run " + kData + "switch.xml --script " + kData + "switch.json --ticks 3");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(
      r.out,
      R"({"tick": 1, "root": "SUCCESS", "events": [{"node": "Idle", "event": "start", "status": "SUCCESS"}]}
{"tick": 2, "root": "RUNNING", "events": [{"node": "Inspect", "event": "start", "status": "RUNNING"}]}
{"tick": 3, "root": "RUNNING", "events": [{"node": "Inspect", "event": "run", "status": "RUNNING"}]}
)");
}

TEST(CliBtRun, BadInputExitsWithTwo) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  const Result r = run("bt run " + kData + "bad.xml --script " + kData + "patrol.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.xml:4: <Inverter>: 'Inverter' needs exactly 1 child, got 0"),
            std::string::npos)
      << r.out;
  const Result missing = run("bt run /nonexistent.xml --script " + kData + "patrol.json");
  EXPECT_EQ(missing.code, 2);
}
