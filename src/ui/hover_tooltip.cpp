#include <imgui.h>

#include "session/editor_state.h"
#include "session/vertex_pick.h"
#include "ui/panels.h"

namespace ui {

void draw_hover_tooltip(const session::EditorState& s, const session::ViewHit& hit) {
  if (!s.session.loaded()) return;
  const rig::Rig& r = s.session.rig();
  const rig::Skeleton& sk = r.skeleton;
  if (hit.joint >= 0) {
    const size_t j = static_cast<size_t>(hit.joint);
    const std::vector<uint32_t>& counts = s.session.weighted_vertex_counts();
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(sk.names[j].c_str());
    ImGui::TextDisabled("weights %u vertices", j < counts.size() ? counts[j] : 0u);
    ImGui::EndTooltip();
    return;
  }
  if (hit.mesh < 0 || static_cast<size_t>(hit.mesh) >= s.session.weights().size()) return;
  const rig::VertexWeights& w = s.session.weights()[static_cast<size_t>(hit.mesh)];
  const size_t v = static_cast<size_t>(hit.vertex);
  if (v >= w.vertex_count()) return;
  const int joint = s.session.painted_joint();
  float on_joint = 0.0f;
  for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
    if (static_cast<int>(i->joint) == joint) on_joint += i->weight;
  ImGui::BeginTooltip();
  ImGui::Text("vertex %d of %s", hit.vertex, r.meshes[static_cast<size_t>(hit.mesh)].name.c_str());
  if (joint >= 0) ImGui::Text("%s: %.4f", sk.names[static_cast<size_t>(joint)].c_str(), on_joint);
  ImGui::Separator();
  if (w.begin(v) == w.end(v)) ImGui::TextDisabled("no influence");
  for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
    ImGui::Text("%-18s %.4f", i->joint < sk.names.size() ? sk.names[i->joint].c_str() : "?", i->weight);
  ImGui::EndTooltip();
}

}  // namespace ui
