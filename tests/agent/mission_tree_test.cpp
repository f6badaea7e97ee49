// The shipped mission tree: loadable by the BT engine on its own (as `linecrew bt run` does,
// leaves scripted by name), and made only of the agent's leaves.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "linecrew/agent/mission_tree.hpp"
#include "linecrew/agent/vec3_port.hpp"
#include "linecrew/bt/dry_run.hpp"
#include "linecrew/bt/xml_loader.hpp"

namespace linecrew::agent {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MissionTree, CompiledTextIsTheShippedFile) {
  EXPECT_EQ(std::string(default_mission_tree_xml()),
            read(LINECREW_SOURCE_DIR "/share/linecrew/trees/mission.xml"));
}

TEST(MissionTree, HasOneSubtreePerFigure) {
  const auto doc = bt::parse_xml(default_mission_tree_xml());
  ASSERT_TRUE(doc.main_tree.has_value());
  EXPECT_EQ(*doc.main_tree, "MainTree");
  std::set<std::string> ids;
  for (const auto& t : doc.trees) ids.insert(t.id);
  for (const char* id : {"MainTree", "DropToolTree", "InspectTree", "MonitorTree",
                         "DeliverToolTree", "RechargeTree", "WaitTree"}) {
    EXPECT_TRUE(ids.count(id)) << id;
  }
}

TEST(MissionTree, UsesOnlyAgentLeaves) {
  const auto doc = bt::parse_xml(default_mission_tree_xml());
  const auto& leaves = mission_leaf_types();
  const bt::Factory builtins;
  std::function<void(const bt::NodeSpec&)> walk = [&](const bt::NodeSpec& n) {
    if (!n.subtree && n.children.empty() && builtins.manifest(n.type_id) == nullptr) {
      EXPECT_NE(std::find(leaves.begin(), leaves.end(), n.type_id), leaves.end()) << n.type_id;
    }
    for (const auto& c : n.children) walk(c);
  };
  for (const auto& t : doc.trees) walk(t.root);
}

TEST(MissionTree, DryRunsWithScriptedLeaves) {
  bt::DryRun run(bt::Factory{},
                 bt::DryRunScript::parse_file(LINECREW_SOURCE_DIR
                                              "/tests/data/agent/mission_inspect_script.json"));
  run.load_file(LINECREW_SOURCE_DIR "/share/linecrew/trees/mission.xml");
  std::vector<std::string> events;
  for (const auto& record : run.run(6)) {
    for (const auto& e : record.event_strings()) events.push_back(e);
  }
  auto has = [&](const std::string& prefix) {
    return std::any_of(events.begin(), events.end(),
                       [&](const std::string& e) { return e.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(has("GoToWaypoint:start"));
  EXPECT_TRUE(has("TakeImage:start"));
  EXPECT_TRUE(has("CompleteInspect"));
  EXPECT_FALSE(has("GoToChargingSpot"));
}

TEST(Vec3Port, ParsesSemicolonsAndCommas) {
  EXPECT_EQ(bt::Convert<model::Vec3>::from_string("1;2;3"), model::Vec3(1, 2, 3));
  EXPECT_EQ(bt::Convert<model::Vec3>::from_string("1.5, -2, 0"), model::Vec3(1.5, -2, 0));
  EXPECT_THROW(bt::Convert<model::Vec3>::from_string("1;2"), std::invalid_argument);
  EXPECT_THROW(bt::Convert<model::Vec3>::from_string("1;2;x"), std::invalid_argument);
  EXPECT_THROW(bt::Convert<model::Vec3>::from_string("1;2;3;4"), std::invalid_argument);
}

}  // namespace
}  // namespace linecrew::agent
