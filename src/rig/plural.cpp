#include "rig/plural.h"

namespace rig {

std::string counted(size_t count, const char* singular, const char* plural_phrase) {
  return std::to_string(count) + " " + plural(count, singular, plural_phrase);
}

}  // namespace rig
