// The replay page's data and embedding: tracks that reproduce the trace within the stated
// tolerances, the budget, the event log, plans, and escaping of everything that enters the page.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"
#include "linecrew/sim/simulator.hpp"
#include "linecrew/viz/html_viewer.hpp"
#include "linecrew/viz/viewer_data.hpp"
#include "support/cli_runner.hpp"
#include "support/fixtures.hpp"

namespace linecrew {
namespace {

using nlohmann::json;

/// A simulated mission of the shared small scenario, with a crew request and faults.
const std::string& mission_trace() {
  static const std::string text = [] {
    sim::EventTimeline events;
    events.events.push_back({20.0, sim::CommDropout{"U2", 40.0}});
    events.events.push_back({30.0, sim::BatteryDrop{"U1", 300.0}});
    sim::SimConfig config;
    sim::StringTraceSink trace;
    sim::Simulator simulator(testing::small_scenario(), events, config, nullptr, &trace);
    simulator.run();
    return trace.text();
  }();
  return text;
}

viz::TraceData mission_data() {
  std::istringstream in(mission_trace());
  return viz::parse_trace(in);
}

/// Linear interpolation of a flat track [t, v0..v(d-1), ...] at t, value `k`.
double at(const json& flat, std::size_t stride, double t, std::size_t k) {
  const std::size_t n = flat.size() / stride;
  std::size_t i = 0;
  while (i + 1 < n && flat[(i + 1) * stride].get<double>() <= t) ++i;
  const double ta = flat[i * stride].get<double>();
  const double va = flat[i * stride + 1 + k].get<double>();
  if (i + 1 >= n || t <= ta) return va;
  const double tb = flat[(i + 1) * stride].get<double>();
  const double vb = flat[(i + 1) * stride + 1 + k].get<double>();
  return va + (vb - va) * (t - ta) / (tb - ta);
}

/// The value of a step track [t, value, ...] at t.
json step_at(const json& flat, double t) {
  json value = flat[1];
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) {
    if (flat[i].get<double>() <= t) value = flat[i + 1];
  }
  return value;
}

const json& uav(const json& data, const std::string& id) {
  for (const auto& u : data["uavs"]) {
    if (u["id"] == id) return u;
  }
  throw std::runtime_error("no UAV " + id);
}

TEST(ViewerData, TracksReproduceEveryStateSampleWithinTheStatedTolerance) {
  const model::Scenario scenario = testing::small_scenario();
  const viz::TraceData trace = mission_data();
  const json data = viz::viewer_data(scenario, trace);
  const double ptol = data["decimation"]["position_tolerance"].get<double>();
  const double ctol = data["decimation"]["charge_tolerance"].get<double>();
  EXPECT_EQ(ptol, 0.05);
  std::size_t kept = 0;
  for (const auto& u : data["uavs"]) kept += u["pos"].size() / 4 + u["charge"].size() / 2;
  EXPECT_EQ(data["decimation"]["kept_points"].get<std::size_t>(), kept);
  EXPECT_LT(kept, trace.states.size() / 4) << "straight legs and flat charges compress";
  for (const auto& s : trace.states) {
    const json& u = uav(data, s.uav);
    for (std::size_t k = 0; k < 3; ++k) {
      // Tolerance, plus the 1 cm rounding of stored values.
      EXPECT_NEAR(at(u["pos"], 4, s.t, k), s.pos[static_cast<Eigen::Index>(k)], ptol + 0.0051)
          << s.uav << " t=" << s.t << " axis " << k;
    }
    EXPECT_NEAR(at(u["charge"], 2, s.t, 0), s.charge, ctol * 1000 + 0.0051)
        << s.uav << " t=" << s.t;
    EXPECT_EQ(step_at(u["task"], s.t), s.task) << s.uav << " t=" << s.t;
    EXPECT_EQ(step_at(u["tree"], s.t), s.bt) << s.uav << " t=" << s.t;
  }
}

TEST(ViewerData, StatesFollowTheExecutionChartAndTheAgent) {
  const json data = viz::viewer_data(testing::small_scenario(), mission_data());
  const std::vector<std::string> states = data["states"];
  EXPECT_EQ(states, (std::vector<std::string>{"flying", "working", "hovering", "landed", "charging",
                                              "emergency", "failed"}));
  const viz::TraceData trace = mission_data();
  std::set<std::string> seen;
  for (const auto& s : trace.states) {
    const std::string state = states[step_at(uav(data, s.uav)["state"], s.t).get<std::size_t>()];
    seen.insert(state);
    if (s.bt == "emergency") {
      EXPECT_EQ(state, "emergency") << s.t;
    }
    if (s.bt != "emergency" && (s.command == "take_image" || s.command == "monitor")) {
      EXPECT_EQ(state, "working") << s.t;
    }
    if (s.bt != "emergency" && s.command == "land_and_charge" && s.landed) {
      EXPECT_EQ(state, "charging") << s.t;
    }
  }
  for (const char* expected : {"flying", "working", "charging", "emergency"}) {
    EXPECT_TRUE(seen.count(expected)) << expected;
  }
  // U2's long drop-out: it is lost and back, and its link track says so.
  const json& link = uav(data, "U2")["link"];
  EXPECT_EQ(step_at(link, 10.0), "ok");
  EXPECT_EQ(step_at(link, 39.0), "lost");
  EXPECT_EQ(step_at(link, trace.end_time), "ok");
  EXPECT_FALSE(uav(data, "U1")["version"].empty());
}

TEST(ViewerData, EventLogHoldsFaultsReplansWithTriggersAndTaskFatesInTimeOrder) {
  const viz::TraceData trace = mission_data();
  const json data = viz::viewer_data(testing::small_scenario(), trace);
  const json& events = data["events"];
  std::map<std::string, int> by_category;
  double last = -1e300;
  for (const auto& e : events) {
    ASSERT_EQ(e.size(), 4u);
    EXPECT_GE(e[0].get<double>(), last);
    last = e[0].get<double>();
    ++by_category[e[1].get<std::string>()];
  }
  EXPECT_EQ(by_category["replan"], static_cast<int>(trace.replans.size()));
  EXPECT_EQ(by_category["task"], static_cast<int>(trace.fates.size()));
  EXPECT_EQ(by_category["end"], 1);
  auto has = [&](const std::string& text) {
    return std::any_of(events.begin(), events.end(), [&](const json& e) {
      return e[3].get<std::string>().find(text) != std::string::npos;
    });
  };
  EXPECT_TRUE(has("replan v1 (initial)"));
  EXPECT_TRUE(has("fault injected: comm_dropout U2"));
  EXPECT_TRUE(has("fault injected: battery_drop U1"));
  EXPECT_TRUE(has("U2 lost"));
  EXPECT_TRUE(has("uav_lost"));  // the replan that followed names its trigger
  EXPECT_TRUE(has("task A1/wp0 done"));
  // What the trace lacks is said, not invented.
  const std::vector<std::string> missing = data["missing"];
  EXPECT_TRUE(std::any_of(missing.begin(), missing.end(), [](const std::string& m) {
    return m.find("worker positions") != std::string::npos;
  }));
}

TEST(ViewerData, AboveTheBudgetTolerancesDoubleUntilThePointsFit) {
  const model::Scenario scenario = testing::small_scenario();
  const viz::TraceData trace = mission_data();
  viz::ViewerOptions options;
  const json fine = viz::viewer_data(scenario, trace, options);
  options.max_points = fine["decimation"]["kept_points"].get<std::size_t>() / 2;
  const json coarse = viz::viewer_data(scenario, trace, options);
  EXPECT_LE(coarse["decimation"]["kept_points"].get<std::size_t>(), options.max_points);
  const double ptol = coarse["decimation"]["position_tolerance"].get<double>();
  EXPECT_GT(ptol, 0.05);
  EXPECT_EQ(std::fmod(std::log2(ptol / 0.05), 1.0), 0.0) << "a power of two of the base";
  for (const auto& s : trace.states) {
    const json& u = uav(coarse, s.uav);
    EXPECT_NEAR(at(u["pos"], 4, s.t, 0), s.pos.x(), ptol + 0.0051);
  }
}

TEST(ViewerData, WorkerRecordsMoveWorkersAndActiveNodesAreShown) {
  const std::string text =
      "{\"t\":0,\"type\":\"state\",\"uav\":\"U1\",\"pos\":[0,0,0],\"charge\":1000,\"landed\":true,"
      "\"bt\":\"running\",\"kind\":\"execute\",\"task\":\"A1/wp0\",\"command\":\"go_to\","
      "\"active\":\"Mission/Execute/GoTo\"}\n"
      "{\"t\":0,\"type\":\"worker\",\"worker\":\"W1\",\"pos\":[0,100,0]}\n"
      "{\"t\":10,\"type\":\"worker\",\"worker\":\"W1\",\"pos\":[10,100,0]}\n"
      "{\"t\":10,\"type\":\"state\",\"uav\":\"U1\",\"pos\":[100,0,0],\"charge\":990,\"landed\":"
      "false,"
      "\"bt\":\"running\",\"kind\":\"execute\",\"task\":\"A1/wp0\",\"command\":\"take_image\","
      "\"active\":\"Mission/Execute/TakeImage\"}\n"
      "{\"t\":11,\"type\":\"end\"}\n";
  std::istringstream in(text);
  const json data = viz::viewer_data(testing::small_scenario(), viz::parse_trace(in));
  EXPECT_NEAR(at(data["workers"][0]["pos"], 4, 5.0, 0), 5.0, 1e-9);
  EXPECT_EQ(step_at(uav(data, "U1")["active"], 10.0), "Mission/Execute/TakeImage");
  const std::vector<std::string> missing = data["missing"];
  for (const auto& m : missing) {
    EXPECT_EQ(m.find("worker positions"), std::string::npos);
    EXPECT_EQ(m.find("active"), std::string::npos);
  }
}

TEST(ViewerData, PlansGiveThePlannedTimeline) {
  const model::Problem problem = model::make_problem(testing::small_scenario());
  model::Plan plan = testing::small_plan(problem);
  plan.unassignable.push_back({"A9/x", model::UnassignableReason::no_capable_uav, "nobody"});
  const json data = viz::viewer_data(problem, plan);
  EXPECT_EQ(data["source"], "plan");
  const json& u1 = uav(data, "U1");
  const auto& first = plan.uavs[0].steps[0];
  // At the first step's start U1 is at A1/wp0's place, working, with that task.
  EXPECT_NEAR(at(u1["pos"], 4, first.start + 0.5, 0), 50.0, 1e-6);
  EXPECT_EQ(data["states"][step_at(u1["state"], first.start + 0.5).get<std::size_t>()], "working");
  EXPECT_EQ(step_at(u1["task"], first.start + 0.5), "A1/wp0");
  EXPECT_EQ(step_at(u1["version"], 0.0), plan.version);
  const json& events = data["events"];
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const json& e) {
    return e[3].get<std::string>().find("task A9/x unassignable (no_capable_uav): nobody") !=
           std::string::npos;
  }));
  EXPECT_TRUE(data["missing"].empty());
}

