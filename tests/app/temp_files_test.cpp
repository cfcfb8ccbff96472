// Temporary files never outlive their writer: removed on a signal, and when a killed writer left
// one, by the next write to the same output.

#include "app/temp_files.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "app/atomic_file.h"
#include "app/scratch_dir.h"

namespace {

using scratch::entries;
using scratch::fresh_dir;

namespace fs = std::filesystem;

// A process id that names no live process: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(TempFiles, NamesHoldTheMarkerAndTheWritersPid) {
  const std::string dir = fresh_dir("temp_name");
  std::string temp, error;
  const int fd = app::create_temp_beside(dir + "/out.json", &temp, &error);
  ASSERT_GE(fd, 0) << error;
  ::close(fd);
  EXPECT_EQ(temp.rfind(dir + "/out.json" + app::kTempMarker + std::to_string(getpid()) + "-", 0), 0u) << temp;
  app::remove_temp(temp);
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

TEST(TempFiles, StaleOnesOfDeadWritersAreRemovedAndLiveOnesKept) {
  const std::string dir = fresh_dir("temp_stale");
  const std::string out = dir + "/out.json";
  const std::string stale = out + app::kTempMarker + std::to_string(dead_pid()) + "-AbC123";
  const std::string live = out + app::kTempMarker + std::to_string(getppid()) + "-XyZ789";
  const std::string other = dir + "/other.json" + app::kTempMarker + std::to_string(dead_pid()) + "-AbC123";
  for (const std::string& f : {stale, live, other}) std::ofstream(f) << "partial";
  EXPECT_EQ(app::remove_stale_temps(out), 1);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  // The next write to that output clears a stale one too.
  std::ofstream(stale) << "partial";
  EXPECT_EQ(app::write_file_atomically(out, "whole"), "");
  EXPECT_FALSE(fs::exists(stale));
  fs::remove_all(dir);
}

class TempFilesOnSignal : public ::testing::TestWithParam<int> {};

// A writer stopped by SIGINT, SIGTERM or SIGHUP removes its temporary file and still dies of
// that signal.
TEST_P(TempFilesOnSignal, RemovesTheTemporaryFileAndDiesOfTheSignal) {
  const int sig = GetParam();
  const std::string dir = fresh_dir("temp_signal");
  const pid_t child = ::fork();
  if (child == 0) {
    app::install_temp_file_cleanup();
    std::string temp, error;
    if (app::create_temp_beside(dir + "/out.json", &temp, &error) < 0) ::_exit(3);
    ::raise(sig);
    ::_exit(4);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), sig);
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, TempFilesOnSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const auto& p) { return std::string(sigabbrev_np(p.param)); });

}  // namespace
