#include "ui/elide_text.h"

#include <cstring>

#include <imgui.h>

namespace ui {

namespace {

bool utf8_continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

float measure_imgui(const char* begin, const char* end, void*) {
  return ImGui::CalcTextSize(begin, end, false, -1.0f).x;
}

}  // namespace

const char* elide_end(const char* begin, const char* end, float width, float mark_width, MeasureText measure,
                      void* user) {
  if (measure(begin, end, user) <= width) return end;
  // The longest prefix of whole characters that fits with the mark, by bisection over bytes.
  const char* lo = begin;
  const char* hi = end;
  while (lo < hi) {
    const char* mid = lo + (hi - lo + 1) / 2;
    while (mid < hi && utf8_continuation(*mid)) ++mid;  // hi is always at a character's start
    if (measure(begin, mid, user) + mark_width <= width) {
      lo = mid;
    } else {
      hi = mid - 1;
      while (hi > lo && hi < end && utf8_continuation(*hi)) --hi;
    }
  }
  return lo;
}

bool elide_to_width(const char* text, float width, char* out, size_t size, const char* mark) {
  if (size == 0) return false;
  const char* end = text + std::strlen(text);
  const float mark_width = ImGui::CalcTextSize(mark).x;
  const char* cut = elide_end(text, end, width, mark_width, measure_imgui, nullptr);
  const size_t mark_len = cut < end ? std::strlen(mark) : 0;
  size_t kept = static_cast<size_t>(cut - text);
  if (kept + mark_len + 1 > size) kept = size > mark_len + 1 ? size - mark_len - 1 : 0;
  while (kept > 0 && utf8_continuation(text[kept])) --kept;
  std::memcpy(out, text, kept);
  if (mark_len > 0 && kept + mark_len + 1 <= size) {
    std::memcpy(out + kept, mark, mark_len);
    kept += mark_len;
  }
  out[kept] = '\0';
  return cut < end || static_cast<size_t>(end - text) > kept;
}

bool text_elided(const char* text, float width) {
  if (width <= 0.0f) width = ImGui::GetContentRegionAvail().x;
  char shown[256];
  const bool cut = elide_to_width(text, width, shown, sizeof shown);
  ImGui::TextUnformatted(shown);
  if (cut && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    text_wrapped_at_spaces(text, nullptr, ImGui::GetFontSize() * 32.0f);
    ImGui::EndTooltip();
  }
  return cut;
}

}  // namespace ui
