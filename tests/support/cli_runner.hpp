#pragma once
// A test fixture that runs the built `linecrew` CLI in a per-test temporary folder.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace linecrew::testing {

/// Whole contents of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Skips when the CLI is not built; gives each test its own folder `dir`.
class CliTest : public ::testing::Test {
 protected:
  explicit CliTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    if (std::string(LINECREW_CLI_PATH).empty()) GTEST_SKIP() << "CLI not built";
    dir = std::filesystem::path(::testing::TempDir()) /
          (prefix_ + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
  }

  /// Runs the CLI with `args`; returns the exit code, stdout in `out`, stderr in `err`.
  int run(const std::string& args) {
    const std::string cmd = std::string(LINECREW_CLI_PATH) + " " + args + " >'" +
                            (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
    const int status = std::system(cmd.c_str());
    out = slurp(dir / "out");
    err = slurp(dir / "err");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /// `dir / name`, single-quoted for the shell.
  std::string file(const char* name) const {
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "lit" + std::string here.
    std::string quoted(1, '\'');
    quoted += (dir / name).string();
    quoted += '\'';
    return quoted;
  }

  std::filesystem::path dir;
  std::string out, err;

 private:
  std::string prefix_;
};

}  // namespace linecrew::testing
