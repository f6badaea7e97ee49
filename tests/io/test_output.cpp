// io::Output: every write checked, files whole or not at all, failures named with the path.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/io/output.hpp"
#include "support/cli_runner.hpp"

namespace linecrew::io {
namespace {

namespace fs = std::filesystem;

using linecrew::testing::slurp;

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::path(::testing::TempDir()) /
          ("linecrew_output_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  /// Files in `dir` (temporary files included).
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
  fs::path dir;
};

/// The OutputError `fn` throws (fails the test when it throws none).
template <typename Fn>
OutputError output_error(Fn&& fn) {
  try {
    fn();
  } catch (const OutputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an OutputError";
  return OutputError("", "");
}

TEST_F(OutputTest, FileAppearsOnlyOnCommit) {
  const fs::path path = dir / "out.txt";
  { std::ofstream(path) << "old"; }
  Output out(path);
  out.stream() << "new " << 42;
  out.write(" content\n");
  EXPECT_EQ(slurp(path), "old");  // not yet: the text is in a temporary file
  EXPECT_EQ(entries(), 2u);
  out.commit();
  EXPECT_EQ(slurp(path), "new 42 content\n");
  EXPECT_EQ(entries(), 1u);  // the temporary file was renamed, nothing left behind
  out.commit();              // a second commit does nothing
  EXPECT_EQ(slurp(path), "new 42 content\n");
}

TEST_F(OutputTest, AbandonedOutputLeavesTheOldFileAndNoTemporary) {
  const fs::path path = dir / "plan.json";
  { std::ofstream(path) << "old"; }
  {
    Output out(path);
    out.write(std::string(200000, 'x'));  // beyond the buffer: some bytes reached the disk
  }                                       // no commit: e.g. an exception unwound past it
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(), 1u);
  {
    Output fresh(dir / "new.json");
    fresh.write("half");
  }
  EXPECT_FALSE(fs::exists(dir / "new.json"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputTest, LargeOutputsArriveWhole) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += std::to_string(i) + '\n';
  Output out(dir / "big.txt");
  for (std::size_t i = 0; i < text.size(); i += 7777) out.write(text.substr(i, 7777));
  out.commit();
  EXPECT_EQ(slurp(dir / "big.txt"), text);
}

TEST_F(OutputTest, MissingDirectoryFailsAtOnceNamingThePath) {
  const std::string path = (dir / "nonexistent" / "p.json").string();
  const OutputError e = output_error([&] { Output out(path); });
  EXPECT_EQ(e.path(), path);
  EXPECT_EQ(e.reason(), "cannot create: No such file or directory");
  EXPECT_EQ(std::string(e.what()), path + ": cannot create: No such file or directory");
}

TEST_F(OutputTest, DirectoryAsOutputSaysSo) {
  const OutputError e = output_error([&] { Output out(dir); });
  EXPECT_EQ(e.reason(), "is a directory");
}

TEST_F(OutputTest, FullDeviceIsAnErrorNotSilentSuccess) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Output out("/dev/full");
  out.write("short");  // buffered: no error yet
  const OutputError e = output_error([&] { out.commit(); });
  EXPECT_EQ(e.path(), "/dev/full");
  EXPECT_EQ(e.reason(), "cannot write: No space left on device");
  EXPECT_EQ(output_error([] { write_output("/dev/full", "x"); }).reason(),
            "cannot write: No space left on device");
  EXPECT_EQ(output_error([] {
              write_json_file("/dev/full", nlohmann::json{{"a", 1}});
            }).reason(),
            "cannot write: No space left on device");
}

TEST_F(OutputTest, DevicesAreWrittenInPlace) {
  write_output("/dev/null", "discarded");  // not replaced by a regular file
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(OutputTest, ReadOnlyDirectoryIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const OutputError e = output_error([&] { Output out(dir / "ro" / "x.json"); });
  EXPECT_EQ(e.reason(), "cannot create: Permission denied");
  fs::permissions(dir / "ro", fs::perms::owner_all);
}

TEST_F(OutputTest, SymbolicLinkIsFollowedAndKept) {
  { std::ofstream(dir / "target.txt") << "old"; }
  fs::create_symlink(dir / "target.txt", dir / "link.txt");
  write_output(dir / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(slurp(dir / "target.txt"), "new");
}

TEST_F(OutputTest, ReplacedFileKeepsItsPermissions) {
  const fs::path path = dir / "script.sh";
  { std::ofstream(path) << "old"; }
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec);
  write_output(path, "new");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec);
}

TEST_F(OutputTest, WriteJsonFileIsAtomicToo) {
  const fs::path path = dir / "s.json";
  write_json_file(path, nlohmann::json{{"b", 2}, {"a", 1}});
  EXPECT_EQ(slurp(path), "{\n  \"a\": 1,\n  \"b\": 2\n}\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputTest, StandardOutputNamesItself) {
  Output out("-");
  EXPECT_TRUE(out.is_stdout());
  EXPECT_EQ(out.path(), "-");
  EXPECT_EQ(std::string(OutputError("-", "cannot write: x").what()),
            "standard output: cannot write: x");
  out.commit();  // nothing written: nothing to fail
}

}  // namespace
}  // namespace linecrew::io
