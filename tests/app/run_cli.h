#pragma once
// Running the rigscope executable from a test as a user's shell would: exit code, stdout and
// stderr of one command line.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace cli {

struct Outcome {
  int exit_code = -1;  // the exit status, or 128 + the signal that ended the command
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `s` quoted for /bin/sh.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command line with no standard input, capturing stdout and stderr.
inline Outcome run(const std::string& command) {
  // Unique names: ctest runs tests in parallel processes.
  static int serial = 0;
  const std::string stem =
      testing::TempDir() + "/rigscope_cli_" + std::to_string(getpid()) + "_" + std::to_string(++serial);
  const std::string out = stem + ".out", err = stem + ".err";
  const int status = std::system((command + " >" + quote(out) + " 2>" + quote(err) + " </dev/null").c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// The built rigscope executable with `args` (already quoted where needed).
inline Outcome rigscope(const std::string& args) {
  return run(quote(RIGSCOPE_EXE) + " " + args);
}

inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace cli
