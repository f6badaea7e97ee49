// Rasterise the SVGs with rsvg-convert (when installed) to be sure a real renderer accepts
// them. LINECREW_WRITE_SAMPLES=1 also refreshes docs/images/ from the same pictures.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "linecrew/planner/generator.hpp"
#include "linecrew/viz/svg_gantt.hpp"
#include "linecrew/viz/svg_map.hpp"
#include "viz/viz_fixtures.hpp"

namespace linecrew {
namespace {

namespace fs = std::filesystem;

bool have_rsvg() {
  return std::system("command -v rsvg-convert >/dev/null 2>&1") == 0;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

/// Renders `svg` to PNG next to it and checks the PNG is there and non-empty.
void expect_rasterises(const fs::path& svg_path) {
  const fs::path png = fs::path(svg_path).replace_extension(".png");
  fs::remove(png);
  const std::string command =
      "rsvg-convert -o '" + png.string() + "' '" + svg_path.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 1000u);
}

/// The site-map sample: a generated scenario with a short power line drawn across it.
model::Scenario sample_site() {
  planner::GeneratorOptions options;
  options.uavs = 4;
  options.tasks = 8;
  options.seed = 7;
  auto s = planner::generate_scenario(options);
  s.name = "Generated site (seed 7, 4 UAVs, 8 tasks)";
  const double size = options.site_size;
  for (int i = 0; i < 5; ++i) {
    s.world.towers.push_back({"T" + std::to_string(i + 1),
                              model::Vec3(size * (0.05 + 0.22 * i), size * (0.35 + 0.08 * i), 0),
                              25.0});
    if (i > 0) s.world.wires.push_back({"T" + std::to_string(i), "T" + std::to_string(i + 1)});
  }
  return s;
}

struct Pictures {
  std::string gantt, map, site;
};

Pictures pictures() {
  const auto problem = model::make_problem(testing::fig3_scenario());
  const auto plan = testing::fig3_plan(problem);
  return {viz::render_gantt_svg(viz::gantt_from_plan(problem, plan)),
          viz::render_map_svg(problem.scenario, viz::paths_from_plan(problem, plan)),
          viz::render_map_svg(sample_site())};
}

TEST(Render, RsvgConvertAcceptsGanttAndMaps) {
  if (!have_rsvg()) GTEST_SKIP() << "rsvg-convert not on PATH";
  const fs::path dir = fs::path(::testing::TempDir()) / "linecrew_viz";
  fs::create_directories(dir);
  const auto p = pictures();
  write(dir / "fig3_gantt.svg", p.gantt);
  write(dir / "fig3_map.svg", p.map);
  write(dir / "site_map.svg", p.site);
  expect_rasterises(dir / "fig3_gantt.svg");
  expect_rasterises(dir / "fig3_map.svg");
  expect_rasterises(dir / "site_map.svg");
}

TEST(Render, CommittedSamplesAreCurrent) {
  const fs::path images = fs::path(LINECREW_SOURCE_DIR) / "docs" / "images";
  const auto p = pictures();
  const char* refresh = std::getenv("LINECREW_WRITE_SAMPLES");
  if (refresh && std::string_view(refresh) == "1") {
    fs::create_directories(images);
    write(images / "fig3_gantt.svg", p.gantt);
    write(images / "fig3_map.svg", p.map);
    write(images / "site_map.svg", p.site);
  }
  if (!fs::exists(images / "fig3_gantt.svg")) GTEST_SKIP() << "no committed samples";
  auto read = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(images / "fig3_gantt.svg"), p.gantt)
      << "rerun with LINECREW_WRITE_SAMPLES=1 to refresh docs/images";
  EXPECT_EQ(read(images / "site_map.svg"), p.site);
}

}  // namespace
}  // namespace linecrew
