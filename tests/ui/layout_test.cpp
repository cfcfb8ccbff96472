// The editor's layout as pure geometry: every panel, splitter and the 3D view inside the window,
// none overlapping another, at the sizes a user has, with the user's sizes and without.

#include "ui/layout.h"

#include <vector>

#include <gtest/gtest.h>

namespace {

bool overlap(const ui::Rect& a, const ui::Rect& b) {
  const float eps = 0.01f;
  return a.x + eps < b.x + b.width && b.x + eps < a.x + a.width && a.y + eps < b.y + b.height &&
         b.y + eps < a.y + a.height;
}

// Every open rectangle: the panels, the splitters and the 3D view.
std::vector<ui::Rect> open_rects(const ui::LayoutRects& l) {
  std::vector<ui::Rect> out;
  for (const ui::Rect& r : l.slots)
    if (r.width > 0 && r.height > 0) out.push_back(r);
  for (const ui::Rect& r : l.splitters)
    if (r.width > 0 && r.height > 0) out.push_back(r);
  out.push_back(l.viewport);
  return out;
}

void expect_tiled(const ui::LayoutRects& l, float w, float h, const char* what) {
  const std::vector<ui::Rect> rects = open_rects(l);
  for (size_t i = 0; i < rects.size(); ++i) {
    const ui::Rect& r = rects[i];
    EXPECT_GE(r.x, -0.01f) << what << " rect " << i;
    EXPECT_GE(r.y, -0.01f) << what << " rect " << i;
    EXPECT_LE(r.x + r.width, w + 0.01f) << what << " rect " << i;
    EXPECT_LE(r.y + r.height, h + 0.01f) << what << " rect " << i;
    for (size_t k = 0; k < i; ++k) EXPECT_FALSE(overlap(r, rects[k])) << what << ": rects " << k << " and " << i;
  }
}

TEST(Layout, DefaultsTileTheWindowAndLeaveTheViewAtLeastSixtyPercentFrom1280) {
  for (const auto& [w, h] : std::vector<std::pair<float, float>>{
           {1280, 720}, {1366, 768}, {1400, 900}, {1600, 1000}, {1920, 1080}, {2560, 1440}}) {
    const ui::LayoutRects l = ui::compute_layout(ui::LayoutSizes{}, w, h);
    expect_tiled(l, w, h, "default");
    EXPECT_GE(l.viewport.width, 0.6f * w) << w << "x" << h;
    EXPECT_GE(l.viewport.height, 0.6f * h) << w << "x" << h;
    for (size_t s = 0; s < ui::kSlotCount; ++s) {
      EXPECT_GE(l.slots[s].width, 200.0f) << "slot " << s << " at " << w << "x" << h;
      EXPECT_GE(l.slots[s].height, 80.0f) << "slot " << s << " at " << w << "x" << h;
    }
  }
}

// Small windows (down to 200 x 160) still tile, with a 3D view of at least 64 x 64; the user's sizes are narrowed to
// fit but kept as they were, so the window growing again gives them back.
TEST(Layout, SmallWindowsAndHugeUserSizesStillTile) {
  ui::LayoutSizes huge;
  huge.left = 5000;
  huge.right = 5000;
  huge.bottom = 5000;
  for (const auto& [w, h] : std::vector<std::pair<float, float>>{{800, 600}, {400, 300}, {200, 160}}) {
    for (const ui::LayoutSizes& sizes : {ui::LayoutSizes{}, huge}) {
      const ui::LayoutRects l = ui::compute_layout(sizes, w, h);
      expect_tiled(l, w, h, "small");
      EXPECT_GE(l.viewport.width, 64.0f);
      EXPECT_GE(l.viewport.height, 64.0f);
    }
  }
  const ui::LayoutRects big = ui::compute_layout(huge, 20000, 12000);
  EXPECT_FLOAT_EQ(big.left, 5000.0f);
  EXPECT_FLOAT_EQ(big.bottom, 5000.0f);
}

TEST(Layout, CollapsingASideGivesItsWidthToTheView) {
  const ui::LayoutRects open = ui::compute_layout(ui::LayoutSizes{}, 1280, 720);
  ui::LayoutSizes closed;
  closed.left_open = false;
  const ui::LayoutRects l = ui::compute_layout(closed, 1280, 720);
  expect_tiled(l, 1280, 720, "left closed");
  EXPECT_FLOAT_EQ(l.viewport.width, open.viewport.width + open.left);
  for (ui::Slot s : {ui::Slot::kScene, ui::Slot::kSkeleton, ui::Slot::kFiles})
    EXPECT_EQ(l.slots[size_t(s)].width, 0.0f);
  EXPECT_GT(l.splitters[size_t(ui::Splitter::kLeft)].height, 0.0f);  // still there, to reopen
  closed.right_open = false;
  EXPECT_FLOAT_EQ(ui::compute_layout(closed, 1280, 720).viewport.width, 1280.0f - 2 * 6.0f);
}

TEST(Layout, TheSizesRoundTripThroughTheLayoutFile) {
  ui::LayoutSizes s;
  s.left = 251;
  s.right = 333;
  s.bottom = 140;
  s.left_split = {0.25f, 0.5f};
  s.right_split = {0.4f, 0.8f};
  s.right_open = false;
  const std::string text = ui::layout_ini_lines(s);
  ui::LayoutSizes back;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    EXPECT_TRUE(ui::read_layout_ini_line(text.substr(start, end - start).c_str(), &back)) << text;
  EXPECT_EQ(back.left, 251.0f);
  EXPECT_EQ(back.right, 333.0f);
  EXPECT_EQ(back.bottom, 140.0f);
  EXPECT_FLOAT_EQ(back.left_split[0], 0.25f);
  EXPECT_FLOAT_EQ(back.right_split[1], 0.8f);
  EXPECT_TRUE(back.left_open);
  EXPECT_FALSE(back.right_open);
  ui::LayoutSizes untouched;
  for (const char* bad : {"Left=-3", "LeftSplit=0.8,0.2", "RightOpen=7", "Colour=red", "Bottom=1e9"})
    EXPECT_FALSE(ui::read_layout_ini_line(bad, &untouched)) << bad;
  EXPECT_EQ(untouched.left, 0.0f);
}

}  // namespace
