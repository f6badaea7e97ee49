// Execution charts and flown paths from simulator traces, run in-process.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "linecrew/io/input_error.hpp"
#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/planner/generator.hpp"
#include "linecrew/sim/simulator.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "linecrew/viz/text_gantt.hpp"
#include "linecrew/viz/trace_chart.hpp"
#include "support/cli_runner.hpp"

namespace linecrew {
namespace {

namespace fs = std::filesystem;

model::Scenario small_scenario() {
  planner::GeneratorOptions g;
  g.uavs = 4;
  g.tasks = 12;
  g.seed = 3;
  return planner::generate_scenario(g);
}

/// The trace of the small scenario, simulated once.
const std::string& small_trace() {
  static const std::string text = [] {
    sim::SimConfig config;
    config.mission.planner_options.improve = false;
    config.max_time = 3.0 * 3600.0;
    sim::StringTraceSink trace;
    sim::Simulator simulator(small_scenario(), {}, config, nullptr, &trace);
    simulator.run();
    return trace.text();
  }();
  return text;
}

viz::GanttChart small_chart() {
  std::istringstream in(small_trace());
  return viz::gantt_from_trace(small_scenario(), in);
}

TEST(TraceChart, OneRowPerUavCoveringTheMissionWithoutOverlaps) {
  const model::Scenario scenario = small_scenario();
  const viz::GanttChart chart = small_chart();
  ASSERT_EQ(chart.rows.size(), scenario.uavs.size());
  std::istringstream in(small_trace());
  const viz::TraceData data = viz::parse_trace(in);
  ASSERT_TRUE(data.has_end);
  for (std::size_t i = 0; i < chart.rows.size(); ++i) {
    const auto& row = chart.rows[i];
    EXPECT_EQ(row.uav, scenario.uavs[i].id);
    EXPECT_EQ(row.type, scenario.uavs[i].type);
    ASSERT_FALSE(row.bars.empty()) << row.uav;
    EXPECT_NEAR(row.bars.front().start, chart.t0, 1e-9) << row.uav;
    EXPECT_NEAR(row.bars.back().end, data.end_time, 1e-9) << row.uav;
    for (std::size_t b = 0; b < row.bars.size(); ++b) {
      EXPECT_LT(row.bars[b].start, row.bars[b].end);
      if (b > 0) {
        EXPECT_NEAR(row.bars[b - 1].end, row.bars[b].start, 1e-9) << row.uav << " " << b;
      }
    }
    ASSERT_TRUE(row.charge.has_value());
    EXPECT_GE(row.charge->size(), 2u);
  }
  EXPECT_NEAR(chart.t1, data.end_time, 1e-9);
  EXPECT_FALSE(chart.markers.empty());
  EXPECT_EQ(chart.markers.front().second.rfind("v", 0), 0u);
}

TEST(TraceChart, InspectBarsForInspectedTasksLabelledByAction) {
  const model::Scenario scenario = small_scenario();
  const auto tasks = model::lower_tasks(scenario);
  std::istringstream in(small_trace());
  const viz::TraceData data = viz::parse_trace(in);
  const viz::GanttChart chart = viz::gantt_from_trace(scenario, data);
  std::map<std::string, std::string> action_of;
  std::set<std::string> inspect_tasks;
  for (const auto& t : tasks) {
    action_of[t.id] = t.action_id;
    if (t.kind == model::TaskKind::inspect) inspect_tasks.insert(t.id);
  }
  std::set<std::string> drawn;
  std::set<viz::BarKind> kinds;
  for (const auto& row : chart.rows) {
    for (const auto& bar : row.bars) {
      kinds.insert(bar.kind);
      if (bar.kind == viz::BarKind::inspect) {
        drawn.insert(bar.task);
        EXPECT_EQ(bar.label, action_of[bar.task]);
      }
    }
  }
  int done = 0;
  for (const auto& f : data.fates) {
    if (f.fate != "done" || !inspect_tasks.count(f.task)) continue;
    ++done;
    EXPECT_TRUE(drawn.count(f.task)) << f.task;
  }
  EXPECT_GT(done, 0);
  EXPECT_TRUE(kinds.count(viz::BarKind::travel));
}

TEST(TraceChart, SvgParsesAndIsDeterministic) {
  const viz::GanttChart chart = small_chart();
  const std::string svg = viz::render_gantt_svg(chart);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("class=\"marker\""), std::string::npos);
  EXPECT_EQ(svg, viz::render_gantt_svg(small_chart()));
  EXPECT_FALSE(viz::render_gantt_text(chart, 100).empty());
  if (std::getenv("LINECREW_WRITE_SAMPLES")) {
    std::ofstream(fs::path(LINECREW_SOURCE_DIR) / "docs" / "images" / "trace_gantt.svg",
                  std::ios::binary)
        << svg;
  }
}

TEST(TraceChart, RelaysAndSyncGroupsFromHandMadeTrace) {
  // M1/monitor, crew 1 relay: U1 monitors 0-3, U2 takes over at 3 (one sample late: 4).
  model::Scenario scenario = small_scenario();
  std::string text;
  auto state = [&](double t, const char* uav, const char* cmd, const char* task) {
    text += "{\"t\":" + std::to_string(t) + ",\"type\":\"state\",\"uav\":\"" + uav +
            "\",\"pos\":[0,0,10],\"charge\":100,\"landed\":false,\"bt\":\"running\",\"kind\":"
            "\"execute\"" +
            (task[0] ? std::string(",\"task\":\"") + task + "\"" : std::string()) +
            ",\"command\":\"" + cmd + "\"}\n";
  };
  const auto tasks = model::lower_tasks(scenario);
  const model::Task* relay = nullptr;
  for (const auto& t : tasks) {
    if (t.split == model::SplitPolicy::relay && t.crew_size >= 2) relay = &t;
  }
  ASSERT_NE(relay, nullptr) << "the generated scenario has no crew >= 2 monitor";
  const std::string a = scenario.uavs[0].id, b = scenario.uavs[1].id, c = scenario.uavs[2].id;
  for (int t = 0; t < 8; ++t) {
    state(t, a.c_str(), t < 4 ? "monitor" : "go_to", relay->id.c_str());
    state(t, b.c_str(), "monitor", relay->id.c_str());
    state(t, c.c_str(), t < 4 ? "hold" : "monitor", relay->id.c_str());
  }
  text += "{\"t\":8,\"type\":\"end\",\"summary\":{}}\n";
  std::istringstream in(text);
  const viz::GanttChart chart = viz::gantt_from_trace(scenario, in);
  const auto& ra = chart.rows[0].bars.front();
  const auto& rb = chart.rows[1].bars.front();
  const auto& rc = chart.rows[2].bars.back();
  EXPECT_TRUE(ra.relay_out);
  EXPECT_TRUE(rc.relay_in);
  EXPECT_FALSE(rb.relay_in || rb.relay_out);
  EXPECT_EQ(rc.slot, ra.slot);
  EXPECT_NE(rb.slot, ra.slot);
  EXPECT_FALSE(ra.sync_group.empty());
  EXPECT_EQ(ra.sync_group, rb.sync_group);
  EXPECT_TRUE(rc.sync_group.empty());
  EXPECT_NE(viz::render_gantt_svg(chart).find("class=\"handover\""), std::string::npos);
}

void expect_error(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  try {
    (void)viz::parse_trace(in);
    ADD_FAILURE() << "no error for " << text;
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), what);
  }
}

