#pragma once
// Warnings about bad or surprising data that travel with a loaded rig.

#include <string>
#include <vector>

namespace rig {

// One finding about the data: `code` is a stable dotted identifier for tools and tests
// ("weights.sum", "clip.ticks_per_second"), `message` a sentence for a person.
struct Diagnostic {
  std::string code;
  std::string message;
};

using Diagnostics = std::vector<Diagnostic>;

// Returns how many diagnostics carry `code`.
int count_code(const Diagnostics& diagnostics, const std::string& code);

}  // namespace rig
