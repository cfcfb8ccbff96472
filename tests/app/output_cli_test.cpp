// Outputs never destroy data, seen from the shell: rigscope refuses to write over its input,
// writes through devices, FIFOs and standard output, fails cleanly on a full disk, and leaves
// the old output whole (and no temporary file) when it is killed or raced.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_cli.h"
#include "app/scratch_dir.h"

namespace {

using scratch::entries;
using scratch::fresh_dir;

namespace fs = std::filesystem;
using namespace cli;

const std::string kModels = RIGSCOPE_ASSIMP_MODELS;
const std::string kShared = RIGSCOPE_SHARED_MODELS;

void copy_into(const std::string& file, const std::string& dir) {
  fs::copy_file(file, dir + "/" + fs::path(file).filename().string(), fs::copy_options::overwrite_existing);
}

void expect_refused(const Outcome& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what;
  EXPECT_EQ(count_lines(r.err), 1) << what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("rigscope: refusing to write over the input '", 0), 0u) << what << ": " << r.err;
}

// weights, render and export with the output on the model itself, through a symlink, a hard
// link and "dir/../M": refused, the model byte for byte as it was.
TEST(OutputCli, NoCommandWritesOverItsInput) {
  const std::string model = kModels + "/glTF2/simple_skin/simple_skin.gltf";
  if (!fs::exists(model)) GTEST_SKIP() << model << " is not installed";
  const std::string dir = fresh_dir("outcli_input");
  fs::create_directories(dir + "/sub");
  copy_into(model, dir);
  const std::string m = dir + "/simple_skin.gltf";
  const std::string before = slurp(m);
  fs::create_symlink(m, dir + "/link.gltf");
  fs::create_hard_link(m, dir + "/hard.gltf");
  for (const std::string& out : {m, dir + "/link.gltf", dir + "/hard.gltf", dir + "/sub/../simple_skin.gltf"}) {
    for (const std::string command : {"weights", "render", "export"})
      expect_refused(rigscope(command + " " + quote(m) + " --output=" + quote(out)), command + " to " + out);
    EXPECT_EQ(slurp(m), before) << out;
  }
  EXPECT_EQ(entries(dir), 4u);  // the model, its two links and sub/: nothing else
  fs::remove_all(dir);
}

// The files the import opened beside the model are inputs too: a glTF's buffer, an .md5anim.
TEST(OutputCli, FilesTheModelReferencesAreInputsToo) {
  const std::string gltf = kShared + "/interpolation_test.gltf", md5 = kModels + "/MD5/SimpleCube.md5mesh";
  if (!fs::exists(gltf) || !fs::exists(md5)) GTEST_SKIP() << "interpolation_test.gltf or SimpleCube.md5mesh is absent";
  const std::string dir = fresh_dir("outcli_referenced");
  copy_into(gltf, dir);
  copy_into(kShared + "/interpolation_test.bin", dir);
  copy_into(md5, dir);
  copy_into(std::string(RIGSCOPE_TEST_ASSETS) + "/SimpleCube.md5anim", dir);
  const std::string bin = slurp(dir + "/interpolation_test.bin"), anim = slurp(dir + "/SimpleCube.md5anim");
  expect_refused(rigscope("weights " + quote(dir + "/interpolation_test.gltf") +
                          " --output=" + quote(dir + "/interpolation_test.bin")),
                 "weights over the .bin");
  expect_refused(rigscope("export " + quote(dir + "/SimpleCube.md5mesh") +
                          " --format=glb2 --output=" + quote(dir + "/SimpleCube.md5anim")),
                 "export over the .md5anim");
  // The .md5anim was read: the clip is there.
  const Outcome inspect = rigscope("inspect --json " + quote(dir + "/SimpleCube.md5mesh"));
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_EQ(nlohmann::json::parse(inspect.out)["clips"].size(), 1u);
  EXPECT_EQ(slurp(dir + "/interpolation_test.bin"), bin);
  EXPECT_EQ(slurp(dir + "/SimpleCube.md5anim"), anim);
  fs::remove_all(dir);
}

