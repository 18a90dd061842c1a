#include "vnect/io/atomic_output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace vnect {
namespace {

namespace fs = std::filesystem;

std::string TestPath(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "vnect_atomic_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicOutputFile, CommitRenamesTemporaryFile) {
  const std::string path = TestPath("ok.txt");
  fs::remove(path);
  {
    auto file = AtomicOutputFile::Open(path);
    ASSERT_TRUE(file.ok()) << file.status().ToString();
    file->stream() << "hello\n";
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(path + ".tmp"));
    ASSERT_TRUE(file->Commit().ok());
  }
  EXPECT_EQ(Slurp(path), "hello\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(AtomicOutputFile, UncommittedFileLeavesNothingAndKeepsOldContent) {
  const std::string path = TestPath("old.txt");
  std::ofstream(path) << "previous\n";
  {
    auto file = AtomicOutputFile::Open(path);
    ASSERT_TRUE(file.ok());
    file->stream() << "half a result";
  }  // Dropped without Commit(), as on an error.
  EXPECT_EQ(Slurp(path), "previous\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(AtomicOutputFile, OpenInMissingFolderFails) {
  const auto file = AtomicOutputFile::Open(TestPath("no/such/folder/x.jsonl"));
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.status().message().find("no/such/folder/x.jsonl.tmp"), std::string::npos);
}

TEST(AtomicOutputFile, OpenOnAFolderFailsAndCreatesNothing) {
  const std::string path = TestPath("a_folder");
  fs::create_directories(path);
  const auto file = AtomicOutputFile::Open(path);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.status().message().find("'" + path + "': it is a folder"), std::string::npos)
      << file.status().ToString();
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

}  // namespace
}  // namespace vnect
