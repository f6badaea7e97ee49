// Trace levels: a compact trace is a fraction of the full one, says the same about the mission
// and stays readable by the trace readers.
#include <gtest/gtest.h>

#include <sstream>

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

LINECREW_SIM_BOTH_AGENTS(SimTraceLevel);

}  // namespace
}  // namespace linecrew
