// `linecrew gantt` and `linecrew map`, run as subprocesses on the Fig.-3 mission written as JSON.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "linecrew/io/json.hpp"
#include "support/cli_runner.hpp"
#include "viz/viz_fixtures.hpp"

namespace linecrew {
namespace {

namespace fs = std::filesystem;

class VizCli : public testing::CliTest {
 protected:
  VizCli() : CliTest("linecrew_viz_cli_") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    const auto problem = model::make_problem(testing::fig3_scenario());
    io::write_json_file(dir / "scenario.json", io::to_json(problem.scenario));
    io::write_json_file(dir / "plan.json", io::to_json(testing::fig3_plan(problem)));
  }
};

using testing::slurp;

TEST_F(VizCli, GanttWritesAWellFormedSvg) {
  ASSERT_EQ(
      run("gantt " + file("scenario.json") + " " + file("plan.json") + " -o " + file("g.svg")), 0)
      << err;
  const std::string svg = slurp(dir / "g.svg");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("class=\"handover\""), std::string::npos);
  // Same picture as the library renders from the in-memory plan (JSON round trip keeps times).
  EXPECT_EQ(svg, slurp(fs::path(LINECREW_SOURCE_DIR) / "docs" / "images" / "fig3_gantt.svg"));
}

TEST_F(VizCli, GanttTextGoesToStandardOutput) {
  ASSERT_EQ(run("gantt " + file("scenario.json") + " " + file("plan.json") + " --text --width 80"),
            0)
      << err;
  EXPECT_NE(out.find("U3 InspectionACW"), std::string::npos) << out;
  EXPECT_NE(out.find("Legend:"), std::string::npos);
  EXPECT_EQ(out.find("<svg"), std::string::npos);
}

TEST_F(VizCli, GanttReadsTracesAndReportsTheirBadLines) {
  std::ofstream(dir / "trace.jsonl") << "{\"type\":\"state\",\"time\":0}\n{\"type\":\"end\"}\n";
  EXPECT_EQ(run("gantt " + file("scenario.json") + " " + file("trace.jsonl")), 2);
  EXPECT_NE(err.find("trace.jsonl: line 1: /t: missing"), std::string::npos) << err;
}

TEST_F(VizCli, BadInputExitsTwo) {
  EXPECT_EQ(run("gantt " + file("scenario.json") + " " + file("missing.json")), 2);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
}

TEST_F(VizCli, MapWithPlanDrawsPaths) {
  ASSERT_EQ(
      run("map " + file("scenario.json") + " --plan " + file("plan.json") + " -o " + file("m.svg")),
      0)
      << err;
  const std::string svg = slurp(dir / "m.svg");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("class=\"path\""), std::string::npos);
  ASSERT_EQ(run("map " + file("scenario.json")), 0) << err;
  EXPECT_NE(out.find("<svg"), std::string::npos);
  EXPECT_EQ(out.find("class=\"path\""), std::string::npos);
}

}  // namespace
}  // namespace linecrew
