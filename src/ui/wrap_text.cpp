#include "ui/wrap_text.h"

#include <cstring>

#include <imgui.h>
#include <imgui_internal.h>

namespace ui {

namespace {

bool utf8_continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The end of the character that starts at `p`.
const char* next_char(const char* p, const char* end) {
  ++p;
  while (p < end && utf8_continuation(*p)) ++p;
  return p;
}

// Breaks a word [begin, word_end) that is wider than `width` on its own.
const char* break_word(const char* begin, const char* word_end, float width, MeasureText measure, void* user) {
  // The longest run of whole characters that fits, found by bisection over byte offsets.
  const char* fits = next_char(begin, word_end);  // one character at least
  const char* lo = fits;
  const char* hi = word_end;
  while (lo < hi) {
    const char* mid = lo + (hi - lo + 1) / 2;
    while (mid > lo && mid < word_end && utf8_continuation(*mid)) --mid;
    if (mid == lo) break;
    if (measure(begin, mid, user) <= width) {
      fits = lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  // A path reads best broken after a separator.
  for (const char* p = fits; p > begin + 1; --p)
    if (p[-1] == '/' || p[-1] == '\\') return p;
  return fits;
}

float measure_imgui(const char* begin, const char* end, void*) {
  return ImGui::CalcTextSize(begin, end, false, -1.0f).x;
}

// Whether the cursor follows an item on its line (SameLine) rather than starting one.
bool mid_line() {
  const ImGuiWindow* w = ImGui::GetCurrentWindow();
  return w->DC.CursorPos.x > w->Pos.x + w->DC.Indent.x + w->DC.ColumnsOffset.x + 0.5f;
}

void draw_lines(const char* begin, const char* end, float fixed_width) {
  if (!end) end = begin + std::strlen(begin);
  if (fixed_width <= 0.0f && begin < end && mid_line()) {
    // After SameLine with too little room for the first word: start below rather than break it.
    const char* word_end = begin;
    while (word_end < end && *word_end != ' ' && *word_end != '\n') ++word_end;
    if (measure_imgui(begin, word_end, nullptr) > ImGui::GetContentRegionAvail().x) ImGui::NewLine();
  }
  // One item per line, with no item spacing between the lines of one paragraph: they read as the
  // lines of TextWrapped do.
  const char* line = begin;
  do {
    const float width = fixed_width > 0.0f ? fixed_width : ImGui::GetContentRegionAvail().x;
    const char* line_end = wrap_line_end(line, end, width, measure_imgui, nullptr);
    const char* next = next_line_start(line_end, end);
    const bool last = next >= end;
    if (!last) ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(ImGui::GetStyle().ItemSpacing.x, 0.0f));
    ImGui::TextUnformatted(line, line_end);
    if (!last) ImGui::PopStyleVar();
    line = next;
  } while (line < end);
}

}  // namespace

const char* wrap_line_end(const char* begin, const char* end, float width, MeasureText measure, void* user) {
  if (begin >= end) return begin;
  const char* fitted = nullptr;  // the end of the longest run of whole words that fits
  const char* p = begin;
  while (true) {
    const char* word_end = p;
    while (word_end < end && *word_end != ' ' && *word_end != '\n') ++word_end;
    if (measure(begin, word_end, user) > width) break;
    fitted = word_end;
    if (word_end >= end || *word_end == '\n') return word_end;
    p = word_end;
    while (p < end && *p == ' ') ++p;
    if (p >= end) return word_end;  // only spaces follow
    if (*p == '\n') return p;
  }
  if (fitted) return fitted;
  const char* word_end = begin;
  while (word_end < end && *word_end != ' ' && *word_end != '\n') ++word_end;
  if (word_end == begin) return next_char(begin, end);  // a line of spaces: move on
  return break_word(begin, word_end, width, measure, user);
}

const char* next_line_start(const char* line_end, const char* end) {
  const char* p = line_end;
  while (p < end && *p == ' ') ++p;
  if (p < end && *p == '\n') ++p;
  return p;
}

void text_wrapped_at_spaces(const char* begin, const char* end) {
  draw_lines(begin, end, 0.0f);
}

void text_wrapped_at_spaces(const char* begin, const char* end, float width) {
  draw_lines(begin, end, width > 1.0f ? width : 1.0f);
}

}  // namespace ui
