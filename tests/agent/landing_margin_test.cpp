// The landing-margin arithmetic: margins, reach, and walks along a queue (with detours).
#include "linecrew/agent/landing_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "linecrew/util/rng.hpp"

#include "agent/agent_support.hpp"

namespace linecrew::agent {
namespace {

using namespace test;  // NOLINT: queue builders

/// Speed 5 m/s; travel 1, hover 0.5, work 2 per second; reserve 10; one station at the origin.
LandingMargin margin_model() {
  model::Uav uav;
  uav.id = "U1";
  uav.speed = 5.0;
  uav.battery.capacity = 200.0;
  uav.battery.reserve = 10.0;
  uav.battery.travel_rate = 1.0;
  uav.battery.hover_rate = 0.5;
  uav.battery.work_rate = 2.0;
  return LandingMargin(uav, {{"S1", Vec3(0, 0, 0)}, {"S2", Vec3(500, 0, 0)}}, 4.0);
}

MarginState airborne_at(Vec3 at, double charge, double time = 0.0) {
  MarginState s;
  s.position = at;
  s.charge = charge;
  s.time = time;
  return s;
}

TEST(LandingMargin, MarginIsWhatIsLeftAfterReserveAndTheFlightToTheNearestStation) {
  const LandingMargin m = margin_model();
  EXPECT_EQ(m.nearest_station(Vec3(100, 0, 0))->first, "S1");
  EXPECT_EQ(m.nearest_station(Vec3(400, 0, 0))->first, "S2");
  EXPECT_DOUBLE_EQ(m.landing_energy(Vec3(100, 0, 0)), 20.0);  // 100 m at 5 m/s, rate 1
  EXPECT_DOUBLE_EQ(m.margin(Vec3(100, 0, 0), 50.0), 20.0);    // 50 - 10 - 20
  EXPECT_LT(m.margin(Vec3(100, 0, 0), 25.0), 0.0);
}

// nearest_station remembers its last answer: asking again, from elsewhere, after a tie or on a
// copy (whose answer must point into the copy's own stations) still gives the nearest.
TEST(LandingMargin, NearestStationStaysRightWhenAskedAgainAndOnCopies) {
  const LandingMargin m = margin_model();
  EXPECT_EQ(m.nearest_station(Vec3(400, 0, 0))->first, "S2");
  EXPECT_EQ(m.nearest_station(Vec3(400, 0, 0))->first, "S2");
  EXPECT_EQ(m.nearest_station(Vec3(100, 0, 0))->first, "S1");
  EXPECT_EQ(m.nearest_station(Vec3(250, 0, 0))->first, "S1");  // a tie goes to the first listed
  EXPECT_EQ(m.nearest_station(Vec3(250.001, 0, 0))->first, "S2");
  const LandingMargin copy = m;
  const StationPlace* on_copy = copy.nearest_station(Vec3(250.001, 0, 0));
  ASSERT_NE(on_copy, nullptr);
  EXPECT_EQ(on_copy->first, "S2");
  EXPECT_NE(on_copy, m.nearest_station(Vec3(250.001, 0, 0)));  // each answers from its own list
  const LandingMargin none(m.uav(), {}, 4.0);
  EXPECT_EQ(none.nearest_station(Vec3(0, 0, 0)), nullptr);
}

/// The first-listed minimum of model::distance: what nearest_station must answer.
std::size_t nearest_by_distance(const std::vector<StationPlace>& stations, const Vec3& at) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < stations.size(); ++i) {
    if (model::distance(at, stations[i].second) < model::distance(at, stations[best].second)) {
      best = i;
    }
  }
  return best;
}

/// `n` stations "S<i>" at random within ±`half` m (0–50 m up); with `ties`, each one twice
/// (a "T<i>" at the same place).
std::vector<StationPlace> random_stations(util::Rng& rng, int n, double half, bool ties) {
  std::vector<StationPlace> stations;
  for (int i = 0; i < n; ++i) {
    const Vec3 p(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0, 50));
    // (append, not operator+: GCC 12 emits a false -Wrestrict for the latter)
    stations.emplace_back(std::string("S").append(std::to_string(i)), p);
    if (ties) stations.emplace_back(std::string("T").append(std::to_string(i)), p);
  }
  return stations;
}

