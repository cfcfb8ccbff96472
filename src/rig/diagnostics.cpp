#include "rig/diagnostics.h"

namespace rig {

int count_code(const Diagnostics& diagnostics, const std::string& code) {
  int n = 0;
  for (const Diagnostic& d : diagnostics) n += d.code == code ? 1 : 0;
  return n;
}

}  // namespace rig
