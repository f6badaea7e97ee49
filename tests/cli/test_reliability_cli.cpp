// The CLI contracts of issue #16 (items 7–9), one test per case folder of the hostile campaign
// (files copied to tests/data/reliability/<case>/): bounded numbers, checked and atomic output,
// escaped terminal text, `simulate` options and exit codes, unknown commands.
// g++ 12 warns falsely (-Wrestrict, GCC bug 105329) on "literal" + a temporary std::string,
// which this test does on every line; the pragma precedes <string> so it covers the inlined code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

namespace linecrew {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

const fs::path kData = fs::path(LINECREW_SOURCE_DIR) / "tests" / "data";

// Appends rather than `"'" + path`: GCC 12 at -O3 reports a false -Wstringop-overflow in the
// inlined std::string::insert of that form.
std::string data(const std::string& relative) {
  std::string quoted = "'";
  quoted += (kData / relative).string();
  quoted += "'";
  return quoted;
}
std::string reliability(const std::string& relative) {
  return data("reliability/" + relative);
}
const std::string kTwoUavs = data("scenarios/two_uavs.json");
const std::string kTwoUavsPlan = data("plans/two_uavs_greedy_plan.json");

/// True when `text` has a byte a terminal would act on (anything below 0x20 but newline, DEL).
bool has_raw_control(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && byte != '\n') || byte == 0x7f) return true;
  }
  return false;
}

std::size_t count(const std::string& text, const std::string& piece) {
  std::size_t n = 0;
  for (auto at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) ++n;
  return n;
}

class ReliabilityCli : public testing::CliTest {
 protected:
  ReliabilityCli() : CliTest("linecrew_reliability_") {}

  /// Like run(), with standard output sent to `target` (e.g. /dev/full) instead of a file.
  int run_to(const std::string& args, const std::string& target) {
    const std::string cmd = std::string(LINECREW_CLI_PATH) + " " + args + " >" + target + " 2>'" +
                            (dir / "err").string() + "'";
    const int status = std::system(cmd.c_str());
    err = slurp(dir / "err");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

// --- output-write-errors ---------------------------------------------------------------------

TEST_F(ReliabilityCli, UnwritableOutputIsExitTwoNamingThePathBeforeAnyWork) {
  EXPECT_EQ(run("plan " + kTwoUavs + " -o /nonexistent/p.json"), 2);
  EXPECT_EQ(err, "error: /nonexistent/p.json: cannot create: No such file or directory\n");
  EXPECT_EQ(out, "");  // refused before planning: no summary as if all went well
  EXPECT_EQ(run("generate --uavs 2 --tasks 3 -o /nonexistent/x"), 2);
  EXPECT_EQ(err, "error: /nonexistent/x: cannot create: No such file or directory\n");
  EXPECT_EQ(run("simulate " + kTwoUavs + " -o /nonexistent/t.jsonl"), 2);
  EXPECT_EQ(err, "error: /nonexistent/t.jsonl: cannot create: No such file or directory\n");
  EXPECT_EQ(run("map " + kTwoUavs + " -o " + file("")), 2);  // the test's own directory
  EXPECT_NE(err.find(": is a directory"), std::string::npos) << err;
}

TEST_F(ReliabilityCli, FullDeviceIsExitTwoNeverSilentSuccess) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string enospc = "cannot write: No space left on device\n";
  EXPECT_EQ(run("simulate " + kTwoUavs + " -o /dev/full"), 2);
  EXPECT_EQ(err, "error: /dev/full: " + enospc);
  EXPECT_EQ(run("gantt " + kTwoUavs + " " + kTwoUavsPlan + " --text -o /dev/full"), 2);
  EXPECT_EQ(err, "error: /dev/full: " + enospc);
  for (const std::string& args :
       {"validate " + kTwoUavs + " " + kTwoUavsPlan, "plan " + kTwoUavs,
        "simulate " + kTwoUavs + " --summary", std::string("generate --uavs 2 --tasks 3"),
        "map " + kTwoUavs, "gantt " + kTwoUavs + " " + kTwoUavsPlan, std::string("--help")}) {
    SCOPED_TRACE(args);
    EXPECT_EQ(run_to(args, "/dev/full"), 2);
    EXPECT_EQ(err, "error: standard output: " + enospc);
  }
}

TEST_F(ReliabilityCli, WrittenFileReplacesTheOldWholeWithNoTemporaryLeft) {
  { std::ofstream(dir / "plan.json") << "previous plan"; }
  ASSERT_EQ(run("plan " + kTwoUavs + " -o " + file("plan.json")), 1) << err;  // one unassignable
  EXPECT_NE(slurp(dir / "plan.json"), "previous plan");
  EXPECT_TRUE(nlohmann::json::accept(slurp(dir / "plan.json")));
  // Only the plan: no temporary file left beside it.
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().extension() == ".tmp", false) << entry.path();
  }
}