TEST(TraceChart, MalformedLinesNameTheLine) {
  const std::string ok = "{\"t\":0,\"type\":\"replan\",\"version\":1,\"triggers\":[\"initial\"]}\n";
  expect_error(ok + "\n{\"t\":1,\"type\":\"state\",\"pos\":[0,0,0]}\n", "line 3: /uav: missing");
  expect_error(ok + "not json\n", "line 2: /: not valid JSON");
  expect_error(ok + "[1,2]\n", "line 2: /: must be a JSON object");
  expect_error(ok + "{\"type\":\"state\"}\n", "line 2: /t: missing");
  expect_error(ok + "{\"t\":1}\n", "line 2: /type: missing");
  expect_error("{\"t\":1,\"type\":\"state\",\"uav\":\"U1\",\"pos\":[0,\"x\",0]}\n",
               "line 1: /pos/1: must be a finite number");
  expect_error("{\"t\":1,\"type\":\"replan\",\"version\":1,\"triggers\":[3]}\n",
               "line 1: /triggers/0: must be a string");
  expect_error("", "/: empty trace");
  // Every prefix of a real trace truncated mid-line fails cleanly or parses; never crashes.
  const std::string& trace = small_trace();
  for (std::size_t cut = 1; cut < 4000 && cut < trace.size(); cut += 37) {
    std::istringstream in(trace.substr(0, cut));
    try {
      (void)viz::gantt_from_trace(small_scenario(), in);
    } catch (const io::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("line ", 0), 0u) << e.what();
    }
  }
}

