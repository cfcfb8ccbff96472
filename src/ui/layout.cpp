#include "ui/layout.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <imgui.h>
#include <imgui_internal.h>

namespace ui {

namespace {

constexpr float kGap = 6.0f;   // a splitter's thickness
constexpr float kTop = 82.0f;  // the View bar over the 3D view
constexpr float kMinPanel = 48.0f;
constexpr float kMinView = 64.0f;

float default_left(float w) {
  return std::clamp(0.155f * w, 200.0f, 340.0f);
}
float default_right(float w) {
  return std::clamp(0.232f * w, 280.0f, 460.0f);
}
float default_bottom(float h) {
  return std::clamp(0.14f * h, 128.0f, 170.0f);
}

// One column of three panels split at two fractions of its height.
void column(float x, float w, float h, const std::array<float, 2>& split, Slot a, Slot b, Slot c, Splitter upper,
            Splitter lower, LayoutRects* out) {
  auto& s = out->slots;
  auto& g = out->splitters;
  if (w <= 0.0f) {
    s[size_t(a)] = s[size_t(b)] = s[size_t(c)] = Rect{x, 0, 0, 0};
    g[size_t(upper)] = g[size_t(lower)] = Rect{x, 0, 0, 0};
    return;
  }
  const float room = std::max(h - 2.0f * kGap, 0.0f);
  const float min_panel = std::min(kMinPanel, room / 3.0f);
  const float y1 = std::clamp(split[0] * h, min_panel, std::max(min_panel, h - 2.0f * (kGap + min_panel)));
  const float y2 =
      std::clamp(split[1] * h, y1 + kGap + min_panel, std::max(y1 + kGap + min_panel, h - kGap - min_panel));
  s[size_t(a)] = {x, 0, w, y1};
  g[size_t(upper)] = {x, y1, w, kGap};
  s[size_t(b)] = {x, y1 + kGap, w, y2 - y1 - kGap};
  g[size_t(lower)] = {x, y2, w, kGap};
  s[size_t(c)] = {x, y2 + kGap, w, std::max(h - y2 - kGap, 0.0f)};
}

// The live layout: what the user set, and this frame's rectangles.
LayoutSizes g_sizes;
LayoutRects g_rects;
float g_width = 1.0f, g_height = 1.0f;

}  // namespace

LayoutRects compute_layout(const LayoutSizes& sizes, float width, float height) {
  const float w = std::max(width, 1.0f), h = std::max(height, 1.0f);
  float left = sizes.left_open ? (sizes.left > 0.0f ? sizes.left : default_left(w)) : 0.0f;
  float right = sizes.right_open ? (sizes.right > 0.0f ? sizes.right : default_right(w)) : 0.0f;
  // The sides give way to the 3D view, in proportion, when the window is too narrow for both.
  const float room = std::max(w - 2.0f * kGap - kMinView, 0.0f);
  if (left + right > room) {
    const float k = left + right > 0.0f ? room / (left + right) : 0.0f;
    left *= k;
    right *= k;
  }
  const float top = std::min(kTop, std::max(h - kGap - kMinView, 0.0f));
  float bottom = sizes.bottom > 0.0f ? sizes.bottom : default_bottom(h);
  bottom = std::clamp(bottom, 0.0f, std::max(h - top - kGap - kMinView, 0.0f));
  LayoutRects r;
  r.left = left;
  r.right = right;
  r.bottom = bottom;
  const float mid_x = left + kGap, mid_w = std::max(w - left - right - 2.0f * kGap, 0.0f);
  r.slots[size_t(Slot::kView)] = {mid_x, 0, mid_w, top};
  r.viewport = {mid_x, top, std::max(mid_w, kMinView), std::max(h - top - bottom - kGap, kMinView)};
  r.splitters[size_t(Splitter::kBottom)] = {mid_x, top + r.viewport.height, mid_w, kGap};
  r.slots[size_t(Slot::kTimeline)] = {mid_x, h - bottom, mid_w, bottom};
  r.splitters[size_t(Splitter::kLeft)] = {left, 0, kGap, h};
  r.splitters[size_t(Splitter::kRight)] = {w - right - kGap, 0, kGap, h};
  column(0.0f, left, h, sizes.left_split, Slot::kScene, Slot::kSkeleton, Slot::kFiles, Splitter::kLeftUpper,
         Splitter::kLeftLower, &r);
  column(w - right, right, h, sizes.right_split, Slot::kWeights, Slot::kJoint, Slot::kVertex, Splitter::kRightUpper,
         Splitter::kRightLower, &r);
  return r;
}

std::string layout_ini_lines(const LayoutSizes& s) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "Left=%.0f\nRight=%.0f\nBottom=%.0f\nLeftSplit=%.4f,%.4f\nRightSplit=%.4f,%.4f\nLeftOpen=%d\n"
                "RightOpen=%d\n",
                s.left, s.right, s.bottom, s.left_split[0], s.left_split[1], s.right_split[0], s.right_split[1],
                s.left_open ? 1 : 0, s.right_open ? 1 : 0);
  return buf;
}

