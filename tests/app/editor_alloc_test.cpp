// A whole editor frame allocates nothing once warmed up: the real editor loop (pose, uploads,
// ImGui panels, drawing) runs under a counting operator new and counting ImGui allocators.
// Runs under xvfb-run (tests/CMakeLists.txt).

#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "alloc_counter.h"
#include "app/editor.h"
#include "ui/panels.h"

namespace {
// ImGui allocates through its own functions (malloc by default): count those too.
void* counted_imgui_alloc(size_t size, void*) {
  alloc_counter::note();
  return std::malloc(size);
}
void counted_imgui_free(void* p, void*) {
  std::free(p);
}
}  // namespace

namespace {

long allocations_over_frames(const std::string& source, const std::string& joint, render::ViewMode view, bool bones) {
  ImGui::SetAllocatorFunctions(counted_imgui_alloc, counted_imgui_free, nullptr);
  long counted = -1;
  app::EditorArgs args;
  args.source = source;
  // A fixed step makes the frames the same every run; 130 frames of warm-up play every clip
  // here (2 s at most) through once, so ImGui's draw lists have met their longest texts.
  args.frames = 170;
  args.fixed_step_s = 1.0f / 60.0f;
  args.width = 1280;
  args.height = 720;
  args.joint = joint;
  args.view = view;
  args.scheme = rig::Scheme::kTwoBone;
  args.play = true;
  args.bones = bones;
  args.on_frame = [&](int frame) {
    if (frame == 130) {
      alloc_counter::allocations = 0;
      alloc_counter::counting = true;
    } else if (frame == 160) {
      alloc_counter::counting = false;
      counted = alloc_counter::allocations.load();
    }
  };
  EXPECT_EQ(app::run_editor(args), 0);
  return counted;
}

// The first time ImGui shows a window (a joint's hover tooltip, say) it allocates it once; the
// test's X screen puts the pointer outside the editor window (tests/CMakeLists.txt), and bones
// are hidden in one run as well, so no tooltip can appear halfway through a count.
TEST(EditorAllocation, PlayingFramesAllocateNothing) {
  EXPECT_EQ(allocations_over_frames("demo:mannequin", "thigh_l", render::ViewMode::kHeatmap, true), 0);
  EXPECT_EQ(allocations_over_frames("demo:arm", "", render::ViewMode::kShaded, false), 0);
  EXPECT_EQ(allocations_over_frames("demo:tentacle", "segment_150", render::ViewMode::kDominant, true), 0);
  // The lbs-dqs view builds the other method's palette and measures the gap at every pose.
  EXPECT_EQ(allocations_over_frames("demo:mannequin", "", render::ViewMode::kSkinningGap, true), 0);
}

// Hovering a Joint plot draws its cursor line and a tooltip with the value sampled at the
// cursor's time every frame: that allocates nothing either. A first run finds where the rotation
// plot lies once the panel is scrolled to it; the counted run holds the cursor on its curves.
TEST(EditorAllocation, HoveringAJointPlotAllocatesNothing) {
  const std::string script = testing::TempDir() + "/rigscope_alloc_hover.txt";
  const std::string scroll = "1 move 1130 400\n2 scroll -5\n";
  std::ofstream(script, std::ios::trunc) << scroll;
  app::EditorArgs find;
  find.source = "demo:mannequin";
  find.joint = "thigh_l";
  find.width = 1280;
  find.height = 720;
  find.frames = 10;
  find.script = script;
  ui::PlotGeometry plot;
  find.on_frame = [&](int) { plot = ui::joint_panel_plot(rig::Channel::kRotation); };
  ASSERT_EQ(app::run_editor(find), 0);
  ASSERT_TRUE(plot.visible) << "the rotation plot is not in view after the scroll";
  const float x = plot.rect.x + 0.4f * plot.rect.width, y = plot.rect.y + 0.4f * plot.rect.height;
  std::ofstream(script, std::ios::trunc) << scroll << "3 move " << x << " " << y << "\n";

  ImGui::SetAllocatorFunctions(counted_imgui_alloc, counted_imgui_free, nullptr);
  app::EditorArgs args = find;
  args.frames = 170;
  args.fixed_step_s = 1.0f / 60.0f;
  args.play = true;
  long counted = -1;
  bool hovering = false;
  args.on_frame = [&](int frame) {
    if (frame == 130) {
      const ImVec2 mouse = ImGui::GetIO().MousePos;
      const ui::PlotGeometry& now = ui::joint_panel_plot(rig::Channel::kRotation);
      hovering = now.visible && now.rect.contains(mouse.x, mouse.y) && ImGui::IsAnyItemHovered();
      alloc_counter::allocations = 0;
      alloc_counter::counting = true;
    } else if (frame == 160) {
      alloc_counter::counting = false;
      counted = alloc_counter::allocations.load();
    }
  };
  EXPECT_EQ(app::run_editor(args), 0);
  EXPECT_TRUE(hovering) << "the cursor is not on the plot";
  EXPECT_EQ(counted, 0);
}

TEST(EditorAllocation, TheCounterSeesAllocations) {
  alloc_counter::allocations = 0;
  alloc_counter::counting = true;
  void* p = ImGui::MemAlloc(16);
  std::string* s = new std::string(100, 'x');
  alloc_counter::counting = false;
  ImGui::MemFree(p);
  delete s;
  EXPECT_GE(alloc_counter::allocations.load(), 2);
}

}  // namespace
