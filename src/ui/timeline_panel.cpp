#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "rig/plural.h"
#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"
#include "ui/wrap_text.h"

namespace ui {

namespace {

// The pose held joints whose matrices overflowed (rig::Pose::held_joints): say so.
void draw_held_joints(const session::EditorState& s) {
  if (const int held = s.session.pose().held_joints()) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "%d %s overflowed the float range in this pose (huge keys or transforms): each is held at its parent",
                  held, rig::plural(static_cast<size_t>(held), "joint", "joints"));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.6f, 0.2f, 1.0f));
    text_wrapped_at_spaces(line);
    ImGui::PopStyleColor();
  }
}

}  // namespace

void draw_timeline_panel(session::EditorState& s) {
  if (!place_next(Slot::kTimeline)) return;
  ImGui::Begin("Timeline", nullptr, kPanelFlags);
  if (!s.session.loaded() || s.session.rig().clips.empty()) {
    ImGui::TextDisabled("No animation in this file: the rest pose is shown.");
    if (s.session.loaded()) draw_held_joints(s);
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  int clip = s.session.clip();
  const rig::Clip* c = s.session.current_clip();
  const char* preview = c ? (c->name.empty() ? "(unnamed)" : c->name.c_str()) : "(none)";
  if (ImGui::BeginCombo("clip", preview)) {
    for (int i = 0; i < static_cast<int>(r.clips.size()); ++i) {
      ImGui::PushID(i);
      const std::string& name = r.clips[static_cast<size_t>(i)].name;
      if (ImGui::Selectable(name.empty() ? "(unnamed)" : name.c_str(), i == clip)) session::switch_clip(&s, i);
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  c = s.session.current_clip();
  if (!c) {
    ImGui::End();
    return;
  }
  const float duration = c->duration_s;
  session::Playback& p = s.playback;
  if (ImGui::Button("|<")) p.set_time(0.0f, duration);
  ImGui::SameLine();
  session::refresh_key_times(&s);
  if (ImGui::Button("< key")) session::jump_to_key(&s, -1);
  ImGui::SameLine();
  // As wide in both states, so that the buttons after it stay put when playback starts or stops.
  const float toggle_w = ImGui::CalcTextSize("pause").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  if (ImGui::Button(p.playing() ? "pause###toggle" : "play###toggle", ImVec2(toggle_w, 0.0f))) p.toggle();
  ImGui::SameLine();
  if (ImGui::Button("key >")) session::jump_to_key(&s, 1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) p.set_time(duration, duration);
  ImGui::SameLine();
  bool loop = p.loop();
  if (ImGui::Checkbox("loop", &loop)) p.set_loop(loop);
  ImGui::SameLine();
  float speed = p.speed();
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 2.0f, "%.2fx")) p.set_speed(speed);

  float t = p.time_s();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderFloat("##time", &t, 0.0f, std::max(duration, 1e-6f), "%.3f s")) p.set_time(t, duration);
  // The selected joint's keys as ticks on the scrub bar.
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (duration > 0.0f) {
    for (float k : s.key_times) {
      const float x = lo.x + (hi.x - lo.x) * std::clamp(k / duration, 0.0f, 1.0f);
      draw->AddLine(ImVec2(x, hi.y - 5.0f), ImVec2(x, hi.y), IM_COL32(255, 200, 60, 255));
    }
  }
  const double ticks = static_cast<double>(p.time_s()) * c->ticks_per_second;
  const double fps = session::clip_fps(*c);
  char line[256];
  std::snprintf(line, sizeof line,
                "%.3f / %.3f s   frame %.1f / %.1f at %.4g fps   tick %.1f / %.6g   %zu %s on the selected joint",
                p.time_s(), duration, p.time_s() * fps, duration * fps, fps, ticks, c->duration_ticks,
                s.key_times.size(), rig::plural(s.key_times.size(), "key", "keys"));
  text_wrapped_at_spaces(line);
  draw_held_joints(s);
  ImGui::End();
}

}  // namespace ui
