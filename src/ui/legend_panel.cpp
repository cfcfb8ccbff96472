#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "render/vertex_colors.h"
#include "render/view_mode_colors.h"
#include "session/editor_state.h"
#include "ui/elide_text.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

ImU32 color_u32(const glm::vec3& c) {
  const glm::u8vec4 k = render::rgba8(c);
  return IM_COL32(k.r, k.g, k.b, 255);
}

// A vertical bar from `lo` at the bottom to `hi` at the top, coloured by `ramp(t)`, with ticks
// and labels at the given fractions.
template <class Ramp>
void vertical_bar(Ramp ramp, const float* ticks, const char* const* labels, int tick_count) {
  const float width = 14.0f, height = 120.0f;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const int steps = 48;
  for (int i = 0; i < steps; ++i) {
    const float t0 = static_cast<float>(i) / steps, t1 = static_cast<float>(i + 1) / steps;
    draw->AddRectFilled(ImVec2(p.x, p.y + height * (1.0f - t1)), ImVec2(p.x + width, p.y + height * (1.0f - t0)),
                        color_u32(ramp(0.5f * (t0 + t1))));
  }
  draw->AddRect(p, ImVec2(p.x + width, p.y + height), IM_COL32(200, 200, 200, 255));
  for (int i = 0; i < tick_count; ++i) {
    const float y = p.y + height * (1.0f - ticks[i]);
    draw->AddLine(ImVec2(p.x + width, y), ImVec2(p.x + width + 4.0f, y), IM_COL32(220, 220, 220, 255));
    draw->AddText(ImVec2(p.x + width + 7.0f, y - ImGui::GetTextLineHeight() * 0.5f), IM_COL32(230, 230, 230, 255),
                  labels[i]);
  }
  ImGui::Dummy(ImVec2(width + 48.0f, height));
}

void swatch(const glm::vec3& c, const char* text) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + h, p.y + h), color_u32(c));
  ImGui::Dummy(ImVec2(h, h));
  ImGui::SameLine();
  ImGui::TextUnformatted(text);
}

// The dominant joints by vertex count, most first, hovering a row highlights its region.
void joint_list(session::EditorState& s) {
  const session::SchemeReport* report = s.session.scheme_report(s.session.scheme());
  if (!report) return;
  const std::vector<size_t>& dominant = report->stats.dominant;
  const std::vector<glm::u8vec4>& colors = s.session.joint_colors();
  const rig::Skeleton& sk = s.session.rig().skeleton;
  int hovered = -1, shown = 0;
  ImGui::TextUnformatted("dominant joint");
  ImGui::BeginChild("##joints", ImVec2(190.0f, std::min(220.0f, 18.0f * 12)), false);
  // Rows in joint order; the child scrolls past twelve.
  for (size_t j = 0; j < dominant.size() && j < colors.size(); ++j) {
    if (dominant[j] == 0) continue;
    ++shown;
    const glm::u8vec4 c = colors[j];
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeight();
    ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + h, p.y + h), IM_COL32(c.r, c.g, c.b, 255));
    ImGui::Dummy(ImVec2(h, h));
    ImGui::SameLine();
    // The name cut to the list's width ("..."), whole in the row's tooltip.
    char count[24], name[128];
    std::snprintf(count, sizeof count, " (%zu)", dominant[j]);
    const bool cut = elide_to_width(sk.names[j].c_str(),
                                    ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(count).x, name, sizeof name);
    ImGui::Text("%s%s", name, count);
    if (ImGui::IsItemHovered()) {
      hovered = static_cast<int>(j);
      if (cut) ImGui::SetTooltip("%s%s", sk.names[j].c_str(), count);
    }
  }
  ImGui::EndChild();
  if (shown == 0) ImGui::TextDisabled("no vertex is weighted");
  s.session.set_highlight_joint(hovered);
}

}  // namespace

void draw_legend_panel(session::EditorState& s) {
  if (!s.session.loaded()) return;
  const render::ViewModeInfo& view = render::view_mode_info(s.session.view_mode());
  if (view.legend == render::LegendKind::kNone) return;
  const Rect area = viewport_rect();
  ImGui::SetNextWindowPos(ImVec2(area.x + 8.0f, area.y + area.height - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.75f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  ImGui::Begin("Legend", nullptr, flags);
  switch (view.legend) {
    case render::LegendKind::kWeightRamp: {
      const int j = s.session.painted_joint();
      ImGui::Text("weight of %s", j >= 0 ? s.session.rig().skeleton.names[static_cast<size_t>(j)].c_str() : "(none)");
      static const float kTicks[5] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
      static const char* const kLabels[5] = {"0", "0.25", "0.5", "0.75", "1"};
      vertical_bar([](float t) { return render::heat_color(t); }, kTicks, kLabels, 5);
      if (s.session.dark_zero_weight()) swatch(glm::vec3(0.08f, 0.08f, 0.1f), "no weight");
      break;
    }
    case render::LegendKind::kJointList:
      joint_list(s);
      break;
    case render::LegendKind::kCountSwatches: {
      ImGui::TextUnformatted("influences");
      static const char* const kNames[6] = {"none", "1", "2", "3", "4", "more than 4"};
      for (uint32_t k = 1; k <= 5; ++k) swatch(render::influence_count_color(k), kNames[k]);
      swatch(render::influence_count_color(0), kNames[0]);
      break;
    }
    case render::LegendKind::kErrorRamp: {
      ImGui::TextUnformatted("|sum of weights - 1|");
      static const float kTicks[3] = {0.0f, 0.5f, 1.0f};
      static const char* const kLabels[3] = {"0", "0.05", "0.1+"};
      vertical_bar([](float t) { return render::weight_sum_color(0.1f * t); }, kTicks, kLabels, 3);
      swatch(render::influence_count_color(0), "no influence");
      break;
    }
    case render::LegendKind::kDistanceRamp: {
      ImGui::TextUnformatted("L1 to the authored weights");
      static const float kTicks[3] = {0.0f, 0.5f, 1.0f};
      static const char* const kLabels[3] = {"0 same", "1", "2 disjoint"};
      vertical_bar([](float t) { return render::distance_color(2.0f * t); }, kTicks, kLabels, 3);
      break;
    }
    case render::LegendKind::kMotionRamp: {
      ImGui::TextUnformatted("moved by keeping 4 influences");
      static const float kTicks[3] = {0.0f, 0.5f, 1.0f};
      static const char* const kLabels[3] = {"0", "0.5%", "1%+ of height"};
      vertical_bar([](float t) { return render::motion_color(t); }, kTicks, kLabels, 3);
      const long moved = s.session.four_influence_moved();
      if (moved >= 0) ImGui::Text("%ld %s more than 1%%", moved, moved == 1 ? "vertex moves" : "vertices move");
      break;
    }
    case render::LegendKind::kGapRamp: {
      ImGui::TextUnformatted("linear blend to dual quaternion");
      static const float kTicks[3] = {0.0f, 0.5f, 1.0f};
      static const char* const kLabels[3] = {"0 same", "1%", "2%+ of height"};
      vertical_bar([](float t) { return render::distance_color(2.0f * t); }, kTicks, kLabels, 3);
      ImGui::Text("largest here: %.2f%% of the height", s.session.skinning_gap_max());
      break;
    }
    case render::LegendKind::kNone:
      break;
  }
  ImGui::End();
}

}  // namespace ui
