#include <cstdio>
#include <string>

#include <imgui.h>

#include "rig/sampler.h"
#include "session/editor_state.h"
#include "ui/layout.h"
#include "ui/panels.h"

namespace ui {

namespace {

// Cells are formatted into a stack buffer, not std::string: a frame allocates nothing.
using Cell = char[96];

void vec_text(const glm::vec4& v, bool rotation, Cell out) {
  if (rotation) {
    std::snprintf(out, sizeof(Cell), "(%.3f, %.3f, %.3f, %.3f)", v.x, v.y, v.z, v.w);
  } else {
    std::snprintf(out, sizeof(Cell), "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
  }
}

void key_text(int index, float time_s, Cell out) {
  if (index < 0) {
    std::snprintf(out, sizeof(Cell), "-");
  } else {
    std::snprintf(out, sizeof(Cell), "#%d at %.4f s", index, time_s);
  }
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
    Cell text;
    cell(*channels[k], k == 1, text);
    ImGui::TextUnformatted(text);
  }
}

void matrix(const char* label, const glm::mat4& m) {
  ImGui::TextUnformatted(label);
  for (int r = 0; r < 4; ++r) ImGui::Text("  %10.4f %10.4f %10.4f %10.4f", m[0][r], m[1][r], m[2][r], m[3][r]);
}

}  // namespace

void draw_joint_inspector_panel(session::EditorState& s) {
  if (!place_next(Slot::kJoint)) return;
  ImGui::Begin("Joint", nullptr, kPanelFlags);
  const int j = s.selected_joint();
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
      probe_row("method", probe,
                [](CP pr, bool, Cell out) { std::snprintf(out, sizeof(Cell), "%s", rig::to_string(pr.method)); });
      probe_row("key before", probe, [](CP pr, bool, Cell out) { key_text(pr.key_before, pr.time_before_s, out); });
      probe_row("value before", probe, [](CP pr, bool rot, Cell out) {
        pr.key_before < 0 ? (void)std::snprintf(out, sizeof(Cell), "-") : vec_text(pr.value_before, rot, out);
      });
      probe_row("key after", probe, [](CP pr, bool, Cell out) { key_text(pr.key_after, pr.time_after_s, out); });
      probe_row("value after", probe, [](CP pr, bool rot, Cell out) {
        pr.key_after < 0 ? (void)std::snprintf(out, sizeof(Cell), "-") : vec_text(pr.value_after, rot, out);
      });
      probe_row("factor raw / used", probe, [](CP pr, bool, Cell out) {
        std::snprintf(out, sizeof(Cell), "%.4f / %.4f", pr.factor_raw, pr.factor);
      });
      probe_row("negated", probe, [](CP pr, bool rot, Cell out) {
        std::snprintf(out, sizeof(Cell), "%s", rot ? (pr.negated ? "yes" : "no") : "");
      });
      probe_row("result", probe, [](CP pr, bool rot, Cell out) { vec_text(pr.result, rot, out); });
      ImGui::EndTable();
    }
    session::refresh_curves(&s);
    const int n = session::EditorState::kCurveSamples;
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
