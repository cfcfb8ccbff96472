#include "session/isolated_load.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "rig/parallel_for.h"
#include "rig/rig_codec.h"

namespace session {

namespace {

// The child's answer: one status byte, the payload's length, the payload (an encoded rig or an
// error sentence).
constexpr char kRig = 'R', kError = 'E';

bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// The bytes of virtual memory this process maps now (the child inherits them all).
size_t mapped_bytes() {
  unsigned long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<size_t>(pages) * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

std::string out_of_memory(size_t memory_mib) {
  return "reading it needs more memory than the import may take (" + std::to_string(memory_mib) + " MiB)";
}

// What every import child does first, with system calls only (it may run between fork and
// exec): stdout and stderr to `null_fd` (some importers print, OpenGEX's parser does, and the
// CLI's output is its own: a report or one line of error), death with the waiting parent (so a
// killed CLI leaves no runaway import; kept across exec), and no core file.
void isolate_child(int null_fd) {
  if (null_fd >= 0) {
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
  }
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
}

std::string signal_name(int sig) {
  const char* d = ::strsignal(sig);
  return "signal " + std::to_string(sig) + (d ? std::string(" (") + d + ")" : std::string());
}

}  // namespace

void serve_import(int fd, const std::string& path, const io::LoadOptions& options, size_t memory_mib) {
  // The limit counts from what this process maps now (its libraries; under AddressSanitizer
  // also the shadow memory), so that the budget is what the import itself may add.
  const size_t limit_bytes = mapped_bytes() + memory_mib * (size_t{1} << 20);
  const rlimit as{limit_bytes, limit_bytes};
  ::setrlimit(RLIMIT_AS, &as);
  // No threads in a fork of a threaded process: the conversion's loops run serially here.
  rig::run_parallel_for_serially();
  std::string answer(9, '\0');
  try {
    io::LoadResult result = io::load_rig(path, options);
    if (result.ok()) {
      answer[0] = kRig;
      rig::encode_rig(*result.rig, &answer);
    } else {
      answer[0] = kError;
      // Assimp catches the allocation failure itself and reports its bare name.
      answer += result.error.find("bad_alloc") != std::string::npos ? out_of_memory(memory_mib) : result.error;
    }
  } catch (const std::bad_alloc&) {
    answer.assign(9, '\0');
    answer[0] = kError;
    answer += out_of_memory(memory_mib);
  } catch (...) {
    answer.assign(9, '\0');
    answer[0] = kError;
    answer += "the importer failed with an unexpected exception";
  }
  const uint64_t n = answer.size() - 9;
  std::memcpy(&answer[1], &n, sizeof n);
  const bool sent = write_all(fd, answer.data(), answer.size());
  ::_exit(sent ? 0 : 3);
}

std::string import_helper_path() {
  auto usable = [](const std::string& p) { return !p.empty() && ::access(p.c_str(), X_OK) == 0; };
  if (const char* env = std::getenv("RIGSCOPE_IMPORT_HELPER"); env && usable(env)) return env;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string dir(self, static_cast<size_t>(n));
    dir = dir.substr(0, dir.rfind('/') + 1);
    if (usable(dir + "rigscope-import")) return dir + "rigscope-import";
  }
#ifdef RIGSCOPE_IMPORT_HELPER_BUILD_PATH
  if (usable(RIGSCOPE_IMPORT_HELPER_BUILD_PATH)) return RIGSCOPE_IMPORT_HELPER_BUILD_PATH;
#endif
  return {};
}

io::LoadResult load_isolated(const std::string& path, const io::LoadOptions& options, const ImportLimits& limits) {
  io::LoadResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot start the import process: ") + std::strerror(errno);
    return result;
  }
  // The helper's arguments are built before the fork: between fork and exec the child may only
  // make system calls (the parent may have threads, whose locks the child inherits held).
  const std::string helper = import_helper_path();
  const std::string memory = std::to_string(limits.memory_mib);
  const char* argv[] = {helper.c_str(), memory.c_str(), options.preserve_fbx_pivots ? "1" : "0", path.c_str(), nullptr};
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  std::fflush(nullptr);  // nothing buffered may be written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int why = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    if (null_fd >= 0) ::close(null_fd);
    result.error = std::string("cannot start the import process: ") + std::strerror(why);
    return result;
  }
  if (pid == 0) {
    isolate_child(null_fd);
    // No helper: the import runs in this fork itself.
    if (helper.empty()) serve_import(fds[1], path, options, limits.memory_mib);
    ::dup2(fds[1], 3);  // the helper's answer goes to fd 3 (dup2 clears close-on-exec there)
    ::execv(argv[0], const_cast<char* const*>(argv));
    ::_exit(127);
  }
  if (null_fd >= 0) ::close(null_fd);
  ::close(fds[1]);

  // Read the answer until the child closes the pipe or the time is up.
  using clock = std::chrono::steady_clock;
  const auto deadline =
      clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(limits.timeout_s));
  std::string answer;
  char header[9];
  size_t header_got = 0;
  uint64_t expected = 0;
  bool timed_out = false, oversized = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left < 1000 ? left : 1000));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[1 << 16];
    const ssize_t got = ::read(fds[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // end of the answer (or the child died)
    size_t used = 0;
    while (header_got < sizeof header && used < static_cast<size_t>(got)) header[header_got++] = buffer[used++];
    if (header_got == sizeof header && answer.empty() && expected == 0) {
      std::memcpy(&expected, header + 1, sizeof expected);
      // The payload was built in the child's memory, so it cannot be larger than its budget
      // (plus what a process maps to start).
      if (expected > (limits.memory_mib + 4096) * (uint64_t{1} << 20)) {
        oversized = true;
        break;
      }
      answer.reserve(static_cast<size_t>(expected));
    }
    answer.append(buffer + used, static_cast<size_t>(got) - used);
  }
  ::close(fds[0]);
  if (timed_out || oversized) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  if (timed_out) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", limits.timeout_s);
    result.error = std::string("the importer ran for more than ") + limit + " s and was stopped";
  } else if (WIFSIGNALED(status)) {
    result.error = "the importer crashed (" + signal_name(WTERMSIG(status)) + ")";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && header_got == 0) {
    result.error = "cannot start the import helper '" + helper + "'";
  } else if (oversized || header_got < sizeof header || answer.size() != expected) {
    result.error = "the import process stopped without a complete answer";
  } else if (header[0] == kError) {
    result.error = answer;
  } else if (header[0] != kRig) {
    result.error = "the import process gave an unreadable answer";
  } else {
    rig::Rig r;
    std::string why;
    if (rig::decode_rig(answer, &r, &why)) {
      result.rig = std::move(r);
    } else {
      result.error = "the import process gave a broken rig: " + why;
    }
  }
  return result;
}

}  // namespace session
