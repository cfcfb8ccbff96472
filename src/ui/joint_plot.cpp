#include "ui/joint_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace ui {

namespace {

constexpr float kMarkerStrip = 12.0f;  // the strip under the curves that holds the key markers
constexpr float kMarkerRadius = 3.5f;  // a marker's half diagonal
constexpr float kMarkerReach = 4.0f;   // how far from a marker (x, pixels) a click still takes it
constexpr float kInset = 4.0f;         // time 0 and the clip's end sit this far inside the frame
constexpr int kMaxPoints = 256;        // curve points per component (a stack buffer)
constexpr ImU32 kComponentColour[3] = {IM_COL32(235, 95, 90, 255), IM_COL32(110, 200, 105, 255),
                                       IM_COL32(100, 150, 245, 255)};
constexpr ImU32 kTimeColour = IM_COL32(255, 140, 20, 255);
constexpr ImU32 kMarkerColour = IM_COL32(190, 190, 200, 255);
constexpr ImU32 kLabelColour = IM_COL32(200, 200, 210, 255);
constexpr ImU32 kLabelBackground = IM_COL32(20, 22, 28, 200);

// Text with a dark box behind it, so that a curve under it does not hide it.
void label(ImDrawList* dl, ImVec2 at, const char* text, ImU32 colour) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  dl->AddRectFilled(ImVec2(at.x - 1.0f, at.y), ImVec2(at.x + size.x + 1.0f, at.y + size.y), kLabelBackground);
  dl->AddText(at, colour, text);
}

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 colour) {
  dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), colour);
}

}  // namespace

float time_to_x(float time_s, float x0, float x1, float duration_s) {
  if (!(duration_s > 0.0f) || !std::isfinite(duration_s) || !std::isfinite(time_s)) return x0;
  return x0 + (x1 - x0) * std::clamp(time_s / duration_s, 0.0f, 1.0f);
}

int key_marker_at(const session::KeyTimes& keys, float x, float x0, float x1, float duration_s, float reach) {
  if (keys.count <= 0 || !keys.times_s) return -1;
  const float span = x1 - x0;
  const float t = duration_s > 0.0f && span > 0.0f ? (x - x0) / span * duration_s : 0.0f;
  // Keys ascend: the nearest marker is one of the two around the time under x.
  const float* end = keys.times_s + keys.count;
  const float* it = std::lower_bound(keys.times_s, end, t);
  int best = -1;
  float best_dx = reach;
  for (const float* k : {it - 1, it}) {
    if (k < keys.times_s || k >= end) continue;
    const float dx = std::fabs(time_to_x(*k, x0, x1, duration_s) - x);
    if (dx <= best_dx) {
      best_dx = dx;
      best = static_cast<int>(k - keys.times_s);
    }
  }
  return best;
}

