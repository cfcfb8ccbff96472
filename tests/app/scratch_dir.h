#pragma once
// A fresh, empty folder per test and process under the test's temporary directory, and a count
// of what a folder holds: how the output tests see that nothing extra was left behind.

#include <unistd.h>

#include <filesystem>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

namespace scratch {

// Creates (after removing any earlier one) ".../rigscope_NAME_PID" and returns its path.
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = testing::TempDir() + "/rigscope_" + name + "_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// How many entries `dir` holds (not recursive).
inline size_t entries(const std::string& dir) {
  return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

}  // namespace scratch