TEST(TraceChart, PathsFromTraceAreDecimated) {
  const model::Scenario scenario = small_scenario();
  std::istringstream in(small_trace());
  const viz::TraceData data = viz::parse_trace(in);
  const viz::MapOverlay overlay = viz::paths_from_trace(scenario, data);
  ASSERT_EQ(overlay.paths.size(), scenario.uavs.size());
  for (const auto& path : overlay.paths) {
    std::size_t samples = 0;
    for (const auto& s : data.states) samples += s.uav == path.uav;
    EXPECT_GE(path.points.size(), 2u) << path.uav;
    EXPECT_LT(path.points.size(), samples) << path.uav;
    for (std::size_t i = 1; i < path.points.size(); ++i) {
      EXPECT_GT((path.points[i] - path.points[i - 1]).norm(), 0.01);
    }
  }
  const std::string svg = viz::render_map_svg(scenario, overlay);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("class=\"path\""), std::string::npos);
}

class TraceCli : public testing::CliTest {
 protected:
  TraceCli() : CliTest("linecrew_trace_cli_") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    io::write_json_file(dir / "scenario.json", io::to_json(small_scenario()));
    std::ofstream(dir / "trace.jsonl", std::ios::binary) << small_trace();
  }
};

using testing::slurp;

TEST_F(TraceCli, GanttAndMapFromATrace) {
  ASSERT_EQ(
      run("gantt " + file("scenario.json") + " " + file("trace.jsonl") + " -o " + file("g.svg")), 0)
      << err;
  // The scenario goes through JSON; the picture equals the in-process one.
  EXPECT_EQ(slurp(dir / "g.svg"), viz::render_gantt_svg(small_chart()));
  ASSERT_EQ(run("gantt " + file("scenario.json") + " " + file("trace.jsonl") + " --text"), 0)
      << err;
  EXPECT_NE(out.find("Legend:"), std::string::npos);
  ASSERT_EQ(run("map " + file("scenario.json") + " --trace " + file("trace.jsonl") + " -o " +
                file("m.svg")),
            0)
      << err;
  const std::string svg = slurp(dir / "m.svg");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("class=\"path\""), std::string::npos);
}

TEST_F(TraceCli, BadTraceLineExitsTwoNamingTheLine) {
  std::ofstream(dir / "bad.jsonl") << "{\"t\":0,\"type\":\"state\",\"uav\":\"U1\"}\n";
  EXPECT_EQ(run("gantt " + file("scenario.json") + " " + file("bad.jsonl")), 2);
  EXPECT_NE(err.find("bad.jsonl: line 1: /pos: missing"), std::string::npos) << err;
  EXPECT_EQ(run("map " + file("scenario.json") + " --trace " + file("bad.jsonl")), 2);
  EXPECT_NE(err.find("line 1: /pos: missing"), std::string::npos) << err;
}

}  // namespace
}  // namespace linecrew
