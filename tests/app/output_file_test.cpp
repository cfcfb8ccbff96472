// app::write_output as a user's shell would drive it: inputs never written, devices, FIFOs and
// sockets written through and kept, folders refused, failed writes leaving the old file whole.

#include "app/output_file.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <gtest/gtest.h>

#include "app/scratch_dir.h"
#include "app/temp_files.h"

namespace {

using scratch::entries;
using scratch::fresh_dir;

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void put(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(OutputFile, RefusesTheInputByPathLinkHardLinkAndDotDot) {
  const std::string dir = fresh_dir("out_input");
  fs::create_directories(dir + "/sub");
  const std::string model = dir + "/model.gltf", buffer = dir + "/model.bin";
  put(model, "model");
  put(buffer, "buffer");
  fs::create_symlink(model, dir + "/link.gltf");
  fs::create_hard_link(model, dir + "/hard.gltf");
  const std::vector<std::string> inputs = {model, buffer};
  for (const std::string& out : {model, dir + "/link.gltf", dir + "/hard.gltf", dir + "/sub/../model.gltf", buffer}) {
    const std::string error = app::write_output(out, "replaced", inputs);
    EXPECT_NE(error.find("refusing to write over the input '"), std::string::npos) << out << ": " << error;
  }
  EXPECT_EQ(read(model), "model");
  EXPECT_EQ(read(buffer), "buffer");
  EXPECT_EQ(app::write_output(dir + "/other.json", "fine", inputs), "");
  EXPECT_EQ(read(dir + "/other.json"), "fine");
  // A multi-file output whose sibling would land on an input is refused whole.
  const std::string error = app::write_output({{dir + "/new.gltf", "a"}, {buffer, "b"}}, inputs);
  EXPECT_NE(error.find("refusing"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir + "/new.gltf"));
  fs::remove_all(dir);
}

TEST(OutputFile, AWriteThroughASymlinkKeepsTheLink) {
  const std::string dir = fresh_dir("out_symlink");
  put(dir + "/target.json", "old");
  fs::create_symlink(dir + "/target.json", dir + "/link.json");
  EXPECT_EQ(app::write_output(dir + "/link.json", "new", {}), "");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.json"));
  EXPECT_EQ(read(dir + "/target.json"), "new");
  EXPECT_EQ(entries(dir), 2u);
  fs::remove_all(dir);
}

TEST(OutputFile, ACharacterDeviceIsWrittenThroughAndSurvives) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  const std::string dir = fresh_dir("out_device");
  const std::string node = dir + "/null";
  ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << std::strerror(errno);
  EXPECT_EQ(app::write_output(node, std::string(1 << 20, 'x'), {}), "");
  struct stat st {};
  ASSERT_EQ(::stat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(OutputFile, DevFullIsAFailedWriteWithItsReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string error = app::write_output("/dev/full", "bytes", {});
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, AFifoWithAReaderGetsEveryByteAndOneWithoutIsRefusedAtOnce) {
  const std::string dir = fresh_dir("out_fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(app::write_output(fifo, "nobody reads", {}).find("nothing reads"), std::string::npos);
  const std::string bytes(3 << 20, 'p');  // well past the pipe's buffer
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  // The reader opens the FIFO at some point: retry the refused open until it has.
  std::string error;
  for (int i = 0; i < 500; ++i) {
    error = app::write_output(fifo, bytes, {});
    if (error.find("nothing reads") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  EXPECT_EQ(error, "");
  EXPECT_EQ(received.size(), bytes.size());
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  fs::remove_all(dir);
}

TEST(OutputFile, AListeningSocketGetsTheBytes) {
  const std::string dir = fresh_dir("out_socket");
  const std::string path = dir + "/s";
  const int server = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(server, 1), 0);
  std::string received;
  std::thread reader([&] {
    const int client = ::accept(server, nullptr, nullptr);
    char chunk[4096];
    for (ssize_t n; (n = ::read(client, chunk, sizeof chunk)) > 0;) received.append(chunk, static_cast<size_t>(n));
    ::close(client);
  });
  EXPECT_EQ(app::write_output(path, "over the socket", {}), "");
  reader.join();
  ::close(server);
  EXPECT_EQ(received, "over the socket");
  fs::remove_all(dir);
}

TEST(OutputFile, FoldersAndStreamsForSeveralPartsAreRefused) {
  const std::string dir = fresh_dir("out_folder");
  EXPECT_NE(app::write_output(dir, "x", {}).find("it is a folder"), std::string::npos);
  EXPECT_NE(app::write_output({{"/dev/null", "a"}, {dir + "/b.bin", "b"}}, {}).find("several files"),
            std::string::npos);
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

// All parts or none: a sibling that cannot be written leaves the old main file whole.
TEST(OutputFile, SeveralPartsAreWrittenAllOrNone) {
  const std::string dir = fresh_dir("out_parts");
  put(dir + "/a.gltf", "old gltf");
  EXPECT_NE(app::write_output({{dir + "/a.gltf", "new gltf"}, {dir + "/missing/a.bin", "bin"}}, {}), "");
  EXPECT_EQ(read(dir + "/a.gltf"), "old gltf");
  EXPECT_EQ(entries(dir), 1u);
  EXPECT_EQ(app::write_output({{dir + "/a.gltf", "new gltf"}, {dir + "/a.bin", "bin"}}, {}), "");
  EXPECT_EQ(read(dir + "/a.gltf"), "new gltf");
  EXPECT_EQ(read(dir + "/a.bin"), "bin");
  EXPECT_EQ(entries(dir), 2u);
  fs::remove_all(dir);
}

// A file size limit (a full disk for this process): the write fails with its reason, the old
// file stays, no temporary file is left. Run in a child: the limit is process-wide.
TEST(OutputFile, AFileSizeLimitFailsTheWriteAndKeepsTheOldFile) {
  const std::string dir = fresh_dir("out_fsize");
  const std::string path = dir + "/w.json";
  put(path, "old contents");
  const pid_t child = ::fork();
  if (child == 0) {
    app::install_temp_file_cleanup();  // SIGXFSZ ignored: the write returns EFBIG
    rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error = app::write_output(path, std::string(1 << 20, 'n'), {});
    ::_exit(error.find("File too large") != std::string::npos ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(read(path), "old contents");
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(OutputFile, ANewFileGetsTheUsualModeAndAReplacedOneKeepsItsOwn) {
  const std::string dir = fresh_dir("out_mode");
  const mode_t mask = ::umask(022);
  EXPECT_EQ(app::write_output(dir + "/new.json", "x", {}), "");
  put(dir + "/private.json", "y");
  ::chmod((dir + "/private.json").c_str(), 0600);
  EXPECT_EQ(app::write_output(dir + "/private.json", "z", {}), "");
  ::umask(mask);
  struct stat st {};
  ::stat((dir + "/new.json").c_str(), &st);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  ::stat((dir + "/private.json").c_str(), &st);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  fs::remove_all(dir);
}

}  // namespace
