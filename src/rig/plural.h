#pragma once
// Counted nouns for the text people read (warnings, the inspect report, the panels): "1 clip",
// "2 clips", "0 clips", so that no sentence says "1 clips" or "1 vertices lie".

#include <cstddef>
#include <string>

namespace rig {

// Returns `singular` when `count` is 1 and `plural` otherwise (0 takes the plural: "0 clips").
// Returns one of the caller's pointers and allocates nothing, so a panel may call it every frame.
inline const char* plural(size_t count, const char* singular, const char* plural_form) {
  return count == 1 ? singular : plural_form;
}

// Returns the count in decimal, a space and the phrase that agrees with it: counted(1, "vertex
// lies", "vertices lie") is "1 vertex lies", counted(3, ...) "3 vertices lie". Allocates; for
// messages built once, at load.
std::string counted(size_t count, const char* singular, const char* plural);

}  // namespace rig
