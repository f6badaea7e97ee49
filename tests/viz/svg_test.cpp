// SVG Gantt and map: well-formed XML, one coloured rect per bar, stable bytes, escaping.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <functional>
#include <string_view>

#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "viz/viz_fixtures.hpp"

namespace linecrew {
namespace {

/// Calls `visit` for every element below `root` that is not inside a <g class="legend">.
void walk(const tinyxml2::XMLElement* root,
          const std::function<void(const tinyxml2::XMLElement&)>& visit) {
  for (auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* cls = e->Attribute("class");
    if (std::string_view(e->Name()) == "g" && cls && std::string_view(cls) == "legend") continue;
    visit(*e);
    walk(e, visit);
  }
}

std::string attr(const tinyxml2::XMLElement& e, const char* name) {
  const char* v = e.Attribute(name);
  return v ? v : "";
}

void expect_standalone_svg(const tinyxml2::XMLDocument& doc) {
  const auto* root = doc.RootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->Name(), "svg");
  EXPECT_STREQ(root->Attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_STREQ(root->Attribute("version"), "1.1");
  ASSERT_NE(root->Attribute("viewBox"), nullptr);
  EXPECT_GT(root->DoubleAttribute("width"), 0.0);
  EXPECT_GT(root->DoubleAttribute("height"), 0.0);
}

TEST(GanttSvg, WellFormedWithOneRectPerBarInItsColour) {
  const auto problem = model::make_problem(testing::fig3_scenario());
  const auto chart = viz::gantt_from_plan(problem, testing::fig3_plan(problem));
  const std::string svg = viz::render_gantt_svg(chart);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  expect_standalone_svg(doc);

  std::size_t bars = 0;
  for (const auto& row : chart.rows) bars += row.bars.size();
  std::size_t rects = 0;
  walk(doc.RootElement(), [&](const tinyxml2::XMLElement& e) {
    const std::string cls = attr(e, "class");
    if (std::string_view(e.Name()) != "rect" || cls.rfind("bar ", 0) != 0) return;
    ++rects;
    const std::string kind = cls.substr(4);
    for (const auto k : {viz::BarKind::inspect, viz::BarKind::monitor, viz::BarKind::deliver,
                         viz::BarKind::recharge, viz::BarKind::wait, viz::BarKind::travel,
                         viz::BarKind::hover, viz::BarKind::tool}) {
      if (kind == viz::to_string(k)) {
        EXPECT_EQ(attr(e, "fill"), viz::bar_fill(k)) << kind;
      }
    }
  });
  EXPECT_EQ(rects, bars);
  EXPECT_EQ(viz::bar_fill(viz::BarKind::inspect), "#0072B2");
  EXPECT_EQ(viz::bar_fill(viz::BarKind::recharge), "#F0E442");

  // One hand-over arrow and one synchronised-start line.
  int handovers = 0, syncs = 0;
  walk(doc.RootElement(), [&](const tinyxml2::XMLElement& e) {
    handovers += attr(e, "class") == "handover";
    syncs += std::string_view(e.Name()) == "line" && attr(e, "stroke-dasharray") == "5,3";
  });
  EXPECT_EQ(handovers, 1);
  EXPECT_EQ(syncs, 1);
}

TEST(GanttSvg, BytesAreDeterministic) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto plan = testing::small_plan(problem);
  const std::string a = viz::render_gantt_svg(viz::gantt_from_plan(problem, plan));
  const std::string b = viz::render_gantt_svg(viz::gantt_from_plan(problem, plan));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("-0.00"), std::string::npos);
}

TEST(GanttSvg, TextIsEscaped) {
  viz::GanttChart chart;
  chart.title = "a <b> & \"c\"";
  chart.rows.push_back(
      {"U<1>", "T&T", {{0, 10, viz::BarKind::inspect, "A&1", "t", 0, false, false, ""}}, {}, 0, 0});
  chart.t0 = 0;
  chart.t1 = 10;
  const std::string svg = viz::render_gantt_svg(chart);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_NE(svg.find("U&lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
}

TEST(GanttSvg, LongChartsUseClockLabels) {
  viz::GanttChart chart;
  chart.rows.push_back(
      {"U1", "X", {{0, 1800, viz::BarKind::monitor, "A1", "", 0, false, false, ""}}, {}, 0, 0});
  chart.t0 = 0;
  chart.t1 = 1800;
  const std::string svg = viz::render_gantt_svg(chart);
  EXPECT_NE(svg.find(">10:00<"), std::string::npos);
  EXPECT_NE(svg.find("time (m:ss)"), std::string::npos);
  chart.t1 = chart.rows[0].bars[0].end = 100;
  const std::string short_svg = viz::render_gantt_svg(chart);
  EXPECT_NE(short_svg.find(">50<"), std::string::npos);
  EXPECT_NE(short_svg.find("time (s)"), std::string::npos);
}

TEST(MapSvg, WellFormedWithEveryKindOfPlace) {
  const auto scenario = testing::fig3_scenario();
  const auto problem = model::make_problem(scenario);
  const auto overlay = viz::paths_from_plan(problem, testing::fig3_plan(problem));
  const std::string svg = viz::render_map_svg(scenario, overlay);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  expect_standalone_svg(doc);
  std::map<std::string, int> count;
  walk(doc.RootElement(), [&](const tinyxml2::XMLElement& e) { ++count[attr(e, "class")]; });
  EXPECT_EQ(count["station"], 2);
  EXPECT_EQ(count["depot"], 1);
  EXPECT_EQ(count["tower"], 3);
  EXPECT_EQ(count["worker"], 2);
  EXPECT_EQ(count["waypoint"], 3);
  EXPECT_EQ(count["viewpoint"], 2);
  EXPECT_EQ(count["uav-start"], 2);  // U1–U3 share S1, U4 starts at S2
  EXPECT_EQ(count["path"], 4);
  EXPECT_EQ(count["scale"], 1);
  EXPECT_EQ(count["north"], 1);
  EXPECT_NE(svg.find("D1: wrench"), std::string::npos);
  EXPECT_EQ(svg, viz::render_map_svg(scenario, overlay));
}

TEST(MapSvg, PathsFromPlanVisitEveryStepPlace) {
  const auto problem = model::make_problem(testing::small_scenario());
  const auto overlay = viz::paths_from_plan(problem, testing::small_plan(problem));
  ASSERT_EQ(overlay.paths.size(), 2u);
  const auto& p = overlay.paths[0].points;
  ASSERT_EQ(p.size(), 6u);  // S1, wp0, wp1, depot, W1 (deliver), monitor viewpoint 0
  EXPECT_TRUE(p[0].isApprox(model::Vec3(0, 0, 0)));
  EXPECT_TRUE(p[3].isApprox(model::Vec3(100, 0, 0)));
  EXPECT_TRUE(p[4].isApprox(model::Vec3(0, 100, 0)));
  EXPECT_EQ(overlay.paths[1].points.size(), 2u);
}

TEST(MapSvg, EmptyScenarioStillRenders) {
  model::Scenario empty;
  empty.name = "empty";
  const std::string svg = viz::render_map_svg(empty);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace linecrew
