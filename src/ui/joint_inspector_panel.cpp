#include <imgui.h>

#include "app/editor_state.h"
#include "rig/sampler.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

void channel_row(const char* name, const rig::ChannelProbe& p, bool rotation) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(name);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(rig::to_string(p.method));
  ImGui::TableNextColumn();
  if (p.key_before >= 0) {
    ImGui::Text("#%d %.3fs", p.key_before, p.time_before_s);
    ImGui::TableNextColumn();
    ImGui::Text("#%d %.3fs", p.key_after, p.time_after_s);
  } else {
    ImGui::TextDisabled("-");
    ImGui::TableNextColumn();
    ImGui::TextDisabled("-");
  }
  ImGui::TableNextColumn();
  ImGui::Text("%.3f / %.3f", p.factor_raw, p.factor);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(rotation ? (p.negated ? "yes" : "no") : "");
  ImGui::TableNextColumn();
  if (rotation) {
    ImGui::Text("(%.3f, %.3f, %.3f, %.3f)", p.result.x, p.result.y, p.result.z, p.result.w);
  } else {
    ImGui::Text("(%.3f, %.3f, %.3f)", p.result.x, p.result.y, p.result.z);
  }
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
    if (ImGui::BeginTable("probe", 7, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const char* h : {"ch", "method", "key before", "key after", "factor raw/used", "neg", "value"})
        ImGui::TableSetupColumn(h);
      ImGui::TableHeadersRow();
      channel_row("T", probe.translation, false);
      channel_row("R", probe.rotation, true);
      channel_row("S", probe.scale, false);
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
