// Runs the built `linecrew bt run` on tests/data/bt and checks the exact JSON lines.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

// GCC says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define LINECREW_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LINECREW_TEST_UNDER_ASAN 1
#endif
#endif
#ifndef LINECREW_TEST_UNDER_ASAN
#define LINECREW_TEST_UNDER_ASAN 0
#endif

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
const std::string kCases = std::string(LINECREW_SOURCE_DIR) + "/tests/bt/cases/";
const std::string kPatrol = "bt run " + kCases + "bt-ticks-wrap-oom/patrol.xml --script " + kCases +
                            "bt-ticks-wrap-oom/patrol.json";

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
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

// Regression (reliability campaign, bt-ticks-wrap-oom): "--ticks -1" used to wrap to 2^64-1.
TEST(CliBtRun, TicksOutOfRangeAreRefused) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  for (const char* ticks : {"-1", "0", "18446744073709551616", "10000001", "abc", "2.5"}) {
    const Result r = run(kPatrol + " --ticks " + ticks);
    EXPECT_EQ(r.code, 2) << ticks;
    EXPECT_NE(r.out.find(std::string("--ticks: must be a whole number from 1 to 10000000, got '") +
                         ticks + "'"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("{\"tick\""), std::string::npos) << "nothing may run: " << r.out;
  }
  const Result ok = run(kPatrol + " --ticks 3");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(count_lines(ok.out), 3U) << ok.out;
}

// Records are streamed: with 400 MB of address space, 5 million ticks (about 1.3 GB of
// records if they were kept) still print their first lines; `head` then closes the pipe.
TEST(CliBtRun, RecordsAreStreamedNotBuffered) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
#if LINECREW_TEST_UNDER_ASAN
  GTEST_SKIP() << "an address-space limit breaks the AddressSanitizer runtime";
#endif
  const std::string cmd = "sh -c 'ulimit -v 400000; " + std::string(LINECREW_CLI_PATH) + " " +
                          kPatrol + " --ticks 5000000 | head -n 2'";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  pclose(pipe);
  EXPECT_EQ(count_lines(r.out), 2U) << r.out;
  EXPECT_EQ(r.out.rfind("{\"tick\": 1, \"root\": \"RUNNING\"", 0), 0U) << r.out;
}

TEST(CliBtRun, ScriptErrorsNameTheirJsonPointer) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  const std::string tree = kCases + "bt-ticks-wrap-oom/patrol.xml";
  const Result unknown = run("bt run " + tree + " --script " + kCases + "bad_script.json");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(
      unknown.out.find("bad_script.json: /GoTo/retruns: unknown field (known: kind, returns)"),
      std::string::npos)
      << unknown.out;
  const Result unused = run("bt run " + tree + " --script " + kCases + "unused_leaf.json");
  EXPECT_EQ(unused.code, 2);
  EXPECT_NE(
      unused.out.find("unused_leaf.json: /TakeOff: no leaf of the tree is scripted by this name"),
      std::string::npos)
      << unused.out;
  const Result tick0 = run("bt run " + tree + " --script " + kCases + "late_write.json");
  EXPECT_EQ(tick0.code, 2);
  EXPECT_NE(tick0.out.find("late_write.json: /blackboard/1/tick: must be an integer >= 1"),
            std::string::npos)
      << tick0.out;
  const Result late =
      run("bt run " + tree + " --script " + kCases + "late_write_ok.json --ticks 2");
  EXPECT_EQ(late.code, 0) << late.out;
  EXPECT_NE(late.out.find("warning: " + kCases +
                          "late_write_ok.json: /blackboard/1: tick 9 was not reached (the run "
                          "ended after tick 2); the write of 'x' was not applied"),
            std::string::npos)
      << late.out;
}

// A full disk is exit 2 with the system's reason, as in every other command.
TEST(CliBtRun, FullStandardOutputIsExitTwo) {
  if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
  FILE* probe = std::fopen("/dev/full", "w");
  if (probe == nullptr) GTEST_SKIP() << "no /dev/full";
  std::fclose(probe);
  const std::string cmd = std::string(LINECREW_CLI_PATH) + " bt run " + kData +
                          "patrol.xml --script " + kData + "patrol.json > /dev/full 2> " +
                          testing::TempDir() + "bt_run_full.err";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream err_file(testing::TempDir() + "bt_run_full.err");
  const std::string err((std::istreambuf_iterator<char>(err_file)), {});
  EXPECT_EQ(err, "error: standard output: cannot write: No space left on device\n");
}
