#pragma once
// Text cut to a width with a mark ("..." or an abbreviation's ".") where it does not fit, for
// the places where wrapping would not do: a tree row, a table cell or header, a button-like
// label. Whoever elides shows the whole text in a tooltip, so that nothing is cut silently.

#include <cstddef>

#include "ui/wrap_text.h"

namespace ui {

// Where [begin, end) is cut so that the kept part followed by the mark (`mark_width` pixels
// wide) fits in `width` pixels: `end` when the whole text fits without the mark, else the end of
// the longest run of whole UTF-8 characters that fits with it (`begin` when none does).
// `measure` measures a run of text on one line; `user` is the caller's.
const char* elide_end(const char* begin, const char* end, float width, float mark_width, MeasureText measure,
                      void* user);

// Writes `text` into `out` (`size` bytes, always terminated when size > 0) cut to fit `width`
// pixels in ImGui's current font, followed by `mark` when it was cut. Returns whether it was cut.
// Allocates nothing.
bool elide_to_width(const char* text, float width, char* out, size_t size, const char* mark = "...");

// Draws `text` on one line within `width` pixels (0 or less: up to the content region's right
// edge), cut with "..." when it does not fit; hovering a cut text shows all of it in a tooltip.
// Returns whether it was cut. Texts longer than 255 bytes are cut there as well.
bool text_elided(const char* text, float width = 0.0f);

}  // namespace ui
