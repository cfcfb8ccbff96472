// Wrapping at spaces without ImGui: a font of 7 pixels per character (ImGui's default font is
// monospaced at that width), lines broken only between words, and a word too long for a line
// broken after a '/' or at the last character that fits.

#include "ui/wrap_text.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

float seven_per_char(const char* begin, const char* end, void* user) {
  ++*static_cast<int*>(user);
  float chars = 0.0f;
  for (const char* p = begin; p < end; ++p) chars += (static_cast<unsigned char>(*p) & 0xC0) == 0x80 ? 0.0f : 1.0f;
  return 7.0f * chars;
}

std::vector<std::string> wrap(const std::string& text, float width) {
  std::vector<std::string> lines;
  const char* p = text.data();
  const char* end = p + text.size();
  int calls = 0;
  while (p < end) {
    const char* line_end = ui::wrap_line_end(p, end, width, seven_per_char, &calls);
    EXPECT_GT(line_end, p);  // always moves on
    if (line_end <= p) break;
    lines.emplace_back(p, line_end);
    p = ui::next_line_start(line_end, end);
  }
  return lines;
}

// The Scene panel's warning of issue 12: ImGui broke it into "... up to 6." and "0% of ...".
TEST(WrapText, BreaksOnlyAtSpacesSoNumbersStayWhole) {
  const std::string warning =
      "3 vertices have more than 4 authored influences (at most 6); the GPU keeps the 4 "
      "largest and renormalises them, dropping up to 6.0% of a vertex's weight";
  // From the width of its longest word, "renormalises" (12 characters), up.
  for (float width = 84.0f; width <= 400.0f; width += 3.0f) {
    SCOPED_TRACE(width);
    const std::vector<std::string> lines = wrap(warning, width);
    std::string joined;
    for (const std::string& line : lines) {
      EXPECT_LE(7.0f * static_cast<float>(line.size()), width) << line;
      EXPECT_NE(line.front(), ' ');
      joined += (joined.empty() ? "" : " ") + line;
      // Each line is whole words of the warning: it ends at a space of the text or at its end.
      const size_t at = warning.find(line);
      ASSERT_NE(at, std::string::npos) << line;
    }
    EXPECT_EQ(joined, warning);  // nothing lost, every break at a single space
    bool whole = false;
    for (const std::string& line : lines) whole = whole || line.find("6.0%") != std::string::npos;
    EXPECT_TRUE(whole);
  }
}

TEST(WrapText, FillsEachLineWithAsManyWordsAsFit) {
  EXPECT_EQ(wrap("aa bb cc dd", 35.0f), (std::vector<std::string>{"aa bb", "cc dd"}));
  EXPECT_EQ(wrap("aa bb cc dd", 34.0f), (std::vector<std::string>{"aa", "bb", "cc", "dd"}));
  EXPECT_EQ(wrap("aa bb", 1000.0f), (std::vector<std::string>{"aa bb"}));
  EXPECT_EQ(wrap("aa   bb", 21.0f), (std::vector<std::string>{"aa", "bb"}));  // the spaces go with the break
  EXPECT_EQ(wrap("one\ntwo three", 1000.0f), (std::vector<std::string>{"one", "two three"}));
  EXPECT_TRUE(wrap("", 100.0f).empty());
}

// A word longer than a line (a path, a long name) is broken where it must be: after its last '/'
// that fits, else at the last character that fits, never in the middle of a UTF-8 sequence, and
// by one character at a time when not even one fits.
TEST(WrapText, AWordLongerThanALineIsBrokenAfterASlashOrACharacter) {
  EXPECT_EQ(wrap("loaded '../shared/models/cesium_man.gltf'", 140.0f),
            (std::vector<std::string>{"loaded", "'../shared/models/", "cesium_man.gltf'"}));
  EXPECT_EQ(wrap("abcdefghij", 28.0f), (std::vector<std::string>{"abcd", "efgh", "ij"}));
  EXPECT_EQ(wrap("\xc3\xa9\xc3\xa9\xc3\xa9", 14.0f), (std::vector<std::string>{"\xc3\xa9\xc3\xa9", "\xc3\xa9"}));
  EXPECT_EQ(wrap("abc", 0.0f), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(wrap("ab  ", 0.0f), (std::vector<std::string>{"a", "b"}));
}

// Breaking a long word measures by bisection, not once per character.
TEST(WrapText, ALongWordIsMeasuredALogarithmicNumberOfTimes) {
  const std::string word(4000, 'x');
  int calls = 0;
  const char* line_end = ui::wrap_line_end(word.data(), word.data() + word.size(), 700.0f, seven_per_char, &calls);
  EXPECT_EQ(line_end - word.data(), 100);
  EXPECT_LT(calls, 40);
}

}  // namespace
