// docs/deploy.md states the QoS of every topic and the launch one-liner; these tests hold the
// document to the code (topics.hpp, the demo's output files) so the two cannot drift apart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "linecrew/dds/topics.hpp"

namespace linecrew::dds {
namespace {

const std::filesystem::path kRoot(LINECREW_SOURCE_DIR);

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The cells of a Markdown table row, trimmed, back-quotes removed.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] != '|') {
      if (row[i] != '`') cell += row[i];
      continue;
    }
    const auto b = cell.find_first_not_of(' ');
    const auto e = cell.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    cell.clear();
  }
  return out;
}

/// The QoS table's rows of docs/deploy.md, by DDS topic name.
std::map<std::string, std::vector<std::string>> documented_qos() {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream doc(slurp(kRoot / "docs" / "deploy.md"));
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("| `rt/linecrew/", 0) != 0) continue;
    const auto c = cells(line);
    EXPECT_TRUE(rows.emplace(c.at(0), c).second) << c.at(0) << " documented twice";
  }
  return rows;
}

std::string history_text(int depth) {
  return depth <= 0 ? "all" : std::to_string(depth);
}

TEST(DeployDoc, QosTableIsTheCodesTable) {
  const auto rows = documented_qos();
  ASSERT_EQ(rows.size(), kTopicCount) << "docs/deploy.md must list every topic once";
  for (const TopicSpec& t : kTopics) {
    const auto row = rows.find(std::string(t.dds_name));
    ASSERT_NE(row, rows.end()) << t.dds_name << " is missing from docs/deploy.md";
    const auto& c = row->second;
    ASSERT_EQ(c.size(), 6u) << t.dds_name;
    EXPECT_EQ(c[1], t.type_name) << t.dds_name;
    EXPECT_EQ(c[2], t.key) << t.dds_name;
    EXPECT_EQ(c[3], t.qos.reliability == Reliability::reliable ? "reliable" : "best-effort")
        << t.dds_name;
    EXPECT_EQ(c[4],
              t.qos.durability == Durability::transient_local ? "transient-local" : "volatile")
        << t.dds_name;
    EXPECT_EQ(c[5], history_text(t.qos.history_depth)) << t.dds_name;
  }
}

TEST(DeployDoc, CellsParseTheWayTheTableIsWritten) {
  EXPECT_EQ(cells("| `a` | b | | c |"), (std::vector<std::string>{"a", "b", "", "c"}));
}

// The README's and the guide's one-liner launch the files the demo writes.
TEST(DeployDoc, LaunchOneLinerUsesTheDemosFiles) {
  const std::string line =
      "build/linecrew launch out/powerline_scenario.json --events out/powerline_events.json";
  EXPECT_NE(slurp(kRoot / "README.md").find(line), std::string::npos) << "README.md";
  EXPECT_NE(slurp(kRoot / "docs" / "deploy.md").find(line), std::string::npos) << "deploy.md";
  const std::string demo = slurp(kRoot / "examples" / "powerline_mission.cpp");
  EXPECT_NE(demo.find("\"powerline_scenario.json\""), std::string::npos);
  EXPECT_NE(demo.find("\"powerline_events.json\""), std::string::npos);
  EXPECT_NE(slurp(kRoot / "scripts" / "demo.sh").find("cd out"), std::string::npos)
      << "the demo no longer writes into out/";
}

}  // namespace
}  // namespace linecrew::dds
