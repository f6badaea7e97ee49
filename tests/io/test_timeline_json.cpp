// to_json_with_timeline: derived per-step data is added, and plan_from_json ignores it.
#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "linecrew/io/json.hpp"

namespace linecrew::io {
namespace {

using testing::data_dir;

TEST(TimelineJson, AddsDerivedDataThatReadingIgnores) {
  const model::Problem problem =
      model::make_problem(load_scenario(data_dir() / "scenarios" / "single_inspect.json"));
  const model::Plan plan = load_plan(data_dir() / "plans" / "single_inspect_plan.json");
  const nlohmann::json j = to_json_with_timeline(problem, plan);
  const auto& t = j.at("uavs").at(0).at("steps").at(0).at("timeline");
  EXPECT_DOUBLE_EQ(t.at("travel_distance").get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(t.at("travel_time").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t.at("arrival").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t.at("hover").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t.at("charge_at_arrival").get<double>(), 98.0);
  EXPECT_DOUBLE_EQ(t.at("charge_at_end").get<double>(), 93.0);
  for (const char* key : {"charge_at_start"}) EXPECT_TRUE(t.contains(key));
  EXPECT_EQ(plan_from_json(j), plan);
}

}  // namespace
}  // namespace linecrew::io
