// The scenario generator: the long-work family follows its specification (issue 12) on many
// seeds, loads back through the JSON reader, and the standard family stays the default.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "linecrew/io/json.hpp"
#include "linecrew/planner/generator.hpp"
#include "support/cli_runner.hpp"

namespace linecrew::planner {
namespace {

GeneratorOptions long_options(int uavs, int tasks, std::uint64_t seed) {
  GeneratorOptions g;
  g.uavs = uavs;
  g.tasks = tasks;
  g.seed = seed;
  g.family = ScenarioFamily::long_work;
  return g;
}

/// Types (bit set over P, I, S) a task's "fits:" tag admits.
unsigned fits_set(const std::string& capability) {
  EXPECT_EQ(capability.rfind("fits:", 0), 0u) << capability;
  unsigned set = 0;
  for (char c : capability.substr(5)) set |= c == 'P' ? 1u : c == 'I' ? 2u : c == 'S' ? 4u : 8u;
  EXPECT_LT(set, 8u) << capability;
  return set;
}

unsigned type_bit(const std::string& type) {
  return type == "PhysicalACW" ? 1u : type == "InspectionACW" ? 2u : type == "SafetyACW" ? 4u : 0u;
}

TEST(GeneratorLong, FollowsTheSpecification) {
  std::set<double> durations, used;
  std::set<std::string> policies;
  int soft = 0, hard_crews = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const int uavs = 1 + static_cast<int>(seed % 7);
    const model::Scenario s = generate_scenario(long_options(uavs, 12, seed));
    ASSERT_EQ(s.world.stations.size(), 1u);
    const model::Vec3 station = s.world.stations[0].position;
    EXPECT_LE(std::abs(station.x()), 10.0);
    EXPECT_LE(std::abs(station.y()), 10.0);
    EXPECT_EQ(station.z(), 0.0);
    EXPECT_TRUE(s.actions.empty());
    ASSERT_EQ(s.tasks.size(), 12u);
    ASSERT_EQ(static_cast<int>(s.uavs.size()), uavs);
    double longest = 0.0;
    for (const auto& t : s.tasks)
      longest = std::max(longest, model::distance(station, t.position) / 5.0);
    for (const auto& u : s.uavs) {
      ASSERT_NE(type_bit(u.type), 0u) << u.type;
      EXPECT_EQ(u.speed, 5.0);
      EXPECT_EQ(u.home_station, "S1");
      EXPECT_EQ(u.battery.capacity, 1200.0);
      EXPECT_EQ(u.battery.travel_rate, 1.0);
      EXPECT_EQ(u.battery.hover_rate, 1.0);
      EXPECT_EQ(u.battery.work_rate, 1.0);
      EXPECT_EQ(u.battery.recharge_fixed_time, 300.0);
      EXPECT_GE(u.battery.recharge_rate, 1e9);
      EXPECT_EQ(u.battery.reserve, std::ceil(longest));
      ASSERT_TRUE(u.initial_charge.has_value());
      used.insert(1200.0 - *u.initial_charge);
      EXPECT_GE(model::distance(u.start_position, station), 10.0);
      EXPECT_EQ(u.start_position.z(), 0.0);
      EXPECT_EQ(u.start_landed, std::optional<bool>(true));  // on the ground, away from S1
      EXPECT_LE(std::abs(u.start_position.x()), 100.0);
      EXPECT_LE(std::abs(u.start_position.y()), 150.0);
    }
    for (const auto& t : s.tasks) {
      const unsigned set = fits_set(t.capability);
      int capable = 0;
      for (const auto& u : s.uavs) {
        const bool fits = (set & type_bit(u.type)) != 0;
        EXPECT_EQ(u.has_capability(t.capability), fits);
        capable += fits ? 1 : 0;
      }
      EXPECT_GE(capable, 1) << s.name << " " << t.id;
      EXPECT_LE(std::abs(t.position.x()), 100.0);
      EXPECT_LE(std::abs(t.position.y()), 150.0);
      EXPECT_GE(t.position.z(), 0.0);
      EXPECT_LE(t.position.z(), 5.0);
      durations.insert(t.duration);
      policies.insert(std::string(model::to_string(t.split)));
      if (t.split == model::SplitPolicy::none) {
        EXPECT_EQ(t.duration, 420.0);
      }
      EXPECT_GE(t.crew_size, 1);
      const bool spare = t.split == model::SplitPolicy::relay && t.duration > 1200.0;
      EXPECT_LE(t.crew_size, std::max(1, capable - (spare ? 1 : 0))) << s.name << " " << t.id;
      if (t.crew_size > 1) (t.hard_crew ? hard_crews : soft) += 1;
      EXPECT_EQ(t.kind, t.split == model::SplitPolicy::relay ? model::TaskKind::monitor
                                                             : model::TaskKind::inspect);
    }
  }
  EXPECT_EQ(durations, (std::set<double>{420.0, 1500.0, 3000.0}));
  EXPECT_EQ(used, (std::set<double>{0.0, 300.0, 600.0}));
  EXPECT_EQ(policies, (std::set<std::string>{"none", "relay", "fragment"}));
  EXPECT_GT(soft, 0);
  EXPECT_GT(hard_crews, 0);
}

TEST(GeneratorLong, SameOptionsSameScenarioAndItRoundTripsThroughJson) {
  const auto a = generate_scenario(long_options(10, 50, 7));
  EXPECT_EQ(a, generate_scenario(long_options(10, 50, 7)));
  EXPECT_NE(a, generate_scenario(long_options(10, 50, 8)));
  EXPECT_EQ(io::scenario_from_json(io::to_json(a)), a);
}

TEST(GeneratorLong, OverheadAndMinimumFragmentApplyToFragmentTasksOnly) {
  GeneratorOptions g = long_options(4, 40, 3);
  g.fragment_overhead = 15.0;
  g.min_fragment = 60.0;
  for (const auto& t : generate_scenario(g).tasks) {
    const bool fragment = t.split == model::SplitPolicy::fragment;
    EXPECT_EQ(t.fragment_overhead, fragment ? 15.0 : 0.0);
    EXPECT_EQ(t.min_fragment, fragment ? 60.0 : 0.0);
  }
}

TEST(GeneratorFamilies, StandardIsTheDefaultAndNamesRoundTrip) {
  GeneratorOptions g;
  EXPECT_EQ(g.family, ScenarioFamily::standard);
  GeneratorOptions explicit_standard = g;
  explicit_standard.family = ScenarioFamily::standard;
  EXPECT_EQ(generate_scenario(g), generate_scenario(explicit_standard));
  EXPECT_EQ(generate_scenario(g).name, "generated-u3-t6-s1");
  for (const auto f : {ScenarioFamily::standard, ScenarioFamily::long_work})
    EXPECT_EQ(scenario_family_from_string(to_string(f)), f);
  EXPECT_FALSE(scenario_family_from_string("short").has_value());
}

class GenerateCli : public testing::CliTest {
 protected:
  GenerateCli() : CliTest("linecrew_generate_") {}
};

TEST_F(GenerateCli, FamilyLongWritesTheLongScenarioAndUnknownFamiliesAreRefused) {
  ASSERT_EQ(run("generate --family long --uavs 3 --tasks 5 --seed 4 -o " + file("l.json")), 0)
      << err;
  const auto loaded = io::scenario_from_json(nlohmann::json::parse(testing::slurp(dir / "l.json")));
  EXPECT_EQ(loaded, generate_scenario(long_options(3, 5, 4)));
  EXPECT_EQ(run("generate --family short --uavs 3 --tasks 5"), 2);
  EXPECT_NE(err.find("--family"), std::string::npos) << err;
}

}  // namespace
}  // namespace linecrew::planner