// --- raw-control-chars-in-output ---------------------------------------------------------------

TEST_F(ReliabilityCli, ControlCharactersInIdsReachTheTerminalEscaped) {
  const std::string dir_ = "raw-control-chars-in-output/";
  EXPECT_EQ(run("plan " + reliability(dir_ + "dup_esc_id.json")), 2);
  EXPECT_FALSE(has_raw_control(err)) << err;
  EXPECT_NE(err.find("duplicate id \"\\x1b[2J\\x1b[31mEVIL\""), std::string::npos) << err;

  EXPECT_EQ(run("plan " + reliability(dir_ + "newline_in_ref.json")), 2);
  EXPECT_EQ(count(err, "\n"), 1u) << err;  // one line: nothing forged
  EXPECT_NE(err.find("\\nforged line: error: everything is fine"), std::string::npos) << err;

  const std::string esc = reliability(dir_ + "esc_uav_id.json");
  EXPECT_EQ(run("gantt " + esc + " " + reliability(dir_ + "plan.json") + " --text"), 0) << err;
  EXPECT_FALSE(has_raw_control(out)) << out;
  EXPECT_NE(out.find("\\x1b[31mRED\\x1b[0m"), std::string::npos) << out;
  run("simulate " + esc);
  EXPECT_FALSE(has_raw_control(out)) << out;
  EXPECT_NE(out.find("\\x1b[31mRED"), std::string::npos) << out;
  run("plan " + esc);
  EXPECT_FALSE(has_raw_control(out + err)) << out << err;
}

// --- gantt-hang-huge-time, sim-hang-frozen-clock, extreme-numbers-svg-trace -------------------

TEST_F(ReliabilityCli, HugeNumbersAreRefusedAtLoadWithTheirPointer) {
  const std::string gantt_dir = "gantt-hang-huge-time/";
  EXPECT_EQ(run("gantt " + reliability(gantt_dir + "start_1e17.json") + " " +
                reliability(gantt_dir + "start_1e17.plan.json") + " -o /dev/null"),
            2);
  EXPECT_NE(err.find("start_1e17.json: /start_time: must be <= 1e9"), std::string::npos) << err;
  EXPECT_EQ(run("gantt " + kTwoUavs + " " + reliability(gantt_dir + "start_1e17.plan.json")), 2);
  EXPECT_NE(err.find("start_1e17.plan.json: /start_time: must be <= 1e15"), std::string::npos)
      << err;

  EXPECT_EQ(run("simulate " + reliability("extreme-numbers-svg-trace/start_neg_1e308.json")), 2);
  EXPECT_NE(err.find(": /start_time: must be >= -1e9"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + reliability("sim-hang-frozen-clock/start_1e16.json")), 2);
  EXPECT_NE(err.find(": /start_time: must be <= 1e9"), std::string::npos) << err;

  const std::string extreme = "extreme-numbers-svg-trace/";
  EXPECT_EQ(run("simulate " + reliability(extreme + "capacity_1e308.json")), 2);
  EXPECT_NE(err.find(": /uavs/0/battery/capacity: must be <= 1e9"), std::string::npos) << err;
  EXPECT_EQ(run("plan " + reliability(extreme + "priority_1e308.json")), 2);
  EXPECT_NE(err.find(": /actions/0/priority: must be <= 1e6"), std::string::npos) << err;
}

// At the bounds everything still works end to end: finite objective, no null in the trace, an
// SVG without NUL bytes.
TEST_F(ReliabilityCli, ScenarioAtTheBoundsPlansSimulatesAndDraws) {
  nlohmann::json s = nlohmann::json::parse(slurp(kData / "scenarios" / "two_uavs.json"));
  s["start_time"] = 1e9;
  s["actions"][0]["priority"] = 1e6;
  for (auto& uav : s["uavs"]) uav["battery"]["capacity"] = 1e9;
  std::ofstream(dir / "edge.json") << s.dump();
  // Exit 1: two_uavs.json has one unassignable task (a crew of two, one capable UAV).
  ASSERT_EQ(run("plan " + file("edge.json") + " -o " + file("p.json")), 1) << err << out;
  EXPECT_NE(out.find("valid: yes"), std::string::npos) << out;
  EXPECT_EQ(out.find("inf"), std::string::npos) << out;
  EXPECT_EQ(run("gantt " + file("edge.json") + " " + file("p.json") + " -o " + file("g.svg")), 0)
      << err;
  EXPECT_EQ(slurp(dir / "g.svg").find('\0'), std::string::npos);
  EXPECT_EQ(run("simulate " + file("edge.json") + " -o " + file("t.jsonl")), 1) << err << out;
  EXPECT_NE(out.find("5 done, 0 failed, 1 unassignable"), std::string::npos) << out;
  const std::string trace = slurp(dir / "t.jsonl");
  EXPECT_EQ(trace.find("null"), std::string::npos);
  EXPECT_EQ(run("gantt " + file("edge.json") + " " + file("t.jsonl") + " -o " + file("e.svg")), 0)
      << err;
}