TEST(OutputCli, ADeviceNodeIsWrittenThroughAndStaysADevice) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  const std::string dir = fresh_dir("outcli_device");
  const std::string node = dir + "/null";
  ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  for (const std::string command : {"weights demo:arm", "export demo:arm --format=assbin"}) {
    const Outcome r = rigscope(command + " --output=" + quote(node));
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    struct stat st {};
    ASSERT_EQ(::stat(node.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << command;
  }
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(OutputCli, StandardOutputTakesJsonAndPng) {
  const Outcome dash = rigscope("weights demo:arm --output=-");
  ASSERT_EQ(dash.exit_code, 0) << dash.err;
  EXPECT_EQ(nlohmann::json::parse(dash.out)["scheme"], "two-bone");
  const Outcome glb = rigscope("export demo:arm --format=glb2 --output=-");
  ASSERT_EQ(glb.exit_code, 0) << glb.err;
  EXPECT_EQ(glb.out.substr(0, 4), "glTF");
  const Outcome two_files = rigscope("export demo:arm --format=gltf2 --output=-");
  EXPECT_EQ(two_files.exit_code, 2);
  EXPECT_NE(two_files.err.find("several files"), std::string::npos) << two_files.err;
  // /dev/stdout into a pipe: written through, the pipe's reader gets all of it.
  const Outcome piped = run("{ " + quote(RIGSCOPE_EXE) + " weights demo:arm --output=/dev/stdout | wc -c; }");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(std::stoul(piped.out), dash.out.size());
  if (fs::exists("/usr/bin/xvfb-run")) {
    const Outcome png = run("xvfb-run -a -s '-screen 0 640x480x24' " + quote(RIGSCOPE_EXE) +
                            " render demo:arm --resolution=64,48 --output=-");
    ASSERT_EQ(png.exit_code, 0) << png.err;
    EXPECT_EQ(png.out.substr(0, 8), "\x89PNG\r\n\x1a\n");
  }
}

TEST(OutputCli, AFifoWithAReaderIsWrittenThroughAndNoneIsNeverAHang) {
  const std::string dir = fresh_dir("outcli_fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string got = dir + "/got";
  for (const std::string command : {"weights demo:arm", "export demo:arm --format=glb2"}) {
    const Outcome r = run("cat " + quote(fifo) + " > " + quote(got) + " & " + quote(RIGSCOPE_EXE) + " " + command +
                          " --output=" + quote(fifo) + " ; code=$?; wait; exit $code");
    // The reader may not have opened the FIFO yet: then rigscope says so instead of waiting.
    if (r.exit_code == 2 && r.err.find("nothing reads") != std::string::npos) continue;
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_GT(fs::file_size(got), 100u) << command;
  }
  for (const std::string command :
       {"weights demo:arm", "export demo:arm --format=glb2", "export demo:arm --format=gltf2"}) {
    const Outcome r = run("timeout 30 " + quote(RIGSCOPE_EXE) + " " + command + " --output=" + quote(fifo));
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
  }
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  fs::remove_all(dir);
}

TEST(OutputCli, AFullDiskAFileSizeLimitAndAFolderAreExitTwo) {
  if (fs::exists("/dev/full")) {
    const Outcome r = rigscope("weights demo:arm --output=/dev/full");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "rigscope: cannot write '/dev/full': No space left on device\n");
  }
  const std::string dir = fresh_dir("outcli_full");
  const std::string out = dir + "/w.json";
  { std::ofstream(out) << "old"; }
  for (const std::string command : {"weights synthetic:20000x20", "export synthetic:20000x20 --format=assbin"}) {
    const Outcome r = run("ulimit -f 16; " + quote(RIGSCOPE_EXE) + " " + command + " --output=" + quote(out));
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, "rigscope: cannot write '" + out + "': File too large\n") << command;
    EXPECT_EQ(slurp(out), "old") << command;
    EXPECT_EQ(entries(dir), 1u) << command;
  }
  const Outcome folder = rigscope("weights demo:arm --output=" + quote(dir));
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_EQ(folder.err, "rigscope: cannot write '" + dir + "': it is a folder\n");
  fs::remove_all(dir);
}

// Two assbin exports of one rig to one path are the same but for the time Assimp writes into the
// first 44 bytes ("ASSIMP.binary-dump." and asctime). Compared without gtest's diff of 20 MB.
bool same_assbin(const std::string& a, const std::string& b) {
  constexpr size_t kHeader = 44;
  return a.size() == b.size() && a.size() > kHeader && a.compare(kHeader, std::string::npos, b, kHeader) == 0;
}

// Starts rigscope with `args` (no shell) with stdout and stderr to /dev/null.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(RIGSCOPE_EXE));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(RIGSCOPE_EXE, argv.data());
    ::_exit(127);
  }
  return child;
}