// The scan compares squared distances and takes roots only for a candidate: it must pick the
// same station as the first-listed minimum of model::distance, ties and near-ties included.
TEST(LandingMargin, NearestStationIsTheFirstListedMinimumOfTheDistance) {
  util::Rng rng(7);
  for (int round = 0; round < 200; ++round) {
    const int n = 1 + static_cast<int>(rng.uniform(0.0, 8.0));
    const std::vector<StationPlace> stations = random_stations(rng, n, 3000, round % 3 == 0);
    const LandingMargin m(margin_model().uav(), stations, 4.0);
    for (int k = 0; k < 20; ++k) {
      Vec3 at(rng.uniform(-3000, 3000), rng.uniform(-3000, 3000), rng.uniform(0, 50));
      if (k % 4 == 0) {  // halfway between two stations: equal or nearly equal distances
        at = 0.5 * (stations.front().second + stations.back().second);
      }
      ASSERT_EQ(m.nearest_station(at)->first, stations[nearest_by_distance(stations, at)].first)
          << round << "/" << k;
    }
  }
}

// nearest_station reuses its last scan while the UAV stays close to where it was made: asked
// along flights of small steps, and across the bisector of two stations in steps down to 1e-9
// m, it must still give the first-listed minimum of the distance at every point.
TEST(LandingMargin, NearestStationStaysExactAlongFlightsOfSmallSteps) {
  util::Rng rng(11);
  for (int round = 0; round < 100; ++round) {
    const int n = 2 + static_cast<int>(rng.uniform(0.0, 7.0));
    const std::vector<StationPlace> stations = random_stations(rng, n, 2000, round % 4 == 0);
    const LandingMargin m(margin_model().uav(), stations, 4.0);
    const auto check = [&](const Vec3& at, int k) {
      ASSERT_EQ(m.nearest_station(at)->first, stations[nearest_by_distance(stations, at)].first)
          << round << "/" << k;
    };
    Vec3 at(rng.uniform(-2000, 2000), rng.uniform(-2000, 2000), rng.uniform(0, 50));
    const Vec3 to(rng.uniform(-2000, 2000), rng.uniform(-2000, 2000), rng.uniform(0, 50));
    for (int k = 0; k < 300; ++k) {
      at += (to - at).normalized() * rng.uniform(0.0, 25.0);
      check(at, k);
    }
    const Vec3 a = stations.front().second;
    const Vec3 b = stations.back().second;
    const Vec3 mid = 0.5 * (a + b);
    const Vec3 across = (b - a).normalized();
    for (int k = -40; k <= 40; ++k) check(mid + across * (0.05 * k), k);
    for (const double t : {-1e-6, -1e-9, 0.0, 1e-9, 1e-6, -1e-9, 1e-6}) check(mid + across * t, 0);
  }
}

TEST(LandingMargin, OutOfReachKeepsOneSecondOfHoverToSpare) {
  const LandingMargin m = margin_model();
  EXPECT_FALSE(m.out_of_reach(Vec3(100, 0, 0), 20.6, Vec3(0, 0, 0)));  // 20 + 0.5 covered
  EXPECT_TRUE(m.out_of_reach(Vec3(100, 0, 0), 20.4, Vec3(0, 0, 0)));
}

TEST(LandingMargin, WalkCountsTravelHoverWorkAndTheFinalLanding) {
  const LandingMargin m = margin_model();
  // From the station, airborne at t=0: 100 m (20 s, 20), hover until 30 (10 s, 5), 10 s of work
  // (20), then back to S1 (20) above reserve 10: 100 - 65 - 10 = 25.
  const std::vector<QueuedStep> steps = {inspect("T1", Vec3(100, 0, 0), 30.0, 10.0)};
  const MarginWalk walk = m.walk(airborne_at(Vec3(0, 0, 0), 100.0), steps);
  EXPECT_NEAR(walk.slack, 25.0, 1e-9);
  EXPECT_DOUBLE_EQ(walk.lateness, 0.0);
  // Landed, it leaves just in time: no hover.
  MarginState landed = airborne_at(Vec3(0, 0, 0), 100.0);
  landed.landed = true;
  EXPECT_NEAR(m.walk(landed, steps).slack, 30.0, 1e-9);
  // Half the work already done.
  MarginState working = airborne_at(Vec3(100, 0, 0), 60.0, 35.0);
  working.work_done = 5.0;
  EXPECT_NEAR(m.walk(working, steps).slack, 60.0 - 10.0 - 20.0 - 10.0, 1e-9);
}

