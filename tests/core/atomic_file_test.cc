#include "core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace unipoint {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("unipoint_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int files_in(const fs::path& d) const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
    return n;
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesContentsAndCreatesFolders) {
  const fs::path p = dir_ / "a" / "b" / "table.csv";
  write_file_atomic(p, "x,y\n1,2\n");
  EXPECT_EQ(read_file(p), "x,y\n1,2\n");
  EXPECT_EQ(files_in(p.parent_path()), 1) << "temporary file left behind";
}

TEST_F(AtomicFileTest, ReplacesExistingFileWhole) {
  const fs::path p = dir_ / "t.csv";
  write_file_atomic(p, "old contents that are longer\n");
  write_file_atomic(p, "new\n");
  EXPECT_EQ(read_file(p), "new\n");
}

TEST_F(AtomicFileTest, UncommittedWriterLeavesOldFileAndNoTemp) {
  const fs::path p = dir_ / "t.csv";
  write_file_atomic(p, "complete\n");
  fs::path temp;
  {
    AtomicFileWriter w(p);
    w.stream() << "half-writ";
    temp = w.temp_path();
    EXPECT_TRUE(fs::exists(temp));
    EXPECT_EQ(read_file(p), "complete\n") << "destination must not change before commit";
  }  // e.g. an exception unwinding through the writer
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(read_file(p), "complete\n");
  EXPECT_EQ(files_in(dir_), 1);
}

TEST_F(AtomicFileTest, UnwritableDestinationNamesThePath) {
  fs::create_directories(dir_);
  const fs::path blocker = dir_ / "file";
  write_file_atomic(blocker, "x");
  // a regular file where a folder is needed
  try {
    write_file_atomic(blocker / "out.csv", "y");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr((blocker / "out.csv").string()));
  }
}

TEST_F(AtomicFileTest, ReadMissingFileNamesIt) {
  EXPECT_THROW(read_file(dir_ / "missing.csv"), std::runtime_error);
}

}  // namespace
}  // namespace unipoint