PlotEvent draw_channel_plot(const char* id, const ChannelPlot& plot, float height, PlotGeometry* geometry) {
  PlotEvent event;
  const float width = std::max(ImGui::GetContentRegionAvail().x, 1.0f);
  height = std::max(height, 40.0f);
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 hi(lo.x + width, lo.y + height);
  const bool released = ImGui::InvisibleButton(id, ImVec2(width, height));
  event.hovered = ImGui::IsItemHovered();

  const float x0 = lo.x + kInset, x1 = std::max(hi.x - kInset, x0);
  const float curve_top = lo.y + 5.0f, curve_bottom = hi.y - kMarkerStrip - 5.0f;
  const float marker_y = hi.y - kMarkerStrip * 0.5f;
  const float duration = plot.duration_s > 0.0f && std::isfinite(plot.duration_s) ? plot.duration_s : 0.0f;
  auto x_of = [&](float t) { return time_to_x(t, x0, x1, duration); };

  // The value axis spans every finite sample of the components.
  float vmin = INFINITY, vmax = -INFINITY;
  for (const float* s : plot.samples) {
    if (!s) continue;
    for (int i = 0; i < plot.sample_count; ++i)
      if (std::isfinite(s[i])) {
        vmin = std::min(vmin, s[i]);
        vmax = std::max(vmax, s[i]);
      }
  }
  if (!(vmin <= vmax)) vmin = vmax = 0.0f;
  const float magnitude = std::max({1.0f, std::fabs(vmin), std::fabs(vmax)});
  if (vmax - vmin <= 1e-6f * magnitude) {
    // A constant channel: an axis around its value, so the line sits in the middle.
    const float pad = std::max(0.1f * std::fabs(vmax), 0.1f);
    vmin -= pad;
    vmax += pad;
  } else if (vmax - vmin < 1e-3f * magnitude) {
    // Wobble at float rounding's scale (scale keys of 0.9999999 and 1.0000001) is not drawn
    // across the whole height: the axis spans at least a thousandth of the values' size.
    const float mid = 0.5f * (vmin + vmax), half = 0.5e-3f * magnitude;
    vmin = mid - half;
    vmax = mid + half;
  }
  auto y_of = [&](float v) { return curve_bottom - (v - vmin) / (vmax - vmin) * (curve_bottom - curve_top); };

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(lo, hi, true);
  dl->AddRectFilled(lo, hi, ImGui::GetColorU32(ImGuiCol_FrameBg));
  dl->AddRectFilled(ImVec2(lo.x, hi.y - kMarkerStrip), hi, IM_COL32(0, 0, 0, 60));
  if (vmin < 0.0f && vmax > 0.0f)
    dl->AddLine(ImVec2(lo.x, y_of(0.0f)), ImVec2(hi.x, y_of(0.0f)), IM_COL32(255, 255, 255, 40));

  ImVec2 points[kMaxPoints];
  const int n = std::min(plot.sample_count, kMaxPoints);
  for (int k = 0; k < 3; ++k) {
    const float* s = plot.samples[k];
    if (!s || n < 2) continue;
    for (int i = 0; i < n; ++i) {
      const int src = n == plot.sample_count ? i : i * (plot.sample_count - 1) / (n - 1);
      const float v = std::isfinite(s[src]) ? s[src] : vmin;
      points[i] = ImVec2(x0 + (x1 - x0) * static_cast<float>(i) / static_cast<float>(n - 1), y_of(v));
    }
    dl->AddPolyline(points, n, kComponentColour[k], ImDrawFlags_None, 1.5f);
  }

  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (event.hovered) {
    event.hovered_time_s = duration > 0.0f ? std::clamp((mouse.x - x0) / (x1 - x0), 0.0f, 1.0f) * duration : 0.0f;
    if (mouse.y >= hi.y - kMarkerStrip - 3.0f)
      event.hovered_key = key_marker_at(plot.keys, mouse.x, x0, x1, duration, kMarkerReach);
    if (event.hovered_key < 0)
      dl->AddLine(ImVec2(mouse.x, curve_top), ImVec2(mouse.x, curve_bottom), IM_COL32(255, 255, 255, 110));
    if (released) event.clicked_key = event.hovered_key;
  }
  const float now_x = x_of(plot.time_s);
  dl->AddLine(ImVec2(now_x, lo.y), ImVec2(now_x, hi.y), kTimeColour, 1.5f);

  for (int k = 0; k < plot.keys.count; ++k) {
    const bool around = k == plot.key_before || k == plot.key_after;
    const bool hot = k == event.hovered_key;
    diamond(dl, ImVec2(x_of(plot.keys.times_s[k]), marker_y), hot ? kMarkerRadius + 1.5f : kMarkerRadius,
            hot      ? IM_COL32_WHITE
            : around ? kTimeColour
                     : kMarkerColour);
  }

  char text[32];
  const float line = ImGui::GetTextLineHeight();
  // An end within rounding of zero (-1e-8 on an axis 0.7 long) is written as 0.
  auto tidy = [&](float v) { return std::fabs(v) < 1e-5f * (vmax - vmin) ? 0.0f : v; };
  std::snprintf(text, sizeof text, "%.5g", tidy(vmax));
  label(dl, ImVec2(lo.x + 3.0f, lo.y + 1.0f), text, kLabelColour);
  std::snprintf(text, sizeof text, "%.5g", tidy(vmin));
  label(dl, ImVec2(lo.x + 3.0f, curve_bottom - line + 1.0f), text, kLabelColour);
  // The title and a legend, "x y z" in the components' colours, at the top right.
  float right = hi.x - 3.0f;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 2; k >= 0; --k) {
    if (!plot.samples[k]) continue;
    right -= ImGui::CalcTextSize(names[k]).x;
    label(dl, ImVec2(right, lo.y + 1.0f), names[k], kComponentColour[k]);
    right -= 4.0f;
  }
  right -= ImGui::CalcTextSize(plot.title).x + 2.0f;
  label(dl, ImVec2(right, lo.y + 1.0f), plot.title, kLabelColour);
  dl->PopClipRect();

  if (geometry) {
    geometry->rect = {lo.x, lo.y, width, height};
    geometry->time0_x = x0;
    geometry->time1_x = x1;
    geometry->marker_y = marker_y;
    geometry->visible = ImGui::IsRectVisible(lo, ImVec2(lo.x + 1.0f, lo.y + 1.0f)) &&
                        ImGui::IsRectVisible(ImVec2(hi.x - 1.0f, hi.y - 1.0f), hi);
  }
  return event;
}

}  // namespace ui