TEST(LandingMargin, WalkStopsAtTheArrivalAtTheNextRecharge) {
  const LandingMargin m = margin_model();
  const std::vector<QueuedStep> steps = {
      inspect("T1", Vec3(100, 0, 0), 20.0, 10.0),
      simple(StepKind::recharge, "S1", Vec3(0, 0, 0), 50.0, 200.0),
      inspect("T2", Vec3(5000, 0, 0), 300.0, 10.0)};  // after the recharge: not walked
  // 100 - 20 (there) - 20 (work) - 20 (back) = 40 at the recharge: slack 30.
  EXPECT_NEAR(m.walk(airborne_at(Vec3(0, 0, 0), 100.0), steps).slack, 30.0, 1e-9);
}

TEST(LandingMargin, LateStepStartsOnArrivalAndReportsItsLateness) {
  const LandingMargin m = margin_model();
  const std::vector<QueuedStep> steps = {inspect("T1", Vec3(100, 0, 0), 10.0, 10.0)};
  const MarginWalk walk = m.walk(airborne_at(Vec3(0, 0, 0), 100.0), steps);
  EXPECT_NEAR(walk.lateness, 10.0, 1e-9);  // arrives at 20 for a start at 10
  EXPECT_NEAR(walk.slack, 100.0 - 20.0 - 20.0 - 20.0 - 10.0, 1e-9);  // no hover
}

TEST(LandingMargin, DetourAddsItsFlightAndHandlingAndMayMakeTheStepLate) {
  const LandingMargin m = margin_model();
  const std::vector<QueuedStep> steps = {inspect("T1", Vec3(100, 0, 0), 60.0, 10.0)};
  const MarginState here = airborne_at(Vec3(0, 0, 0), 100.0);
  // Via a depot at (0, 100): 20 there, 2 handling (4 s hover), ~28.3 on to T1, then T1 as before
  // with a shorter hover.
  const MarginWalk direct = m.walk(here, steps);
  const MarginWalk via = m.walk_after_detour(here, Vec3(0, 100, 0), 4.0, steps);
  const double leg = std::sqrt(2.0) * 100.0 / 5.0;
  const double hover = 60.0 - (20.0 + 4.0 + leg);
  EXPECT_NEAR(via.slack, 100.0 - 20.0 - 2.0 - leg - 0.5 * hover - 20.0 - 20.0 - 10.0, 1e-9);
  EXPECT_LT(via.slack, direct.slack);
  EXPECT_DOUBLE_EQ(via.lateness, 0.0);
  // The same detour before a step that starts at 30 makes it late.
  const std::vector<QueuedStep> soon = {inspect("T1", Vec3(100, 0, 0), 30.0, 10.0)};
  EXPECT_GT(m.walk_after_detour(here, Vec3(0, 100, 0), 4.0, soon).lateness, 20.0);
  // A detour whose first leg alone crosses the reserve.
  EXPECT_LT(m.walk_after_detour(airborne_at(Vec3(0, 0, 0), 25.0), Vec3(0, 100, 0), 0.0, {}).slack,
            0.0);
}

TEST(LandingMargin, EmptyQueueIsTheMarginWhereTheUavIs) {
  const LandingMargin m = margin_model();
  EXPECT_DOUBLE_EQ(m.walk(airborne_at(Vec3(100, 0, 0), 50.0), {}).slack, 20.0);
  MarginState landed = airborne_at(Vec3(100, 0, 0), 50.0);
  landed.landed = true;
  EXPECT_DOUBLE_EQ(m.walk(landed, {}).slack, 40.0);  // on the ground nothing more is spent
}

}  // namespace
}  // namespace linecrew::agent