// --- simulate --repair
// ----------------------------------------------------------------------------

TEST_F(ReliabilityCli, RepairKeepsThePlanInForceAndTheTraceSaysSo) {
  ASSERT_EQ(run("generate --uavs 6 --tasks 30 --seed 2 -o " + file("s.json")), 0) << err;
  EXPECT_EQ(run("simulate " + file("s.json") + " --dt 0.5 -o " + file("full.jsonl")), 0) << err;
  EXPECT_EQ(run("simulate " + file("s.json") + " --dt 0.5 --repair -o " + file("repair.jsonl")), 0)
      << err;
  const std::string full = slurp(dir / "full.jsonl");
  const std::string repair = slurp(dir / "repair.jsonl");
  ASSERT_FALSE(full.empty());
  EXPECT_EQ(count(full, "\"repaired\":true"), 0U);
  // Every finished task asks for a plan: most of them keep the one in force.
  const std::size_t replans = count(repair, "\"type\":\"replan\"");
  const std::size_t repaired = count(repair, "\"repaired\":true");
  EXPECT_GT(repaired, replans / 2) << repaired << " of " << replans;
  EXPECT_EQ(count(repair, "\"fate\":\"done\""), count(full, "\"fate\":\"done\""));
}

// --- simulate-seed-noop --------------------------------------------------------------------------

TEST_F(ReliabilityCli, SeedDrivesRandomFaultsAndIsRefusedWithoutThem) {
  const std::string scenario = reliability("simulate-seed-noop/scenario.json");
  EXPECT_EQ(run("simulate " + scenario + " --seed 1"), 2);
  EXPECT_NE(err.find("--seed requires --random-faults"), std::string::npos) << err;
  const std::string faults = "simulate " + scenario + " --random-faults --dt 0.5 ";
  run(faults + "--seed 1 -o " + file("a.jsonl"));
  run(faults + "--seed 987654 -o " + file("b.jsonl"));
  run(faults + "--seed 1 -o " + file("c.jsonl"));
  const std::string a = slurp(dir / "a.jsonl");
  ASSERT_FALSE(a.empty()) << err;
  EXPECT_NE(a, slurp(dir / "b.jsonl"));  // another seed, other faults
  EXPECT_EQ(a, slurp(dir / "c.jsonl"));  // same seed, same bytes
  EXPECT_NE(a.find("\"battery_drop\""), std::string::npos);
}

// --- event-unknown-worker-exit3 ------------------------------------------------------------------

TEST_F(ReliabilityCli, EventNamingAnUnknownWorkerIsExitTwoWithItsPointer) {
  for (const std::string name : {"new_action_unknown_worker", "update_action_unknown_worker"}) {
    const std::string events = "event-unknown-worker-exit3/" + name + ".json";
    EXPECT_EQ(run("simulate " + kTwoUavs + " --events " + reliability(events)), 2) << name;
    EXPECT_EQ(err, "error: " + (kData / "reliability" / events).string() +
                       ": /events/0/action/worker: unknown worker \"W9\"\n");
  }
  std::ofstream(dir / "tool.json")
      << R"({"events": [{"time": 5, "kind": "new_action", "action": {"id": "X", "kind": "deliver",
             "tool": "hammer", "worker": "W1"}}]})";
  EXPECT_EQ(run("simulate " + kTwoUavs + " --events " + file("tool.json")), 2);
  EXPECT_NE(err.find(": /events/0/action/tool: unknown tool \"hammer\""), std::string::npos) << err;
}

TEST_F(ReliabilityCli, EventsFileErrorsNameThePathOnce) {
  std::ofstream(dir / "bad.json") << "{\"events\": [";
  EXPECT_EQ(run("simulate " + kTwoUavs + " --events " + file("bad.json")), 2);
  EXPECT_EQ(count(err, "bad.json"), 1u) << err;
  EXPECT_NE(err.find("syntax error at line 1"), std::string::npos) << err;
}

