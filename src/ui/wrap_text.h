#pragma once
// Text wrapped at spaces only. ImGui's own wrapping (TextWrapped, PushTextWrapPos) also breaks
// after '.', ',', ';', '!' and '?', and anywhere in a word that does not fit, which splits a
// warning's "6.0%" into "6." and "0%"; the panels that show sentences and paths use this instead.

namespace ui {

// Measures the text [begin, end) in pixels on one line; `user` is the caller's.
using MeasureText = float (*)(const char* begin, const char* end, void* user);

// Returns where the line that starts at `begin` ends so that [begin, result) fits in `width`
// pixels: at the last space (or at the first '\n') that lets it fit, or at `end`. When even the
// first word does not fit, the word is broken after its last '/' that fits (a path), else at the
// last character that fits (whole UTF-8 sequences), and always after one character at least, so
// the caller advances however narrow `width` is. Returns `begin` only when begin == end. The
// caller starts the next line at next_line_start(result, end).
const char* wrap_line_end(const char* begin, const char* end, float width, MeasureText measure, void* user);

// Skips the spaces and the one '\n' where a line was broken: the start of the next line.
const char* next_line_start(const char* line_end, const char* end);

// Draws [begin, end) (end null: up to the terminating zero) broken by wrap_line_end: the first
// line in what is left of the cursor's line (so it may follow SameLine), the others from the
// left edge, each as wide as the window's content region. Allocates nothing.
void text_wrapped_at_spaces(const char* begin, const char* end = nullptr);

// The same within `width` pixels for every line (a tooltip, which sizes itself to its text).
void text_wrapped_at_spaces(const char* begin, const char* end, float width);

}  // namespace ui
