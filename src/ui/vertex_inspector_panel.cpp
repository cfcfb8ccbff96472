#include <algorithm>
#include <cstdio>
#include <cstring>

#include <imgui.h>

#include "session/editor_state.h"
#include "ui/elide_text.h"
#include "ui/layout.h"
#include "ui/panels.h"
#include "ui/wrap_text.h"

namespace ui {

namespace {

// Text is formatted into stack buffers, never std::string: a frame allocates nothing.
using Cell = char[64];

// The joint column keeps at least this many characters before the numbers get a fourth decimal.
constexpr int kJointChars = 14;

// Whether the mouse is over the last item. Not IsItemHovered: the row's Selectable spans every
// column and holds the hover for itself.
bool over_last_item() {
  return ImGui::IsMouseHoveringRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

// `v` with at most `decimals` decimals, as many as fit `width` pixels; with none, "%.2g" when
// that is narrower. The tooltip gives the whole value.
void fit_number(float v, int decimals, float width, Cell out) {
  for (int d = decimals; d >= 0; --d) {
    std::snprintf(out, sizeof(Cell), "%.*f", d, v);
    if (ImGui::CalcTextSize(out).x <= width) return;
  }
  Cell short_form;
  std::snprintf(short_form, sizeof short_form, "%.2g", v);
  if (ImGui::CalcTextSize(short_form).x < ImGui::CalcTextSize(out).x)
    std::snprintf(out, sizeof(Cell), "%s", short_form);
}

void number_cell(float v, int decimals, float width, const char* what) {
  Cell text;
  fit_number(v, decimals, width, text);
  ImGui::TextUnformatted(text);
  if (over_last_item()) ImGui::SetTooltip("%s: %.7g", what, v);
}

// A column's header cut to the column (an abbreviation ending in '.'), its whole name and what
// it holds in the tooltip.
void header(int column, const char* name, const char* tip_name, const char* tip) {
  ImGui::TableSetColumnIndex(column);
  Cell shown;
  const size_t n =
      elide_to_width(name, ImGui::GetContentRegionAvail().x, shown, sizeof shown, ".") ? std::strlen(shown) : 0;
  if (n >= 3 && (shown[n - 2] == '-' || shown[n - 2] == ' ')) std::memmove(shown + n - 2, shown + n - 1, 2);  // "two."
  ImGui::PushID(column);
  ImGui::TableHeader(shown);
  ImGui::PopID();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", tip_name, tip);
}

}  // namespace

// The table has a fixed column per scheme and one for the distance, each as wide as a weight
// with three decimals (four when the joint column still keeps kJointChars characters), and the
// joint's name in the rest, cut with "..." and whole in its tooltip: it fits the right column at
// 1280x720 (about 280 pixels) without sideways scrolling.
void draw_vertex_inspector_panel(session::EditorState& s) {
  if (!place_next(Slot::kVertex)) return;
  ImGui::Begin("Vertex", nullptr, kPanelFlags);
  const session::PickedVertex& v = s.picked;
  if (!s.session.loaded() || v.mesh < 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    text_wrapped_at_spaces("Click the mesh to pick the nearest vertex of the current pose.");
    ImGui::PopStyleColor();
    ImGui::End();
    return;
  }
  const rig::Rig& r = s.session.rig();
  char line[512];
  std::snprintf(line, sizeof line, "mesh '%s', vertex %d, bind position (%.4f, %.4f, %.4f)",
                r.meshes[static_cast<size_t>(v.mesh)].name.c_str(), v.vertex, v.bind_position.x, v.bind_position.y,
                v.bind_position.z);
  text_wrapped_at_spaces(line);

  const ImGuiStyle& style = ImGui::GetStyle();
  const int numbers = static_cast<int>(rig::kSchemeCount) + 1;
  const float per_column = 2.0f * style.CellPadding.x + 1.0f;  // padding and a border
  const float joint_min = ImGui::CalcTextSize("W").x * kJointChars + per_column;
  const float four = ImGui::CalcTextSize("0.0000").x;
  const int decimals =
      ImGui::GetContentRegionAvail().x - static_cast<float>(numbers) * (four + per_column) >= joint_min ? 4 : 3;
  const float number_w = decimals == 4 ? four : ImGui::CalcTextSize("0.000").x;
  if (ImGui::BeginTable("weights", numbers + 1, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("joint", ImGuiTableColumnFlags_WidthStretch);
    for (int k = 0; k < numbers; ++k) ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, number_w);
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    header(0, "joint", "joint", "the joints that weight this vertex under any scheme; click one to select it");
    for (size_t k = 0; k < rig::kSchemeCount; ++k) {
      const rig::SchemeInfo& scheme = rig::schemes()[k];
      header(static_cast<int>(k) + 1, scheme.name, scheme.name, scheme.label);
    }
    header(numbers, "distance", "distance", "from the vertex's bind position to the joint's, in model units");
    for (const session::PickedVertex::Row& row : v.rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const int j = static_cast<int>(row.joint);
      const char* name = r.skeleton.names[row.joint].c_str();
      Cell shown;
      const bool cut = elide_to_width(name, ImGui::GetContentRegionAvail().x, shown, sizeof shown);
      ImGui::PushID(j);
      if (ImGui::Selectable(shown, j == s.selected_joint(), ImGuiSelectableFlags_SpanAllColumns))
        session::select_joint(&s, j);
      ImGui::PopID();
      const bool row_hovered = ImGui::IsItemHovered();
      bool cell_tooltip = false;
      for (size_t k = 0; k < rig::kSchemeCount; ++k) {
        ImGui::TableNextColumn();
        if (row.has[k]) {
          number_cell(row.weight[k], decimals, number_w, rig::schemes()[k].name);
        } else {
          // "-": no influence; "?": a global solve that is not the current scheme.
          ImGui::TextDisabled(v.known[k] ? "-" : "?");
          if (over_last_item())
            ImGui::SetTooltip(v.known[k] ? "%s: no influence" : "%s: computed only as the current scheme",
                              rig::schemes()[k].name);
        }
        cell_tooltip = cell_tooltip || over_last_item();
      }
      ImGui::TableNextColumn();
      number_cell(row.distance, decimals, number_w, "distance");
      cell_tooltip = cell_tooltip || over_last_item();
      if (cut && row_hovered && !cell_tooltip) ImGui::SetTooltip("%s", name);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace ui
