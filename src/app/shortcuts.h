#pragma once
// The editor's keyboard shortcuts, one table: the keys, what they do (the Help panel lists
// both) and the session function each runs. Keys are GLFW's codes.

#include <array>
#include <cstddef>

#include "session/editor_state.h"

namespace app {

struct Shortcut {
  int key = 0;            // GLFW key
  int alt_key = -1;       // another key doing the same (a keypad digit), or -1
  int mods = 0;           // GLFW modifier bits that must be held (others are ignored)
  bool repeats = false;   // held down, it runs again at the keyboard's repeat rate
  const char* keys = "";  // as the Help panel shows it
  const char* what = "";  // what it does, for the Help panel
  void (*run)(session::EditorState* state) = nullptr;
};

inline constexpr size_t kShortcutCount = 20;

// The table, most specific first (Shift+Right before Right).
const std::array<Shortcut, kShortcutCount>& shortcuts();

// Runs the first shortcut of the table matching a key event (GLFW key, modifiers, whether it is a
// repeat) and returns true, or returns false when none matches.
bool run_shortcut(int key, int mods, bool repeat, session::EditorState* state);

}  // namespace app
