#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/editor_state.h"
#include "rig/sampler.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

std::string vec_text(const glm::vec4& v, bool rotation) {
  char buf[96];
  if (rotation) {
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f, %.3f)", v.x, v.y, v.z, v.w);
  } else {
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
  }
  return buf;
}

// One row of the probe table: a property of the T, R and S channels side by side.
template <class Fn>
void probe_row(const char* label, const rig::JointProbe& p, Fn cell) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(label);
  const rig::ChannelProbe* channels[3] = {&p.translation, &p.rotation, &p.scale};
  for (int k = 0; k < 3; ++k) {
    ImGui::TableNextColumn();
    const std::string text = cell(*channels[k], k == 1);
    ImGui::TextUnformatted(text.c_str());
  }
}

std::string key_text(int index, float time_s) {
  if (index < 0) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "#%d at %.4f s", index, time_s);
  return buf;
}

void matrix(const char* label, const glm::mat4& m) {
  ImGui::TextUnformatted(label);
  for (int r = 0; r < 4; ++r) ImGui::Text("  %10.4f %10.4f %10.4f %10.4f", m[0][r], m[1][r], m[2][r], m[3][r]);
}

}  // namespace

void draw_joint_inspector_panel(app::EditorState& s) {
  place_next(Slot::kJoint);
  ImGui::Begin("Joint");
  const int j = s.session.selected_joint();
  if (!s.session.loaded() || j < 0) {
    ImGui::TextDisabled("Select a joint in the viewport or the Skeleton panel.");
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  ImGui::Text("%s (joint %d, parent %s)%s", r.skeleton.names[j].c_str(), j,
              r.skeleton.parents[j] < 0 ? "none" : r.skeleton.names[r.skeleton.parents[j]].c_str(),
              r.skeleton.is_bone(j) ? "" : ", binds no vertex");
  const rig::Clip* c = s.session.current_clip();
  if (c && !s.bind_pose) {
    const float t = rig::clip_time(*c, s.playback.time_s(), s.playback.loop());
    const rig::JointProbe probe = rig::probe_joint(*c, r.skeleton, j, t);
    if (!probe.animated) ImGui::TextDisabled("not animated in this clip: its rest transform is used");
    const char* interp[] = {"linear", "step", "cubic spline"};
    const rig::JointChannels& ch = c->joints[static_cast<size_t>(j)];
    ImGui::Text("interpolation T/R/S: %s / %s / %s", interp[static_cast<int>(ch.translation.interpolation)],
                interp[static_cast<int>(ch.rotation.interpolation)], interp[static_cast<int>(ch.scale.interpolation)]);
    const ImVec2 table_size(0.0f, ImGui::GetTextLineHeightWithSpacing() * 10.5f);
    if (ImGui::BeginTable("probe", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollX,
                          table_size)) {
      for (const char* h : {"", "translation", "rotation (x, y, z, w)", "scale"}) ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      using CP = const rig::ChannelProbe&;
      probe_row("method", probe, [](CP pr, bool) { return std::string(rig::to_string(pr.method)); });
      probe_row("key before", probe, [](CP pr, bool) { return key_text(pr.key_before, pr.time_before_s); });
      probe_row("value before", probe, [](CP pr, bool rot) { return pr.key_before < 0 ? "-" : vec_text(pr.value_before, rot); });
      probe_row("key after", probe, [](CP pr, bool) { return key_text(pr.key_after, pr.time_after_s); });
      probe_row("value after", probe, [](CP pr, bool rot) { return pr.key_after < 0 ? "-" : vec_text(pr.value_after, rot); });
      probe_row("factor raw / used", probe, [](CP pr, bool) {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.4f / %.4f", pr.factor_raw, pr.factor);
        return std::string(buf);
      });
      probe_row("negated", probe, [](CP pr, bool rot) { return std::string(rot ? (pr.negated ? "yes" : "no") : ""); });
      probe_row("result", probe, [](CP pr, bool rot) { return vec_text(pr.result, rot); });
      ImGui::EndTable();
    }
    app::refresh_curves(&s);
    const int n = app::EditorState::kCurveSamples;
    const char* names[3] = {"T", "R (deg)", "S"};
    const float marker = c->duration_s > 0.0f ? t / c->duration_s : 0.0f;
    for (int channel = 0; channel < 3; ++channel) {
      for (int k = 0; k < 3; ++k) {
        ImGui::PushID(channel * 3 + k);
        const char axis[3] = {'x', 'y', 'z'};
        char label[32];
        std::snprintf(label, sizeof label, "%s.%c", names[channel], axis[k]);
        const float width = ImGui::GetContentRegionAvail().x - 80.0f;
        ImGui::PlotLines(label, s.curves.data() + static_cast<size_t>((channel * 3 + k) * n), n, 0, nullptr, FLT_MAX,
                         FLT_MAX, ImVec2(width, 36.0f));
        // The item rectangle includes the label: the plot itself is the first `width` pixels.
        const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
        const float x = lo.x + width * marker;
        ImGui::GetWindowDrawList()->AddLine(ImVec2(x, lo.y), ImVec2(x, hi.y), IM_COL32(255, 140, 20, 255));
        ImGui::PopID();
      }
    }
  }
  if (ImGui::CollapsingHeader("matrices")) {
    matrix("local", s.session.pose().local()[static_cast<size_t>(j)]);
    matrix("model", s.session.pose().model()[static_cast<size_t>(j)]);
    matrix("skinning (model x inverse bind)", s.session.pose().skinning()[static_cast<size_t>(j)]);
  }
  ImGui::End();
}

}  // namespace ui
