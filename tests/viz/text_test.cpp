// The plain-text Gantt: one line per UAV with the expected kind characters.
#include <gtest/gtest.h>

#include <sstream>

#include "linecrew/viz/text_gantt.hpp"
#include "viz/viz_fixtures.hpp"

namespace linecrew {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(TextGantt, OneLinePerUavWithKindCharacters) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto chart = viz::gantt_from_plan(problem, testing::small_plan(problem));
  const std::string text = viz::render_gantt_text(chart, 100);
  for (const char c : text) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << int(c);
  const auto all = lines(text);
  std::vector<std::string> rows;
  for (const auto& line : all) {
    if (line.rfind("U", 0) == 0) rows.push_back(line);
    EXPECT_LE(line.size(), 100u) << line;
  }
  ASSERT_EQ(rows.size(), 2u);
  const std::string u1 = rows[0].substr(rows[0].find('|'));
  const std::string u2 = rows[1].substr(rows[1].find('|'));
  EXPECT_EQ(rows[0].rfind("U1 PhysicalACW", 0), 0u);
  for (const char c : {'-', 'I', 'T', 'D', 'M'}) EXPECT_NE(u1.find(c), std::string::npos) << c;
  for (const char c : {'.', '-', 'M'}) EXPECT_NE(u2.find(c), std::string::npos) << c;
  EXPECT_EQ(u2.find('I'), std::string::npos);
  // Monitoring (100 of ~155 s) fills most of U2's line; it starts with landed waiting.
  EXPECT_EQ(u2[1], '.');
  EXPECT_EQ(u2[u2.size() - 2], 'M');
  EXPECT_NE(text.find("Legend: I inspect"), std::string::npos);
  EXPECT_EQ(text, viz::render_gantt_text(chart, 100));
}

TEST(TextGantt, RulerLabelsTicks) {
  viz::GanttChart chart;
  chart.rows.push_back({"U1",
                        "",
                        {{0, 40, viz::BarKind::recharge, "", "", 0, false, false, ""},
                         {40, 100, viz::BarKind::hover, "", "", 0, false, false, ""}},
                        {},
                        0,
                        0});
  chart.t0 = 0;
  chart.t1 = 100;
  const auto all = lines(viz::render_gantt_text(chart, 60));
  ASSERT_GE(all.size(), 3u);
  EXPECT_NE(all[0].find("0"), std::string::npos);
  EXPECT_NE(all[0].find("50"), std::string::npos);
  EXPECT_NE(all[1].find('|'), std::string::npos);
  const std::string row = all[2];
  EXPECT_NE(row.find("RRR"), std::string::npos);
  EXPECT_NE(row.find("~~~"), std::string::npos);
  EXPECT_EQ(row.find('R'), row.find('|') + 1);
}

}  // namespace
}  // namespace linecrew