int wait_for(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

// kill -9 at points spread over a large export: the old output is whole (or the new one is,
// when the rename came first), and the next export removes what the killed ones left.
TEST(OutputCli, AnExportKilledAnywhereLeavesTheOldOutputWhole) {
  const std::string dir = fresh_dir("outcli_kill");
  const std::string out = dir + "/rig.assbin";  // assbin holds its own path: one name throughout
  const std::vector<std::string> big = {"export", "synthetic:600000x60", "--output=" + out};
  ASSERT_EQ(rigscope("export synthetic:600000x60 --output=" + quote(out)).exit_code, 0);
  const std::string fresh = slurp(out);
  ASSERT_EQ(rigscope("export demo:arm --output=" + quote(out)).exit_code, 0);
  const std::string old = slurp(out);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(WEXITSTATUS(wait_for(spawn(big))), 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  { std::ofstream(out, std::ios::binary) << old; }
  int killed = 0;
  for (int i = 1; i <= 9; ++i) {
    const pid_t child = spawn(big);
    std::this_thread::sleep_for(std::chrono::duration<double>(run_s * i / 10.0));
    ::kill(child, SIGKILL);
    killed += WIFSIGNALED(wait_for(child));
    const std::string now = slurp(out);
    EXPECT_TRUE(now == old || same_assbin(now, fresh))
        << "after a kill at " << i * 10 << "% the output is " << now.size() << " bytes";
    { std::ofstream(out, std::ios::binary) << old; }
  }
  EXPECT_GE(killed, 5) << "most kills should land before the export ends";
  ASSERT_EQ(WEXITSTATUS(wait_for(spawn(big))), 0);
  EXPECT_TRUE(same_assbin(slurp(out), fresh));
  EXPECT_EQ(entries(dir), 1u) << "the temporary files of killed exports are removed by the next one";
  fs::remove_all(dir);
}

TEST(OutputCli, TwoConcurrentExportsLeaveOneCompleteFile) {
  const std::string dir = fresh_dir("outcli_race");
  const std::string out = dir + "/rig.assbin";
  ASSERT_EQ(rigscope("export synthetic:200000x60 --output=" + quote(out)).exit_code, 0);
  const std::string reference = slurp(out);
  ASSERT_EQ(rigscope("export demo:arm --output=" + quote(out)).exit_code, 0);
  const std::vector<std::string> args = {"export", "synthetic:200000x60", "--output=" + out};
  const pid_t a = spawn(args), b = spawn(args);
  EXPECT_EQ(WEXITSTATUS(wait_for(a)), 0);
  EXPECT_EQ(WEXITSTATUS(wait_for(b)), 0);
  EXPECT_TRUE(same_assbin(slurp(out), reference));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

// True once `pid` catches SIGINT (its SigCgt mask in /proc has bit 1 set): rigscope installs its
// handlers first thing in main, so from then on it is at work.
bool catches_sigint(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1;
  return false;
}

// SIGINT during long work: the command stops at once with one line, dies of the signal (so the
// shell sees an interrupt), and leaves no output and no temporary file.
TEST(OutputCli, SigintCancelsLongWorkCleanly) {
  const std::string dir = fresh_dir("outcli_sigint");
  const std::string out = dir + "/w.json";
  const std::string err = dir + "/err";
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT, 0600);
    ::dup2(fd, 2);
    // The largest synthetic rig: seconds of building and weighting in this process.
    ::execl(RIGSCOPE_EXE, RIGSCOPE_EXE, "weights", "synthetic:1000000x64", ("--output=" + out).c_str(), nullptr);
    ::_exit(127);
  }
  for (int i = 0; i < 2000 && !catches_sigint(child); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(child, SIGINT);
  const int status = wait_for(child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status) << ": it ended before the interrupt";
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(slurp(err), "rigscope: interrupted (SIGINT)\n");
  EXPECT_EQ(entries(dir), 1u);  // the stderr file only
  fs::remove_all(dir);
}

}  // namespace
