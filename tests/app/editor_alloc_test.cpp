// A whole editor frame allocates nothing once warmed up: the real editor loop (pose, uploads,
// ImGui panels, drawing) runs under a counting operator new and counting ImGui allocators.
// Runs under xvfb-run (tests/CMakeLists.txt).

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/editor.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_imgui_alloc(size_t size, void*) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size);
}
void counted_imgui_free(void* p, void*) { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

long allocations_over_frames(const std::string& source, const std::string& joint, const std::string& view,
                             bool bones) {
  ImGui::SetAllocatorFunctions(counted_imgui_alloc, counted_imgui_free, nullptr);
  long counted = -1;
  app::EditorArgs args;
  args.source = source;
  args.frames = 80;
  args.width = 1280;
  args.height = 720;
  args.joint = joint;
  args.view = view;
  args.scheme = "two-bone";
  args.play = true;
  args.bones = bones;
  args.on_frame = [&](int frame) {
    if (frame == 40) {
      g_allocations = 0;
      g_counting = true;
    } else if (frame == 70) {
      g_counting = false;
      counted = g_allocations.load();
    }
  };
  EXPECT_EQ(app::run_editor(args), 0);
  return counted;
}

// The first time ImGui shows a window (a joint's hover tooltip, say) it allocates it once; with
// bones hidden no tooltip can appear under the Xvfb pointer halfway through the count.
TEST(EditorAllocation, PlayingFramesAllocateNothing) {
  EXPECT_EQ(allocations_over_frames("demo:mannequin", "thigh_l", "heatmap", true), 0);
  EXPECT_EQ(allocations_over_frames("demo:arm", "", "shaded", false), 0);
  EXPECT_EQ(allocations_over_frames("demo:tentacle", "segment_150", "dominant", false), 0);
}

TEST(EditorAllocation, TheCounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  void* p = ImGui::MemAlloc(16);
  std::string* s = new std::string(100, 'x');
  g_counting = false;
  ImGui::MemFree(p);
  delete s;
  EXPECT_GE(g_allocations.load(), 2);
}

}  // namespace
