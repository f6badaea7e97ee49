// The README's C++ quick start is examples/quick_start.cpp, character for character, so the code
// a newcomer copies is the code CI builds and runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Readme, QuickStartIsTheBuiltExample) {
  const std::filesystem::path root(LINECREW_SOURCE_DIR);
  const std::string readme = slurp(root / "README.md");
  const auto section = readme.find("## Quick start (C++)");
  ASSERT_NE(section, std::string::npos);
  const std::string fence = "```cpp\n";
  const auto begin = readme.find(fence, section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = readme.find("```\n", begin + fence.size());
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(readme.substr(begin + fence.size(), end - begin - fence.size()),
            slurp(root / "examples" / "quick_start.cpp"))
      << "copy examples/quick_start.cpp into the README's quick start";
}

}  // namespace
