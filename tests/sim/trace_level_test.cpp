// Trace levels: a compact trace is a fraction of the full one, says the same about the mission
// and stays readable by the trace readers.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/viz/trace_chart.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

class SimTraceLevel : public testing::SimAgentTest {};

TEST_P(SimTraceLevel, CompactTraceIsSmallerAndTellsTheSameMission) {
  const model::Scenario scenario = testing::sim_scenario(7, 5, 10);
  sim::SimConfig full = fast_config();
  sim::SimConfig compact = full;
  compact.trace_level = sim::TraceLevel::compact;
  sim::StringTraceSink full_trace, compact_trace;
  const auto a = sim::Simulator(scenario, {}, full, nullptr, &full_trace).run();
  const auto b = sim::Simulator(scenario, {}, compact, nullptr, &compact_trace).run();
  EXPECT_EQ(sim::to_json(a),
            sim::to_json(b));  // the level changes what is written, not what happens
  EXPECT_LT(compact_trace.text().size() * 3, full_trace.text().size());
  EXPECT_EQ(compact_trace.text().find("\"type\":\"beacon\""), std::string::npos);
  EXPECT_EQ(compact_trace.text().find("\"type\":\"planner_beacon\""), std::string::npos);
  EXPECT_NE(compact_trace.text().find("\"type\":\"state\""), std::string::npos);
  // Every task the full trace's chart shows as done, the compact one does too.
  std::istringstream full_in(full_trace.text()), compact_in(compact_trace.text());
  const auto full_chart = viz::gantt_from_trace(scenario, full_in);
  const auto compact_chart = viz::gantt_from_trace(scenario, compact_in);
  EXPECT_EQ(full_chart.rows.size(), compact_chart.rows.size());
  EXPECT_EQ(full_chart.markers, compact_chart.markers);
  EXPECT_EQ(sim::parse_trace_level("compact"), sim::TraceLevel::compact);
  EXPECT_EQ(sim::parse_trace_level("gzip"), std::nullopt);
}

/// The trace lines of one type, parsed.
std::vector<nlohmann::json> lines_of(const std::string& text, const std::string& type) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line);
    if (j.at("type") == type) out.push_back(std::move(j));
  }
  return out;
}

TEST_P(SimTraceLevel, WalkingWorkersAndPlanVersionsAreTraced) {
  model::Scenario scenario = testing::sim_scenario(7, 3, 6);
  ASSERT_FALSE(scenario.world.workers.empty());
  const std::string walker = scenario.world.workers.front().id;
  const model::Vec3 from = scenario.world.workers.front().position;
  const model::Vec3 to = from + model::Vec3(20, 0, 0);
  sim::EventTimeline events;
  events.events.push_back({5.0, sim::WorkerMove{walker, {to}, 2.0}});  // walks 5 s to 15 s
  for (const auto level : {sim::TraceLevel::full, sim::TraceLevel::compact}) {
    sim::SimConfig config = fast_config();
    config.trace_level = level;
    sim::StringTraceSink trace;
    sim::Simulator(scenario, events, config, nullptr, &trace).run();
    const auto workers = lines_of(trace.text(), "worker");
    // One line per state period (1 s) while walking, the last one where the walk ended.
    ASSERT_GE(workers.size(), 9u);
    ASSERT_LE(workers.size(), 12u);
    double last_t = 0.0;
    for (const auto& w : workers) {
      EXPECT_EQ(w.at("worker"), walker);
      EXPECT_GE(w.at("t").get<double>(), 5.0);
      EXPECT_LE(w.at("t").get<double>(), 17.0);
      last_t = w.at("t").get<double>();
    }
    EXPECT_GE(last_t, 15.0);
    const auto& end = workers.back().at("pos");
    EXPECT_NEAR(end[0].get<double>(), to.x(), 1e-3);
    EXPECT_NEAR(end[1].get<double>(), to.y(), 1e-3);
    // State lines carry the plan version of the queue each UAV holds.
    const auto states = lines_of(trace.text(), "state");
    ASSERT_FALSE(states.empty());
    std::uint64_t highest = 0;
    for (const auto& st : states)
      highest = std::max(highest, st.at("version").get<std::uint64_t>());
    EXPECT_GE(highest, 1u);
  }
}

LINECREW_SIM_BOTH_AGENTS(SimTraceLevel);

}  // namespace
}  // namespace linecrew
