#include <cstdio>
#include <string>

#include <imgui.h>

#include "session/editor_state.h"
#include "session/missing_parts.h"
#include "ui/elide_text.h"
#include "ui/layout.h"
#include "ui/panels.h"
#include "ui/scene_text.h"
#include "ui/wrap_text.h"

namespace ui {

namespace {

// Shows `text` whole, wrapped at the panel's right edge. Not TextWrapped("%s", ...): ImGui 1.86
// formats through a 3 KiB buffer and would cut a longer reason (a long path, an importer's
// message) short.
void show_wrapped(const std::string& text) {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.data(), text.data() + text.size());
  ImGui::PopTextWrapPos();
}

}  // namespace

void draw_scene_panel(session::EditorState& s) {
  if (!place_next(Slot::kScene)) return;
  ImGui::Begin("Scene", nullptr, kPanelFlags);
  if (s.loader.busy()) {
    static const char kSpinner[] = "|/-\\";
    const int frame = static_cast<int>(s.loader.elapsed_s() * 8.0f) % 4;
    ImGui::Text("%c loading (%.1f s)", kSpinner[frame], s.loader.elapsed_s());
    show_wrapped(s.loader.source());
  }
  if (!s.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    show_wrapped(s.error);
    ImGui::PopStyleColor();
  }
  if (!s.status.empty()) text_wrapped_at_spaces(s.status.data(), s.status.data() + s.status.size());
  if (!s.session.loaded()) {
    ImGui::TextDisabled("No model loaded.");
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  ImGui::Separator();
  text_wrapped_at_spaces(r.source.data(), r.source.data() + r.source.size());
  // Formatted into a buffer, not std::strings: a frame allocates nothing. Lines wrap at spaces in
  // the narrow column.
  char line[512];
  format_mesh_counts(r, line, sizeof line);
  text_wrapped_at_spaces(line);
  format_joint_counts(r, line, sizeof line);
  text_wrapped_at_spaces(line);
  const char* missing[session::kMaxMissingParts];
  const int missing_count = session::missing_parts(r, missing);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
  for (int i = 0; i < missing_count; ++i) text_wrapped_at_spaces(missing[i]);
  ImGui::PopStyleColor();
  if (ImGui::TreeNode("Meshes")) {
    for (const rig::Mesh& m : r.meshes) {
      format_mesh_line(m, line, sizeof line);
      ImGui::Bullet();
      text_wrapped_at_spaces(line);
      if (m.texture >= 0 && static_cast<size_t>(m.texture) < r.textures.size()) {
        const rig::Texture& t = r.textures[static_cast<size_t>(m.texture)];
        ImGui::Indent();
        char texture_line[256];
        std::snprintf(texture_line, sizeof texture_line, "texture %s, %d x %d", t.name.c_str(), t.width, t.height);
        text_wrapped_at_spaces(texture_line);
        ImGui::Unindent();
      }
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Clips")) {
    for (const rig::Clip& c : r.clips) {
      format_clip_line(c, line, sizeof line);
      ImGui::Bullet();
      text_wrapped_at_spaces(line);
    }
    ImGui::TreePop();
  }
  char header[64];
  std::snprintf(header, sizeof header, "Warnings (%zu)###warnings", r.warnings.size());
  if (ImGui::CollapsingHeader(header, r.warnings.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen)) {
    for (const rig::Diagnostic& d : r.warnings) {
      // The code cut to the column ("...", whole in its tooltip) when it is longer than that.
      char code[128];
      std::snprintf(code, sizeof code, "[%s]", d.code.c_str());
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
      text_elided(code);
      ImGui::PopStyleColor();
      // The message after the code when its first word still fits there, else below it (not
      // SameLine and then a new line: the cursor past the code would count as content width).
      const char* first_end = d.message.data();
      while (*first_end && *first_end != ' ') ++first_end;
      const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
      if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x +
              ImGui::CalcTextSize(d.message.data(), first_end).x <=
          right)
        ImGui::SameLine();
      // At spaces only: ImGui's own wrapping split "6.0%" into "6." and "0%".
      text_wrapped_at_spaces(d.message.data(), d.message.data() + d.message.size());
    }
  }
  ImGui::End();
}

}  // namespace ui
