// Pictures stay well-formed and finite whatever the values and ids: huge times end (no tick loop
// runs away once k + 1 == k), no NUL byte or XML non-character reaches an SVG, no control
// character reaches a terminal through the text Gantt. Cases: gantt-hang-huge-time,
// extreme-numbers-svg-trace, svg-noncharacter-ids, raw-control-chars-in-output.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/io/utf8.hpp"
#include "linecrew/planner/planner.hpp"
#include "linecrew/viz/gantt.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "linecrew/viz/text_gantt.hpp"

namespace linecrew::viz {
namespace {

const std::filesystem::path kCases =
    std::filesystem::path(LINECREW_SOURCE_DIR) / "tests" / "data" / "reliability";

/// Why `svg` is not well-formed XML 1.0 text (a NUL, a non-character, bad UTF-8, a parse
/// error), or "" when it is.
std::string xml_problem(const std::string& svg) {
  for (std::size_t i = 0; i < svg.size();) {
    const io::Utf8Char c = io::decode_utf8(svg, i);
    if (c.length == 0) return "bad UTF-8 at byte " + std::to_string(i);
    const std::uint32_t cp = c.code_point;
    const bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
                         (cp >= 0xE000 && cp <= 0xFFFD) || cp >= 0x10000;
    if (!allowed) return "character U+" + std::to_string(cp) + " at byte " + std::to_string(i);
    i += c.length;
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(svg.c_str(), svg.size()) != tinyxml2::XML_SUCCESS) return doc.ErrorStr();
  return "";
}

GanttChart chart_at(double t0, double length) {
  GanttChart chart;
  chart.title = "huge";
  GanttRow row;
  row.uav = "U1";
  row.bars.push_back({t0, t0 + length, BarKind::inspect, "A1", "A1/wp0", 0, false, false, ""});
  row.charge = std::vector<std::pair<double, double>>{{t0, 100.0}, {t0 + length, 50.0}};
  row.capacity = 100.0;
  chart.rows.push_back(row);
  chart.markers.emplace_back(t0 + length / 2, "v2 task_finished");
  fit_time_axis(chart, t0, t0 + length);
  return chart;
}

// gantt-hang-huge-time: at 1e17 the old tick loop never ended (k += 1 no longer changed k).
// The loaders now refuse such times; the charts must still end for library callers.
TEST(VizRobustness, HugeTimesEndAndStayWellFormed) {
  for (const double t0 : {1e17, -1e17, 1e300, 5e15, 1e9}) {
    SCOPED_TRACE(t0);
    for (const double length : {100.0, 1e-3, 0.0}) {
      const GanttChart chart = chart_at(t0, length);
      const std::string svg = render_gantt_svg(chart);
      EXPECT_EQ(xml_problem(svg), "");
      EXPECT_EQ(svg.find('\0'), std::string::npos);
      EXPECT_LT(svg.size(), 200000u);  // a bounded number of ticks
      const std::string text = render_gantt_text(chart, 80);
      EXPECT_LT(text.size(), 20000u);
    }
  }
}

// extreme-numbers-svg-trace: |x| >= ~1e62 used to overflow the 64-byte number buffer and emit
// NUL bytes. Coordinates and charges of any finite size are printed as digits.
TEST(VizRobustness, ExtremeFiniteNumbersPrintAsNumbers) {
  GanttChart chart = chart_at(-1e300, 1e300);
  chart.rows[0].charge = std::vector<std::pair<double, double>>{{-1e300, 1e308}, {0, -1e308}};
  chart.rows[0].capacity = 1e308;
  const std::string svg = render_gantt_svg(chart);
  EXPECT_EQ(svg.find('\0'), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");

  model::Scenario scenario;
  scenario.name = "far";
  scenario.world.stations.push_back({"S1", model::Vec3(1e300, -1e300, 0)});
  scenario.world.stations.push_back({"S2", model::Vec3(-1e300, 1e300, 0)});
  const std::string map = render_map_svg(scenario);
  EXPECT_EQ(map.find('\0'), std::string::npos);
  EXPECT_EQ(xml_problem(map), "");
}

// svg-noncharacter-ids: U+FFFE / U+FFFF in an id made the SVG ill-formed; control characters,
// NUL and bytes that are not UTF-8 must not reach it either.
TEST(VizRobustness, IdsThatXmlCannotCarryAreReplaced) {
  const model::Scenario scenario =
      io::load_scenario(kCases / "svg-noncharacter-ids" / "fffe_uav_id.json");
  const model::Problem problem = model::make_problem(scenario);
  const planner::PlanResult result = planner::make_planner("greedy")->plan(problem, {});
  const std::string gantt = render_gantt_svg(gantt_from_plan(problem, result.plan));
  EXPECT_EQ(xml_problem(gantt), "");
  EXPECT_NE(gantt.find("bad\xEF\xBF\xBD\xEF\xBF\xBD"), std::string::npos);  // U+FFFD twice
  const std::string map = render_map_svg(scenario, paths_from_plan(problem, result.plan));
  EXPECT_EQ(xml_problem(map), "");

  GanttChart chart = chart_at(0, 10);
  const char raw_title[] = "t\0i\x01tle \xff <b>&";  // the NUL inside is part of the title
  chart.title = std::string(raw_title, sizeof raw_title - 1);
  chart.rows[0].uav = "U\x1b[31m\r\x7f";
  chart.rows[0].bars[0].label = "\xef\xbf\xbf";
  chart.markers[0].second = "m\x0c";
  const std::string svg = render_gantt_svg(chart);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find("&lt;b&gt;&amp;"), std::string::npos);
}

// raw-control-chars-in-output: the text Gantt goes to terminals; ids are escaped, rows stay
// aligned.
TEST(VizRobustness, TextGanttEscapesControlCharacters) {
  GanttChart chart = chart_at(0, 100);
  chart.title = "title\x1b]0;pwned\x07";
  chart.rows[0].uav = "\x1b[31mRED\x1b[0m";
  GanttRow second = chart.rows[0];
  second.uav = "U2\nforged";
  chart.rows.push_back(second);
  const std::string text = render_gantt_text(chart, 80);
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    EXPECT_TRUE(byte == '\n' || (byte >= 0x20 && byte != 0x7f)) << "raw byte " << int{byte};
  }
  EXPECT_NE(text.find("\\x1b[31mRED\\x1b[0m"), std::string::npos) << text;
  EXPECT_NE(text.find("U2\\nforged"), std::string::npos) << text;
  EXPECT_NE(text.find("title\\x1b]0;pwned\\x07"), std::string::npos) << text;
}

}  // namespace
}  // namespace linecrew::viz