bool read_layout_ini_line(const char* line, LayoutSizes* s) {
  float a = 0, b = 0;
  int flag = 0;
  auto size_ok = [](float v) { return v >= 0.0f && v <= 16384.0f; };
  auto split_ok = [](float x, float y) { return x > 0.0f && y > x && y < 1.0f; };
  if (std::sscanf(line, "Left=%f", &a) == 1 && size_ok(a)) return s->left = a, true;
  if (std::sscanf(line, "Right=%f", &a) == 1 && size_ok(a)) return s->right = a, true;
  if (std::sscanf(line, "Bottom=%f", &a) == 1 && size_ok(a)) return s->bottom = a, true;
  if (std::sscanf(line, "LeftSplit=%f,%f", &a, &b) == 2 && split_ok(a, b)) return s->left_split = {a, b}, true;
  if (std::sscanf(line, "RightSplit=%f,%f", &a, &b) == 2 && split_ok(a, b)) return s->right_split = {a, b}, true;
  if (std::sscanf(line, "LeftOpen=%d", &flag) == 1 && (flag == 0 || flag == 1)) return s->left_open = flag, true;
  if (std::sscanf(line, "RightOpen=%d", &flag) == 1 && (flag == 0 || flag == 1)) return s->right_open = flag, true;
  return false;
}

void register_layout_settings() {
  ImGuiSettingsHandler h;
  h.TypeName = "Rigscope";
  h.TypeHash = ImHashStr("Rigscope");
  h.ReadOpenFn = [](ImGuiContext*, ImGuiSettingsHandler*, const char* name) -> void* {
    return std::strcmp(name, "Layout") == 0 ? &g_sizes : nullptr;
  };
  h.ReadLineFn = [](ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
    read_layout_ini_line(line, static_cast<LayoutSizes*>(entry));
  };
  h.WriteAllFn = [](ImGuiContext*, ImGuiSettingsHandler* handler, ImGuiTextBuffer* out) {
    out->appendf("[%s][Layout]\n%s\n", handler->TypeName, layout_ini_lines(g_sizes).c_str());
  };
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(h);
}

void begin_layout(float width, float height) {
  g_width = width;
  g_height = height;
  g_rects = compute_layout(g_sizes, width, height);
}

Rect viewport_rect() {
  return g_rects.viewport;
}

bool place_next(Slot slot) {
  const Rect& r = g_rects.slots[size_t(slot)];
  if (r.width <= 0.0f || r.height <= 0.0f) return false;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height), ImGuiCond_Always);
  // The editor clears the window to the panels' colour (panel_background), which is cheaper on
  // a software renderer than a blended quad per panel; the panels themselves draw no background.
  ImGui::SetNextWindowBgAlpha(0.0f);
  return true;
}

ImVec4 panel_background() {
  ImVec4 c = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  c.w = 1.0f;
  return c;
}

void reset_layout() {
  g_sizes = LayoutSizes{};
  g_rects = compute_layout(g_sizes, g_width, g_height);
  ImGui::MarkIniSettingsDirty();
}

void toggle_side(bool left) {
  (left ? g_sizes.left_open : g_sizes.right_open) ^= true;
  g_rects = compute_layout(g_sizes, g_width, g_height);
  ImGui::MarkIniSettingsDirty();
}

bool side_open(bool left) {
  return left ? g_sizes.left_open : g_sizes.right_open;
}

void draw_splitters() {
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  static const char* const kNames[kSplitterCount] = {"##split_left",       "##split_right",      "##split_bottom",
                                                     "##split_left_upper", "##split_left_lower", "##split_right_upper",
                                                     "##split_right_lower"};
  const ImGuiIO& io = ImGui::GetIO();
  for (size_t i = 0; i < kSplitterCount; ++i) {
    const Rect r = g_rects.splitters[i];
    if (r.width <= 0.0f || r.height <= 0.0f) continue;
    const bool vertical = i <= size_t(Splitter::kRight);  // dragged sideways
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(r.width, r.height), ImGuiCond_Always);
    ImGui::Begin(kNames[i], nullptr, flags);
    ImGui::InvisibleButton("##grab", ImVec2(r.width, r.height));
    const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
    if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.x + r.width, r.y + r.height),
                                              hot ? IM_COL32(90, 140, 220, 255) : IM_COL32(40, 42, 48, 255));
    if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
      LayoutSizes& s = g_sizes;
      const float dx = io.MouseDelta.x, dy = io.MouseDelta.y / std::max(g_height, 1.0f);
      switch (Splitter(i)) {
        case Splitter::kLeft:
          s.left = std::max((s.left_open ? g_rects.left : 0.0f) + dx, 1.0f);
          s.left_open = true;
          break;
        case Splitter::kRight:
          s.right = std::max((s.right_open ? g_rects.right : 0.0f) - dx, 1.0f);
          s.right_open = true;
          break;
        case Splitter::kBottom:
          s.bottom = std::max(g_rects.bottom - io.MouseDelta.y, 1.0f);
          break;
        case Splitter::kLeftUpper:
          s.left_split[0] = std::clamp(s.left_split[0] + dy, 0.05f, s.left_split[1] - 0.05f);
          break;
        case Splitter::kLeftLower:
          s.left_split[1] = std::clamp(s.left_split[1] + dy, s.left_split[0] + 0.05f, 0.95f);
          break;
        case Splitter::kRightUpper:
          s.right_split[0] = std::clamp(s.right_split[0] + dy, 0.05f, s.right_split[1] - 0.05f);
          break;
        case Splitter::kRightLower:
          s.right_split[1] = std::clamp(s.right_split[1] + dy, s.right_split[0] + 0.05f, 0.95f);
          break;
      }
      ImGui::MarkIniSettingsDirty();
    }
    ImGui::End();
  }
  ImGui::PopStyleVar(3);
}

}  // namespace ui
