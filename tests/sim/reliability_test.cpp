// Regression tests of the hostile campaign's simulator and mission-loop cases, one per case
// folder (tests/data/reliability/<case>, copied from the campaign).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "linecrew/io/json.hpp"
#include "linecrew/sim/events_json.hpp"
#include "sim/sim_support.hpp"

namespace linecrew {
namespace {

const std::string kCases = std::string(LINECREW_SOURCE_DIR) + "/tests/data/reliability/";

class SimReliability : public testing::SimAgentTest {};

/// Every line is one JSON object and times never go back.
std::vector<nlohmann::json> parse_trace(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  std::string line;
  double last = -std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    nlohmann::json j;
    EXPECT_NO_THROW(j = nlohmann::json::parse(line)) << "not JSON: " << line;
    if (!j.is_object()) continue;
    EXPECT_GE(j.value("t", last), last) << "out of time order: " << line;
    last = j.value("t", last);
    lines.push_back(std::move(j));
  }
  return lines;
}

/// Whether a null sits anywhere inside `j`.
bool has_null(const nlohmann::json& j) {
  if (j.is_null()) return true;
  if (j.is_structured()) {
    for (const auto& item : j) {
      if (has_null(item)) return true;
    }
  }
  return false;
}

int count_type(const std::vector<nlohmann::json>& lines, const std::string& type) {
  int n = 0;
  for (const auto& j : lines) n += j["type"] == type ? 1 : 0;
  return n;
}

// trace-corrupt-on-cancel: a cancel / update event closing open tasks kept its event line and
// wrote each closed task once, every line valid JSON.
TEST_P(SimReliability, TraceCorruptOnCancel) {
  const auto scenario = io::load_scenario(kCases + "trace-corrupt-on-cancel/two_uavs.json");
  for (const char* file : {"cancel.json", "update.json"}) {
    SCOPED_TRACE(file);
    const auto events = sim::load_events(kCases + "trace-corrupt-on-cancel/" + file, scenario);
    sim::StringTraceSink trace;
    sim::Simulator simulator(scenario, events, fast_config(), nullptr, &trace);
    const auto& summary = simulator.run();
    const auto lines = parse_trace(trace.text());
    EXPECT_EQ(count_type(lines, "event"), 1);
    std::map<std::string, int> closed;
    for (const auto& j : lines)
      if (j["type"] == "task") ++closed[j["task"].get<std::string>()];
    for (const auto& [task, n] : closed) EXPECT_EQ(n, 1) << task;
    EXPECT_GT(summary.tasks_cancelled, 0);
    EXPECT_EQ(count_type(lines, "end"), 1);
  }
}

// soft-crew-never-completes: a soft crew larger than its capable fleet is done when the slots
// the plan fills are done.
TEST_P(SimReliability, SoftCrewNeverCompletes) {
  const auto scenario = io::load_scenario(kCases + "soft-crew-never-completes/soft_crew.json");
  const auto summary = sim::simulate(scenario, {}, fast_config());
  EXPECT_FALSE(summary.timed_out);
  EXPECT_EQ(summary.tasks_failed, 0);
  EXPECT_EQ(summary.tasks_done, static_cast<int>(summary.tasks.size()));
  EXPECT_LT(summary.end_time, 600.0);
}

// fail-in-dropout-never-ends: a UAV failing during a drop-out does not keep the mission running
// to the time limit; the mission ends as it does when it fails with its link up.
TEST_P(SimReliability, FailInDropoutNeverEnds) {
  const std::string dir = kCases + "fail-in-dropout-never-ends/";
  const auto scenario = io::load_scenario(dir + "two_uavs.json");
  const auto in_dropout = sim::simulate(
      scenario, sim::load_events(dir + "fail_in_dropout.json", scenario), fast_config());
  const auto link_up = sim::simulate(
      scenario, sim::load_events(dir + "fail_no_dropout.json", scenario), fast_config());
  EXPECT_FALSE(in_dropout.timed_out);
  EXPECT_LT(in_dropout.end_time, 600.0);
  EXPECT_LT(link_up.end_time, 600.0);
  EXPECT_EQ(in_dropout.tasks_done + in_dropout.tasks_unassignable + in_dropout.tasks_failed,
            static_cast<int>(in_dropout.tasks.size()));
}

// The time limit stopping open work is always reported as such.
TEST_P(SimReliability, TimedOutWheneverTheCapStopsOpenWork) {
  const auto scenario = io::load_scenario(kCases + "fail-in-dropout-never-ends/two_uavs.json");
  sim::SimConfig config = fast_config();
  config.max_time = 20.0;
  const auto summary = sim::simulate(scenario, {}, config);
  EXPECT_TRUE(summary.timed_out);
  EXPECT_NEAR(summary.end_time - summary.start_time, 20.0, 1e-6);
  EXPECT_GT(summary.tasks_failed, 0);
}

// sim-hang-frozen-clock (the simulator's side): a dt that cannot advance the clock at the start
// time or the horizon is refused with a clear error instead of stepping forever.
TEST(SimReliabilityClock, SimHangFrozenClock) {
  // The loader refuses such a start time (its bound is 1e9, named by pointer); the simulator
  // must still refuse it when a program builds the scenario itself.
  const std::string file = kCases + "sim-hang-frozen-clock/start_1e16.json";
  try {
    io::load_scenario(file);
    ADD_FAILURE() << "the loader accepted start_time 1e16";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/start_time"), std::string::npos) << e.what();
  }
  nlohmann::json text = io::read_json_file(file);
  text["start_time"] = 0;
  model::Scenario at_1e16 = io::scenario_from_json(text);
  at_1e16.start_time = 1e16;
  const auto refused = [](model::Scenario scenario, double dt, double max_time) {
    sim::SimConfig config;
    config.dt = dt;
    config.max_time = max_time;
    try {
      sim::Simulator simulator(std::move(scenario), {}, config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(at_1e16, 0.1, 3600).find("lost in rounding"), std::string::npos);
  model::Scenario far_past = at_1e16;
  far_past.start_time = -1e308;
  EXPECT_NE(refused(far_past, 0.1, 3600).find("start_time -1e+308"), std::string::npos);
  model::Scenario at_zero = at_1e16;
  at_zero.start_time = 0;
  EXPECT_NE(refused(at_zero, 1e-300, 14400).find("dt 1e-300"), std::string::npos);
  EXPECT_NE(refused(at_zero, std::numeric_limits<double>::infinity(), 14400).find("dt inf"),
            std::string::npos);
  EXPECT_NE(refused(at_zero, std::numeric_limits<double>::quiet_NaN(), 14400), "");
  EXPECT_NE(refused(at_zero, 0.1, std::numeric_limits<double>::infinity()), "");
  EXPECT_EQ(refused(at_zero, 0.1, 14400), "");  // the ordinary case runs
  model::Scenario at_1e9 = at_zero;
  at_1e9.start_time = 1e9;  // the loader's largest start time still resolves a 0.1 s step
  EXPECT_EQ(refused(at_1e9, 0.1, 8 * 3600.0), "");
}

// extreme-numbers-svg-trace (a scenario built in code): the simulator holds it to the loader's
// bounds before anything reads it, naming the field, so no trace line can carry a null.
TEST(SimReliabilityNumbers, CodeBuiltScenarioOutOfBoundsIsRefusedByField) {
  const auto refusal = [](const model::Scenario& scenario) -> std::string {
    sim::SimConfig config = testing::fast_config();
    config.max_time = 600.0;  // bounded even if a bad value were accepted
    sim::StringTraceSink trace;
    try {
      sim::Simulator simulator(scenario, {}, config, nullptr, &trace);
      simulator.run();
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "accepted; trace has null: " +
           std::to_string(trace.text().find("null") != std::string::npos);
  };
  const model::Scenario base = testing::sim_scenario(7, 3, 6);
  ASSERT_EQ(refusal(base).rfind("accepted", 0), 0u);  // the unaltered scenario runs

  model::Scenario inf_speed = base;
  inf_speed.uavs[1].speed = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(inf_speed), "/uavs/1/speed: must be finite");

  model::Scenario nan_position = base;
  nan_position.uavs[2].start_position.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(nan_position), "/uavs/2/start_position/1: must be finite");

  model::Scenario far_station = base;
  far_station.world.stations[0].position.x() = 1e12;
  EXPECT_EQ(refusal(far_station), "/world/stations/0/position/0: must be <= 1e7");

  model::Scenario huge_capacity = base;
  huge_capacity.uavs[0].battery.capacity = 1e300;
  EXPECT_EQ(refusal(huge_capacity), "/uavs/0/battery/capacity: must be <= 1e9");

  model::Scenario nan_weight = base;
  nan_weight.weights.travel_distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(nan_weight), "/weights/travel_distance: must be finite");
}

// The trace writer never writes null: a non-finite number is a defect and says so.
TEST(SimReliabilityNumbers, TraceWriterRefusesNonFiniteNumbers) {
  EXPECT_THROW(sim::TraceLine(0.0, "state").field("charge", std::nan("")), std::logic_error);
  EXPECT_THROW(sim::TraceLine(0.0, "state").vec3("pos", 0.0, HUGE_VAL, 0.0), std::logic_error);
  EXPECT_THROW(sim::TraceLine(std::numeric_limits<double>::infinity(), "state"), std::logic_error);
  EXPECT_EQ(std::move(sim::TraceLine(1.5, "state").field("charge", -0.0)).finish(),
            R"({"t":1.5,"type":"state","charge":0})");
}

// No null in any trace line of ordinary missions (both agents, several generated scenarios and
// a checked-in one), every line valid JSON.
TEST_P(SimReliability, NoNullInAnyTraceLine) {
  std::vector<model::Scenario> scenarios = {testing::sim_scenario(1, 3, 8),
                                            testing::sim_scenario(2, 5, 12),
                                            testing::sim_scenario(3, 2, 5)};
  scenarios.push_back(
      io::load_scenario(std::string(LINECREW_SOURCE_DIR) + "/tests/dds/data/demo3_scenario.json"));
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    SCOPED_TRACE(k);
    sim::StringTraceSink trace;
    sim::Simulator simulator(scenarios[k], {}, fast_config(), nullptr, &trace);
    simulator.run();
    const auto lines = parse_trace(trace.text());
    EXPECT_GT(lines.size(), 10u);
    for (const auto& line : lines) EXPECT_FALSE(has_null(line)) << line.dump();
  }
}

LINECREW_SIM_BOTH_AGENTS(SimReliability);

}  // namespace
}  // namespace linecrew