TEST(ViewerData, SameInputSameBytes) {
  const model::Scenario scenario = testing::small_scenario();
  EXPECT_EQ(viz::render_viewer_html(scenario, mission_data()),
            viz::render_viewer_html(scenario, mission_data()));
}

TEST(ViewerEmbedding, ScriptSafeJsonCannotCloseTheElementAndParsesBack) {
  const std::vector<std::string> hostile = {"</script>",
                                            "</SCRIPT >",
                                            "<!-- x",
                                            "<script>alert(1)</script>",
                                            "a&b>c<d",
                                            "\xE2\x80\xA8 line \xE2\x80\xA9",
                                            "quote \" back \\ slash",
                                            std::string("nul\0x", 5),
                                            "\x1b[31m",
                                            "caf\xC3\xA9 \xF0\x9F\x9A\x81"};
  for (const auto& text : hostile) {
    const json value = {{"id", text}, {text, json::array({text, 1.5})}};
    const std::string safe = viz::script_safe_json(value);
    for (const char c : safe) {
      EXPECT_NE(c, '<') << text;
      EXPECT_NE(c, '>') << text;
      EXPECT_NE(c, '&') << text;
    }
    EXPECT_EQ(safe.find("\xE2\x80\xA8"), std::string::npos);
    EXPECT_EQ(safe.find("\xE2\x80\xA9"), std::string::npos);
    EXPECT_EQ(json::parse(safe), value) << text;
  }
  // Bytes that are not UTF-8 cannot reach the page as they are.
  const std::string safe = viz::script_safe_json(json{{"id", std::string("bad \xFF\xFE byte")}});
  EXPECT_EQ(json::parse(safe)["id"], "bad \xEF\xBF\xBD\xEF\xBF\xBD byte");
}

