// Eliding without ImGui: a font of 7 pixels per character, as in wrap_text_test.cpp.

#include "ui/elide_text.h"

#include <string>

#include <gtest/gtest.h>

namespace {

float seven_per_char(const char* begin, const char* end, void*) {
  float chars = 0.0f;
  for (const char* p = begin; p < end; ++p) chars += (static_cast<unsigned char>(*p) & 0xC0) == 0x80 ? 0.0f : 1.0f;
  return 7.0f * chars;
}

// What is kept of `text` in `width` pixels with a mark of `mark_chars` characters.
std::string kept(const std::string& text, float width, int mark_chars) {
  const char* end = text.data() + text.size();
  const char* cut =
      ui::elide_end(text.data(), end, width, 7.0f * static_cast<float>(mark_chars), seven_per_char, nullptr);
  EXPECT_GE(cut, text.data());
  EXPECT_LE(cut, end);
  return std::string(text.data(), cut);
}

TEST(ElideText, ATextThatFitsIsKeptWholeWithoutAMark) {
  EXPECT_EQ(kept("B_Toe_Left", 70.0f, 3), "B_Toe_Left");  // exactly 10 characters wide
  EXPECT_EQ(kept("", 0.0f, 3), "");
}

TEST(ElideText, ALongerTextKeepsTheLongestPrefixThatFitsWithTheMark) {
  // 10 characters of room: 7 of the name and "...".
  EXPECT_EQ(kept("B_LowerEyeLid_Right", 70.0f, 3), "B_Lower");
  EXPECT_EQ(kept("B_LowerEyeLid_Right", 71.0f, 3), "B_Lower");
  // An abbreviation's "." leaves room for 4 of "authored" in 5 characters.
  EXPECT_EQ(kept("authored", 35.0f, 1), "auth");
  for (float width = 0.0f; width < 140.0f; width += 3.0f) {
    const std::string k = kept("segment_123_with_a_long_tail", width, 3);
    EXPECT_LE(seven_per_char(k.data(), k.data() + k.size(), nullptr) + 21.0f, std::max(width, 21.0f)) << width;
  }
}

TEST(ElideText, NoRoomForTheMarkKeepsNothing) {
  EXPECT_EQ(kept("authored", 14.0f, 3), "");
}

TEST(ElideText, CutsOnlyBetweenWholeUtf8Characters) {
  // "é" is two bytes and one character wide: 5 characters of room keep "é" twice and "...".
  const std::string text = "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9";
  EXPECT_EQ(kept(text, 35.0f, 3), "\xc3\xa9\xc3\xa9");
  EXPECT_EQ(kept(text, 36.0f, 3), "\xc3\xa9\xc3\xa9");
}

}  // namespace
