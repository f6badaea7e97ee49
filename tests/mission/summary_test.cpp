// The end-of-run summary never prints a NaN or an infinity (issue 16): such a number is a
// defect, refused with the field named, not written as null / nan / inf.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "linecrew/mission/summary.hpp"

namespace linecrew {
namespace {

mission::Summary small_summary() {
  mission::Summary s;
  s.start_time = 0.0;
  s.end_time = s.mission_time = 120.0;
  s.energy_used = 42.0;
  mission::TaskReport task;
  task.task = "A1/wp0";
  task.fate = mission::TaskFate::done;
  task.finished_at = 100.0;
  s.tasks.push_back(task);
  mission::UavReport uav;
  uav.uav = "U1";
  uav.min_charge = 55.0;
  s.uavs.push_back(uav);
  return s;
}

void expect_refused(const mission::Summary& s, const std::string& field) {
  try {
    (void)mission::to_json(s);
    ADD_FAILURE() << "to_json accepted a non-finite " << field;
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)mission::format_summary(s), std::logic_error) << field;
}

TEST(MissionSummary, FiniteSummaryIsWritten) {
  const mission::Summary s = small_summary();
  const std::string json = mission::to_json(s).dump();
  EXPECT_EQ(json.find("null"), std::string::npos);
  EXPECT_NE(mission::format_summary(s).find("energy 42"), std::string::npos);
}

TEST(MissionSummary, NonFiniteNumbersAreRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  mission::Summary s = small_summary();
  s.energy_used = nan;
  expect_refused(s, "energy_used");
  s = small_summary();
  s.mission_time = inf;
  expect_refused(s, "mission_time");
  s = small_summary();
  s.uavs[0].min_charge = -inf;
  expect_refused(s, "min_charge of U1");
  s = small_summary();
  s.tasks[0].finished_at = nan;
  expect_refused(s, "finished_at of A1/wp0");
}

}  // namespace
}  // namespace linecrew
