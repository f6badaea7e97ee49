#include <gtest/gtest.h>

#include <limits>

#include "linecrew/battery/battery_model.hpp"
#include "support/fixtures.hpp"

namespace linecrew {
namespace {

TEST(ConstantRateBattery, RatesTimesSeconds) {
  model::Uav uav;
  uav.battery = {200, 20, 2.0, 1.5, 3.0, 30, 4.0};
  const battery::ConstantRateBattery b;
  EXPECT_DOUBLE_EQ(b.travel_energy(uav, 10), 20);
  EXPECT_DOUBLE_EQ(b.hover_energy(uav, 10), 15);
  EXPECT_DOUBLE_EQ(b.work_energy(uav, 10), 30);
  EXPECT_DOUBLE_EQ(b.work_seconds_for(uav, 30), 10);
  EXPECT_DOUBLE_EQ(b.hover_seconds_for(uav, 15), 10);
}

TEST(ConstantRateBattery, RechargeIsFixedPlusMissingOverRate) {
  model::Uav uav;
  uav.battery = {200, 20, 1, 1, 1, 30, 4.0};
  const battery::ConstantRateBattery b;
  EXPECT_DOUBLE_EQ(b.recharge_duration(uav, 120), 30 + 80 / 4.0);
  EXPECT_DOUBLE_EQ(b.recharge_duration(uav, 200), 30);  // full: fixed part only
  uav.battery.recharge_fixed_time = 0;
  EXPECT_DOUBLE_EQ(b.recharge_duration(uav, 200), 0);
}

// The planners skip insertions by this bound (docs/planner.md, runs): a recharge starting
// with more charge is shorter by at most that much per unit, at any charge (the fixed part is
// spent at any charge, so starting full saves only the missing part), and exactly that much
// while charge is missing.
TEST(ConstantRateBattery, RechargeShortensAtMostOneOverRatePerUnitOfCharge) {
  model::Uav uav;
  uav.battery = {200, 20, 1, 1, 1, 30, 4.0};
  const battery::ConstantRateBattery b;
  const double per_charge = b.recharge_seconds_per_charge(uav);
  EXPECT_DOUBLE_EQ(per_charge, 1 / 4.0);
  for (const double charge : {0.0, 20.0, 120.0, 190.0, 200.0}) {
    for (const double more : {0.5, 10.0, 80.0, 300.0}) {
      const double saved =
          b.recharge_duration(uav, charge) - b.recharge_duration(uav, charge + more);
      EXPECT_LE(saved, per_charge * more + 1e-12) << charge << " + " << more;
      if (charge + more <= 200.0) {
        EXPECT_NEAR(saved, per_charge * more, 1e-12) << charge << " + " << more;
      }
    }
  }
}

// A model of the user's own that does not say keeps the interface's default: no bound.
TEST(BatteryModel, NoRechargeBoundUnlessTheModelGivesOne) {
  struct Flat final : battery::BatteryModel {
    double travel_energy(const model::Uav&, double s) const override { return s; }
    double hover_energy(const model::Uav&, double s) const override { return s; }
    double work_energy(const model::Uav&, double s) const override { return s; }
    double recharge_duration(const model::Uav&, double) const override { return 60.0; }
    double work_seconds_for(const model::Uav&, double e) const override { return e; }
    double hover_seconds_for(const model::Uav&, double e) const override { return e; }
  };
  const Flat flat;
  EXPECT_EQ(flat.recharge_seconds_per_charge(model::Uav{}),
            std::numeric_limits<double>::infinity());
}

TEST(Timeline, HandComputedSmallPlan) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto plan = testing::small_plan(problem);
  const auto timelines = check::derive_timeline(problem, plan);
  ASSERT_EQ(timelines.size(), 2u);
  const auto& t = timelines[0].steps;
  // U1 leaves the station just in time: 50 m at 10 m/s.
  EXPECT_DOUBLE_EQ(plan.uavs[0].steps[0].start, 5.0);
  EXPECT_DOUBLE_EQ(t[0].departure, 0.0);
  EXPECT_DOUBLE_EQ(t[0].charge_at_end, 1000 - 5 - 10);
  EXPECT_DOUBLE_EQ(plan.uavs[0].steps[1].start, 16.0);
  EXPECT_DOUBLE_EQ(t[1].charge_at_end, 985 - 1 - 10);
  // Pick at the depot: 40 m, then 5 s of handling while hovering.
  EXPECT_DOUBLE_EQ(plan.uavs[0].steps[2].start, 30.0);
  EXPECT_DOUBLE_EQ(plan.uavs[0].steps[2].end, 35.0);
  EXPECT_DOUBLE_EQ(t[2].charge_at_end, 974 - 4 - 5);
  EXPECT_EQ(t[2].tool_after, std::optional<std::string>("wrench"));
  // Deliver hands the tool over.
  EXPECT_EQ(t[3].tool_before, std::optional<std::string>("wrench"));
  EXPECT_FALSE(t[3].tool_after.has_value());
  // U2 waits landed at the station until the coalition start, then flies there.
  const auto& u2 = timelines[1].steps[0];
  EXPECT_NEAR(u2.hover, 0.0, 1e-9);
  EXPECT_NEAR(u2.charge_at_start, 1000 - u2.travel_time, 1e-9);
  EXPECT_NEAR(u2.departure, u2.start - u2.travel_time, 1e-9);
  EXPECT_GT(u2.departure, 40.0);
  // U1 is the later member: it arrives exactly at the common start.
  EXPECT_NEAR(t[4].hover, 0.0, 1e-9);
  EXPECT_NEAR(t[4].charge_at_start, t[3].charge_at_end - 0.5, 1e-9);
}

}  // namespace
}  // namespace linecrew
