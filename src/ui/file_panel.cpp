#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "rig/demo_rig.h"
#include "session/editor_state.h"
#include "ui/elide_text.h"
#include "ui/layout.h"
#include "ui/panels.h"
#include "ui/wrap_text.h"

namespace ui {

namespace {

bool is_model_file(const std::filesystem::path& p) {
  static const char* kExtensions[] = {".dae", ".fbx", ".gltf",  ".glb", ".x",    ".md5mesh", ".iqm",  ".smd",
                                      ".obj", ".3ds", ".blend", ".bvh", ".ms3d", ".b3d",     ".ogex", ".ply"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(std::begin(kExtensions), std::end(kExtensions), ext) != std::end(kExtensions);
}

// The panel's own scratch, not editor state: its path field and the folder it shows with that
// folder's listing, read again only when the folder changes, and a button per demo rig (from the
// demo table, made once). The editor has one file panel.
struct FilePanel {
  std::vector<std::string> demos;  // "demo:NAME" for every name of rig::demo_rig_names()
  std::string path;
  std::string dir;
  std::string listed;                                 // the folder `entries` was read from
  std::vector<std::pair<std::string, bool>> entries;  // name, is a folder
};

FilePanel& file_panel() {
  static FilePanel panel;
  return panel;
}

FilePanelGeometry g_geometry;

}  // namespace

const FilePanelGeometry& file_panel_geometry() {
  return g_geometry;
}

void draw_file_panel(session::EditorState& s) {
  FilePanel& p = file_panel();
  if (!place_next(Slot::kFiles)) return;
  ImGui::Begin("Open", nullptr, kPanelFlags);
  ImGui::SetNextItemWidth(-60.0f);
  const bool enter = ImGui::InputText("##path", &p.path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !p.path.empty()) session::request_load(&s, p.path);
  // The export: the model with the weights shown, to the path in the field (its extension picks
  // the format). The button waits for a computation to finish, so the weights written are those
  // on screen.
  ImGui::BeginDisabled(!s.session.loaded() || s.session.computing());
  ImGui::SetNextItemWidth(-60.0f);
  ImGui::InputText("##export", &s.export_path);
  g_geometry.export_path = last_item_rect();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("where Export writes: .glb, .gltf, .dae, .fbx or .assbin");
  ImGui::SameLine();
  if (ImGui::Button("Export") && !s.export_path.empty()) s.export_requested = true;
  g_geometry.export_button = last_item_rect();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "write the model with the weights shown (the scheme's in place of the file's, cut to what the format "
        "holds), its skeleton and clips; never over the model's own files");
  ImGui::EndDisabled();
  if (p.demos.empty())
    for (const std::string& name : rig::demo_rig_names()) p.demos.push_back("demo:" + name);
  // One button per demo, as many to a line as the column holds.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  for (size_t i = 0; i < p.demos.size(); ++i) {
    const float width = ImGui::CalcTextSize(p.demos[i].c_str()).x + 2.0f * style.FramePadding.x;
    if (i > 0 && ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
    if (ImGui::Button(p.demos[i].c_str())) session::request_load(&s, p.demos[i]);
  }

  // The folder listing is read when the folder changes, not every frame.
  std::vector<std::pair<std::string, bool>>& entries = p.entries;
  if (p.dir.empty()) p.dir = std::filesystem::current_path().string();
  if (p.listed != p.dir) {
    p.listed = p.dir;
    entries.clear();
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(p.dir, ec)) {
      const bool dir = e.is_directory(ec);
      if (dir || is_model_file(e.path())) entries.emplace_back(e.path().filename().string(), dir);
    }
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.second != b.second ? a.second : a.first < b.first; });
  }
  text_wrapped_at_spaces(p.dir.data(), p.dir.data() + p.dir.size());
  ImGui::BeginChild("entries", ImVec2(0, 0), true);
  if (ImGui::Selectable("..")) p.dir = std::filesystem::path(p.dir).parent_path().string();
  for (const auto& [name, dir] : entries) {
    // Not std::strings: a frame allocates nothing. A name too long for the list is cut ("...")
    // and whole in its tooltip.
    char whole[512], label[512];
    std::snprintf(whole, sizeof whole, "%s%s", name.c_str(), dir ? "/" : "");
    const bool cut = elide_to_width(whole, ImGui::GetContentRegionAvail().x, label, sizeof label);
    ImGui::PushID(whole);
    const bool chosen = ImGui::Selectable(label, false, ImGuiSelectableFlags_AllowDoubleClick);
    ImGui::PopID();
    if (cut && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", whole);
    if (chosen && (dir || ImGui::IsMouseDoubleClicked(0))) {
      const std::string full = (std::filesystem::path(p.dir) / name).string();
      if (dir) {
        p.dir = full;
      } else {
        p.path = full;
        session::request_load(&s, full);
      }
    }
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ui