TEST_F(ReliabilityCli, DirectoryGivenAsInputSaysSo) {
  const std::string d = file("");
  EXPECT_EQ(run("plan " + d), 2);
  EXPECT_NE(err.find(": is a directory, not a file"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + kTwoUavs + " --events " + d), 2);
  EXPECT_NE(err.find(": is a directory, not a file"), std::string::npos) << err;
  EXPECT_EQ(run("gantt " + kTwoUavs + " " + d), 2);
  EXPECT_NE(err.find(": is a directory, not a file"), std::string::npos) << err;
  EXPECT_EQ(run("map " + kTwoUavs + " --trace " + d), 2);
  EXPECT_NE(err.find(": is a directory, not a file"), std::string::npos) << err;
}

// --- simulate-4h-cap, sim-hang-frozen-clock (options) --------------------------------------------

// s20_8h_late.json: the case's s20_8h.json (`generate --uavs 20 --tasks 400 --seed 3
// --arrival-spread 27000`) with only four actions, all arriving after 20 000 s.
TEST_F(ReliabilityCli, MaxTimeLetsLongMissionsRunAndCutsShortOnes) {
  const std::string late = reliability("simulate-4h-cap/s20_8h_late.json") + " --dt 1 --summary";
  // The default limit is still 4 h: the work arriving later is failed, timed out, exit 1.
  EXPECT_EQ(run("simulate " + late), 1) << err;
  const auto cut = nlohmann::json::parse(out);
  EXPECT_TRUE(cut.at("timed_out").get<bool>());
  EXPECT_EQ(cut.at("tasks_done").get<int>(), 0);
  EXPECT_EQ(cut.at("end_time").get<double>() - cut.at("start_time").get<double>(), 14400.0);
  // --max-time lets the mission run to its end: everything done, exit 0.
  EXPECT_EQ(run("simulate " + late + " --max-time 32000"), 0) << err;
  const auto whole = nlohmann::json::parse(out);
  EXPECT_FALSE(whole.at("timed_out").get<bool>());
  EXPECT_EQ(whole.at("tasks_failed").get<int>(), 0);
  EXPECT_EQ(whole.at("tasks_done").get<int>(), 7);
  EXPECT_GT(whole.at("end_time").get<double>() - whole.at("start_time").get<double>(), 20000.0);
  // A short cut: stopped at the limit.
  EXPECT_EQ(run("simulate " + late + " --max-time 600"), 1) << err;
  EXPECT_EQ(nlohmann::json::parse(out).at("end_time").get<double>(), 600.0);
}

TEST_F(ReliabilityCli, StepAndTimeLimitOptionsAreValidated) {
  for (const std::string dt : {"1e-300", "inf", "nan", "-1", "0", "100"}) {
    EXPECT_EQ(run("simulate " + kTwoUavs + " --dt " + dt), 2) << dt;
    EXPECT_NE(err.find("--dt"), std::string::npos) << err;
  }
  EXPECT_EQ(run("simulate " + kTwoUavs + " --dt 1e-300"), 2);
  EXPECT_NE(err.find("--dt: must be a number >= 0.001, got 1e-300"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + kTwoUavs + " --dt inf"), 2);
  EXPECT_NE(err.find("--dt: must be a finite number, got inf"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + kTwoUavs + " --max-time 0"), 2);
  EXPECT_EQ(run("simulate " + kTwoUavs + " --max-time 1e9 --dt 0.001"), 2);
  EXPECT_NE(err.find("steps (at most 1e9)"), std::string::npos) << err;
  EXPECT_EQ(run("plan " + kTwoUavs + " --node-limit -1"), 2);
  EXPECT_NE(err.find("--node-limit: must be a number >= 0, got -1"), std::string::npos) << err;
  EXPECT_EQ(run("plan " + kTwoUavs + " --time-limit inf"), 2);
}

// Integer options are read in decimal as written: CLI11 alone read a leading 0 as octal, so
// "--uavs 010" made 8 UAVs and "--width 01046" passed the [40, 1000] check as 550 (found by
// fuzz_cli).
TEST_F(ReliabilityCli, IntegerOptionsWithLeadingZerosAreDecimal) {
  ASSERT_EQ(run("generate --uavs 010 --tasks 003"), 0) << err;
  const nlohmann::json scenario = nlohmann::json::parse(out);
  EXPECT_EQ(scenario["uavs"].size(), 10U);
  EXPECT_EQ(run("gantt " + kTwoUavs + " " + kTwoUavsPlan + " --text --width 01046"), 2);
  EXPECT_NE(err.find("--width"), std::string::npos) << err;
  EXPECT_EQ(run("gantt " + kTwoUavs + " " + kTwoUavsPlan + " --text --width 0100"), 0) << err;
  EXPECT_EQ(run("generate --uavs -01 --tasks 3"), 2);
  EXPECT_EQ(run("generate --uavs 0 --tasks 3"), 2);
}