/// The page's data element, parsed back.
json embedded_data(const std::string& page) {
  const std::string open = "<script id=\"lc-data\" type=\"application/json\">";
  const auto begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = page.find("</script>", begin);
  return json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewerEmbedding, HostileIdsStayDataAndThePageStaysSelfContained) {
  model::Scenario scenario = testing::small_scenario();
  const std::string evil = "</script><script>alert('x')</script><!--";
  scenario.name = "<title>" + evil;
  std::string trace = mission_trace();
  for (auto at = trace.find("\"U1\""); at != std::string::npos; at = trace.find("\"U1\"", at)) {
    const std::string id = json(evil + "U1").dump();
    trace.replace(at, 4, id);
    at += id.size();
  }
  scenario.uavs[0].id = evil + "U1";
  std::istringstream in(trace);
  const std::string page = viz::render_viewer_html(scenario, viz::parse_trace(in));
  // Exactly the page's own elements: two scripts, one style, one title; no markup from ids.
  EXPECT_EQ(count(page, "</script"), 2u);
  EXPECT_EQ(count(page, "<script"), 2u);
  EXPECT_EQ(count(page, "</title>"), 1u);
  EXPECT_EQ(count(page, "<!--"), 0u);
  EXPECT_NE(page.find("<title>&lt;title&gt;&lt;/script&gt;"), std::string::npos);
  const json data = embedded_data(page);
  EXPECT_EQ(data["title"], scenario.name);
  EXPECT_EQ(data["uavs"][0]["id"], evil + "U1");
  // No network: nothing is loaded from anywhere (the SVG namespace is a name, not a request).
  std::string rest = page;
  for (const char* ns : {"http://www.w3.org/2000/svg"}) {
    for (auto at = rest.find(ns); at != std::string::npos; at = rest.find(ns)) rest.erase(at, 26);
  }
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  EXPECT_EQ(rest.find("https:"), std::string::npos);
  EXPECT_EQ(rest.find("<link"), std::string::npos);
  EXPECT_EQ(rest.find(" src="), std::string::npos);
}

