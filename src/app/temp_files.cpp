#include "app/temp_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace app {

namespace {

// The registry the signal handler reads: fixed slots, no allocation. A slot is claimed (free ->
// claimed), its path written, then published (claimed -> live); the handler reads live slots only.
// rigscope writes at most a handful of files at once.
constexpr int kSlots = 32;
enum SlotState : int { kFree = 0, kClaimed = 1, kLive = 2 };
struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
Slot g_slots[kSlots];

void register_temp(const std::string& path) {
  if (path.size() >= PATH_MAX) return;  // mkostemp would have refused it already
  for (Slot& slot : g_slots) {
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.state.store(kLive, std::memory_order_release);
    return;
  }
}

void write_stderr(const char* text) {
  const ssize_t ignored = ::write(2, text, std::strlen(text));
  (void)ignored;
}

extern "C" void on_fatal_signal(int sig) {
  for (Slot& slot : g_slots)
    if (slot.state.load(std::memory_order_acquire) == kLive) ::unlink(slot.path);
  write_stderr(sig == SIGINT    ? "rigscope: interrupted (SIGINT)\n"
               : sig == SIGTERM ? "rigscope: interrupted (SIGTERM)\n"
                                : "rigscope: interrupted (SIGHUP)\n");
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

std::string name_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string folder_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

void install_temp_file_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, sig);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
  ::signal(SIGXFSZ, SIG_IGN);
  ::signal(SIGPIPE, SIG_IGN);
}

int create_temp_beside(const std::string& path, std::string* temp_path, std::string* error) {
  std::string name = path + kTempMarker + std::to_string(::getpid()) + "-XXXXXX";
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  // Blocked while the name is registered, so that a signal cannot land between the file's
  // creation and its registration and leave it behind.
  sigset_t block, old;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  ::pthread_sigmask(SIG_BLOCK, &block, &old);
  const int fd = ::mkostemp(buffer.data(), O_CLOEXEC);
  const int saved = errno;
  if (fd >= 0) register_temp(buffer.data());
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (fd < 0) {
    *error = "cannot create a file beside '" + path + "': " + std::strerror(saved);
    return -1;
  }
  *temp_path = buffer.data();
  return fd;
}

void forget_temp(const std::string& temp_path) {
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) == kLive && temp_path == slot.path) {
      slot.state.store(kFree, std::memory_order_release);
      return;
    }
  }
}

void remove_temp(const std::string& temp_path) {
  ::unlink(temp_path.c_str());
  forget_temp(temp_path);
}

int remove_stale_temps(const std::string& path) {
  const std::string folder = folder_of(path);
  const std::string prefix = name_of(path) + kTempMarker;
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return 0;
  std::vector<std::string> stale;
  while (const dirent* entry = ::readdir(dir)) {
    const char* name = entry->d_name;
    if (std::strncmp(name, prefix.c_str(), prefix.size()) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name + prefix.size(), &end, 10);
    if (pid <= 0 || end == name + prefix.size() || *end != '-' || std::strlen(end) != 7) continue;
    if (pid == ::getpid()) continue;                                          // ours, live
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // running (or not ours to ask)
    stale.push_back(folder + "/" + name);
  }
  ::closedir(dir);
  int removed = 0;
  for (const std::string& file : stale) removed += ::unlink(file.c_str()) == 0;
  return removed;
}

}  // namespace app
