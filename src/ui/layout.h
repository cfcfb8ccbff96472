#pragma once
// The editor's layout, computed from the window size every frame: a left column (Scene,
// Skeleton, Open), a right column (Weights, Joint, Vertex), the View bar over the 3D view and
// the Timeline under it. The user drags splitters between them and collapses either side; the
// sizes are kept in the layout file (ImGui's ini, section [Rigscope][Layout]) and "reset layout"
// returns to the defaults, which leave the 3D view at least 60% of the width from 1280 pixels up.

#include <array>
#include <cstddef>
#include <string>

#include <imgui.h>

namespace ui {

enum class Slot { kScene, kSkeleton, kFiles, kView, kTimeline, kWeights, kJoint, kVertex };
inline constexpr size_t kSlotCount = 8;

// A rectangle in window pixels from the top-left.
struct Rect {
  float x = 0, y = 0, width = 0, height = 0;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

// The last ImGui item's rectangle in window pixels (for the geometry the editor report gives).
inline Rect last_item_rect() {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  return {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

// What the user sets: column widths and the timeline's height in pixels (0: the default for the
// window), where the panels of each column meet (fractions of its height), and whether each side
// is open. Sizes that do not fit the window are narrowed when the layout is computed, never stored
// narrowed, so a window made small and large again gets them back.
struct LayoutSizes {
  float left = 0, right = 0, bottom = 0;
  std::array<float, 2> left_split{0.36f, 0.76f}, right_split{0.52f, 0.79f};
  bool left_open = true, right_open = true;
};

// The splitters: between the left column and the middle, the middle and the right column, the
// 3D view and the Timeline, and between the panels of each column.
enum class Splitter { kLeft, kRight, kBottom, kLeftUpper, kLeftLower, kRightUpper, kRightLower };
inline constexpr size_t kSplitterCount = 7;

// Where everything goes for a window of `width` x `height` pixels. A collapsed side's panels get
// empty rectangles; its splitter stays at the window's edge to open it again.
struct LayoutRects {
  std::array<Rect, kSlotCount> slots;
  std::array<Rect, kSplitterCount> splitters;
  Rect viewport;                          // the 3D view: at least 64 x 64
  float left = 0, right = 0, bottom = 0;  // the widths and height used
};

// The pure layout (tested without ImGui): defaults for sizes of 0, sizes clamped so that the 3D
// view keeps at least 64 x 64 and the panels of a column at least 48 pixels of height each.
// Everything tiles the window without overlap down to 200 x 160; below that the 3D view keeps its
// 64 x 64 and may reach past the window's edge.
LayoutRects compute_layout(const LayoutSizes& sizes, float width, float height);

// The layout's ini lines ("Left=230" ...) and reading one back; false for a line it does not know
// or a value out of range, leaving `sizes` as it was.
std::string layout_ini_lines(const LayoutSizes& sizes);
bool read_layout_ini_line(const char* line, LayoutSizes* sizes);

// The editor's live layout. Call register_layout_settings once after ImGui's context is made (and
// before its ini is loaded); begin_layout once per frame before the panels.
void register_layout_settings();
void begin_layout(float width, float height);
// This frame's 3D view rectangle (after begin_layout).
Rect viewport_rect();
// Places the next ImGui window in `slot` for this frame, without a background of its own;
// returns false when its side is collapsed, and the panel then draws nothing.
bool place_next(Slot slot);
// The colour the editor clears its window to before drawing, the panels' background (the style's
// window background, opaque): one full-window clear is a fast fill on a software renderer, where
// a blended quad per panel cost about 2 ms a frame at 1600x1000 (docs/PERFORMANCE.md (g)).
ImVec4 panel_background();
// The splitters and the collapse buttons, drawn over the panels' edges; a drag moves a splitter,
// and the new sizes are saved with the layout.
void draw_splitters();
// The flags of every panel's window: the layout places and sizes them, so they neither move nor
// resize nor collapse by themselves.
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse;

// Back to the default sizes, both sides open.
void reset_layout();
// Collapses or opens the left (true) or right side, and whether it is open.
void toggle_side(bool left);
bool side_open(bool left);

}  // namespace ui