// --trace-level compact drops beacon lines and unchanged state lines; the run is the same.
TEST_F(ReliabilityCli, TraceLevelChoosesTheTraceAndNothingElse) {
  const int full_exit = run("simulate " + kTwoUavs + " --summary -o " + file("full.jsonl"));
  ASSERT_NE(full_exit, 2) << err;
  const std::string full_summary = out;
  EXPECT_EQ(
      run("simulate " + kTwoUavs + " --summary --trace-level compact -o " + file("compact.jsonl")),
      full_exit)
      << err;
  EXPECT_EQ(out, full_summary);
  const std::string full = slurp(dir / "full.jsonl");
  const std::string compact = slurp(dir / "compact.jsonl");
  EXPECT_NE(full.find("\"type\":\"beacon\""), std::string::npos);
  EXPECT_EQ(compact.find("\"type\":\"beacon\""), std::string::npos);
  EXPECT_LT(compact.size(), full.size());
  EXPECT_EQ(run("simulate " + kTwoUavs + " --trace-level verbose"), 2);
  EXPECT_NE(err.find("--trace-level"), std::string::npos) << err;
}

TEST_F(ReliabilityCli, SimulateExitCodeFollowsTheSummary) {
  EXPECT_EQ(run("simulate " + data("scenarios/single_inspect.json")), 0) << err << out;
  EXPECT_NE(out.find("1 done, 0 failed, 0 unassignable"), std::string::npos) << out;
  // A task no UAV can do: unassignable, as `plan` says with exit 1.
  nlohmann::json s = nlohmann::json::parse(slurp(kData / "scenarios" / "single_inspect.json"));
  s["tasks"] = nlohmann::json::array({{{"id", "xray"},
                                       {"kind", "inspect"},
                                       {"capability", "x-ray"},
                                       {"position", {5, 5, 5}},
                                       {"duration", 3}}});
  std::ofstream(dir / "unassignable.json") << s.dump();
  EXPECT_EQ(run("plan " + file("unassignable.json")), 1) << err;
  EXPECT_EQ(run("simulate " + file("unassignable.json")), 1) << err;
  EXPECT_NE(out.find("1 unassignable"), std::string::npos) << out;
}

// --- unknown commands
// ------------------------------------------------------------------------------

TEST_F(ReliabilityCli, UnknownCommandIsNamedAsSuch) {
  for (const std::string args : {"nonsense", "nonsense --help", "nonsense plan"}) {
    EXPECT_EQ(run(args), 2) << args;
    EXPECT_EQ(out, "") << args;
    EXPECT_NE(err.find("error: unknown command \"nonsense\" (commands: "), std::string::npos)
        << err;
  }
  EXPECT_EQ(run("bt nonsense"), 2);
  EXPECT_NE(err.find("unknown command \"nonsense\" of \"bt\" (commands: run)"), std::string::npos)
      << err;
  EXPECT_EQ(run("plan --help"), 0);
  EXPECT_NE(out.find("--time-limit"), std::string::npos);
}

// --- capabilities-quadratic
// -------------------------------------------------------------------------

TEST_F(ReliabilityCli, HundredThousandCapabilityTagsLoad) {
  nlohmann::json s = nlohmann::json::parse(slurp(kData / "scenarios" / "two_uavs.json"));
  nlohmann::json caps = {"inspect", "deliver"};
  for (int i = 0; i < 100000; ++i) caps.push_back(std::string("t").append(std::to_string(i)));
  s["uavs"][0]["capabilities"] = caps;
  std::ofstream(dir / "caps.json") << s.dump();
  const int code = run("validate " + file("caps.json") + " " + kTwoUavsPlan);
  EXPECT_TRUE(code == 0 || code == 1) << err;
  EXPECT_EQ(err, "");
  caps.push_back("t77");  // a duplicate at the end is still found, at its own index
  s["uavs"][0]["capabilities"] = caps;
  std::ofstream(dir / "dup.json") << s.dump();
  EXPECT_EQ(run("validate " + file("dup.json") + " " + kTwoUavsPlan), 2);
  EXPECT_NE(err.find(": /uavs/0/capabilities/100002: duplicate capability \"t77\""),
            std::string::npos)
      << err;
}

}  // namespace
}  // namespace linecrew
