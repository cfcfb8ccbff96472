#include "app/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "app/scratch_dir.h"

namespace {

using scratch::entries;
using scratch::fresh_dir;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(AtomicFile, WritesAndReplacesWholeLeavingNoTemporaryFile) {
  const std::string dir = fresh_dir("atomic");
  const std::string path = dir + "/settings.ini";
  EXPECT_EQ(app::write_file_atomically(path, "first version, long enough to be truncated\n"), "");
  EXPECT_EQ(app::write_file_atomically(path, "second\n"), "");
  EXPECT_EQ(read(path), "second\n");
  EXPECT_EQ(entries(dir), 1u);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNothingElse) {
  const std::string dir = fresh_dir("atomic_fail");
  const std::string path = dir + "/weights.json";
  ASSERT_EQ(app::write_file_atomically(path, "old"), "");
  // The target is a non-empty directory: the rename fails after the bytes were written.
  const std::string blocked = dir + "/blocked";
  std::filesystem::create_directories(blocked + "/inside");
  const std::string error = app::write_file_atomically(blocked, "new");
  EXPECT_NE(error.find("blocked"), std::string::npos) << error;
  EXPECT_EQ(read(path), "old");
  EXPECT_EQ(entries(dir), 2u);  // weights.json and blocked/, no temporary file
  // A folder that does not exist: nothing is created.
  EXPECT_NE(app::write_file_atomically(dir + "/missing/x.json", "x"), "");
  EXPECT_EQ(entries(dir), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
