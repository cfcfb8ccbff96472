#pragma once
// The subcommands of the rigscope executable. Each returns the process exit code: 0 on success,
// 2 on bad input after printing one line "rigscope: ..." to stderr.

#include <string>

#include "rig/schemes.h"

namespace app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

struct InspectArgs {
  std::string source;  // file path or demo:NAME
  bool json = false;
  rig::Candidates candidates = rig::Candidates::kBones;
};

// `rigscope inspect`: prints the report of the rig as text or JSON to stdout.
int run_inspect(const InspectArgs& args);

struct WeightsArgs {
  std::string source;
  rig::Scheme scheme = rig::Scheme::kTwoBone;
  rig::Candidates candidates = rig::Candidates::kBones;
  std::string output;  // JSON file; written to a temporary file first and renamed into place
};

// `rigscope weights`: writes every vertex's weights under one scheme as JSON.
int run_weights(const WeightsArgs& args);

// Prints "rigscope: cannot load 'SOURCE': REASON" to stderr and returns kExitBadInput.
int report_load_failure(const std::string& source, const std::string& reason);

}  // namespace app