TEST(ViewerEmbedding, ThePagesOwnSourcesAreInlined) {
  const std::string page = viz::render_viewer_html(testing::small_scenario(), mission_data());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("LC.Player = class"), std::string::npos);  // player.js
  EXPECT_NE(page.find(".lc-main {"), std::string::npos);         // viewer.css
  EXPECT_EQ(page.find("/*lc:"), std::string::npos) << "every marker filled";
  EXPECT_EQ(page.find("<!--lc:"), std::string::npos);
  const json data = embedded_data(page);
  EXPECT_EQ(data["format"], viz::kViewerFormat);
  EXPECT_EQ(data["version"], viz::kViewerFormatVersion);
  EXPECT_EQ(data["map"]["svg"].get<std::string>().rfind("<svg", 0), 0u);
  EXPECT_EQ(data["gantt"]["svg"].get<std::string>().rfind("<svg", 0), 0u);
}

class ViewCli : public testing::CliTest {
 protected:
  ViewCli() : CliTest("linecrew-view-") {}
};

TEST_F(ViewCli, WritesTheReplayPageOfATraceAndOfAPlan) {
  const model::Problem problem = model::make_problem(testing::small_scenario());
  {
    std::ofstream(dir / "s.json") << io::to_json(problem.scenario).dump();
    std::ofstream(dir / "t.jsonl") << mission_trace();
    std::ofstream(dir / "p.json") << io::to_json(testing::small_plan(problem)).dump();
  }
  ASSERT_EQ(run("view " + file("s.json") + " " + file("t.jsonl") + " -o " + file("t.html")), 0)
      << err;
  EXPECT_EQ(embedded_data(testing::slurp(dir / "t.html"))["source"], "trace");
  ASSERT_EQ(run("view " + file("s.json") + " " + file("p.json") + " -o " + file("p.html")), 0)
      << err;
  EXPECT_EQ(embedded_data(testing::slurp(dir / "p.html"))["source"], "plan");
  ASSERT_EQ(run("view " + file("s.json") + " " + file("p.json") + " -o -"), 0) << err;
  EXPECT_EQ(out, testing::slurp(dir / "p.html"));
}

TEST_F(ViewCli, BadTraceLinesAndBadOutputsExitTwo) {
  const model::Problem problem = model::make_problem(testing::small_scenario());
  std::ofstream(dir / "s.json") << io::to_json(problem.scenario).dump();
  std::ofstream(dir / "t.jsonl") << "{\"t\":0,\"type\":\"state\",\"uav\":\"U1\"}\n";
  EXPECT_EQ(run("view " + file("s.json") + " " + file("t.jsonl") + " -o " + file("t.html")), 2);
  EXPECT_NE(err.find("t.jsonl: line 1: /pos: missing"), std::string::npos) << err;
  std::ofstream(dir / "t.jsonl") << mission_trace();
  EXPECT_EQ(run("view " + file("s.json") + " " + file("t.jsonl") + " -o " + file("no/such/x.html")),
            2);
  EXPECT_NE(err.find("x.html"), std::string::npos) << err;
}

}  // namespace
}  // namespace linecrew
