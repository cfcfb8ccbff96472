#include "session/vertex_pick.h"

#include "render/flat_geometry.h"
#include "render/picking.h"

namespace session {

VertexHit pick_posed_vertex(const RigSession& session, const glm::mat4& view_projection, const glm::vec2& viewport,
                            const glm::vec2& pixel, float max_px, std::vector<glm::vec3>* scratch) {
  VertexHit hit;
  if (!session.loaded()) return hit;
  const rig::Rig& r = session.rig();
  float best_depth = 2.0f;  // beyond the far plane's 1
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& mesh = r.meshes[m];
    const size_t n = mesh.vertex_count();
    if (scratch->size() < n) scratch->resize(n);
    // The packed weights rather than the scheme's full lists: a vertex with more than 4
    // influences is drawn from its top 4, and the pick must land where the user sees it.
    session.skin_mesh(m, scratch->data(), nullptr);
    float depth = 0.0f;
    const int v = render::pick_vertex(scratch->data(), n, view_projection, viewport, pixel, max_px, &depth);
    if (v >= 0 && depth < best_depth) {
      best_depth = depth;
      hit.mesh = static_cast<int>(m);
      hit.vertex = v;
      hit.depth = depth;
    }
  }
  return hit;
}

VertexHit pick_surface_vertex(const RigSession& session, const glm::mat4& vp, const glm::vec2& viewport,
                              const glm::vec2& pixel, std::vector<glm::vec3>* scratch) {
  VertexHit hit;
  if (!session.loaded()) return hit;
  const rig::Rig& r = session.rig();
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& mesh = r.meshes[m];
    if (mesh.indices.empty()) continue;
    if (scratch->size() < mesh.vertex_count()) scratch->resize(mesh.vertex_count());
    session.skin_mesh(m, scratch->data(), nullptr);
    float depth = 2.0f;
    uint32_t corner = 0;
    if (render::pick_triangle(scratch->data(), mesh.indices.data(), mesh.indices.size(), vp, viewport, pixel, &depth,
                              &corner) >= 0 &&
        depth < hit.depth) {
      hit.mesh = static_cast<int>(m);
      hit.vertex = static_cast<int>(corner);
      hit.depth = depth;
    }
  }
  return hit.mesh >= 0 ? hit : pick_posed_vertex(session, vp, viewport, pixel, 10.0f, scratch);
}

ViewHit pick_in_view(const EditorState& s, const glm::mat4& vp, const glm::vec2& viewport, const glm::vec2& pixel,
                     std::vector<glm::vec3>* scratch) {
  ViewHit out;
  if (!s.session.loaded()) return out;
  const VertexHit surface = pick_surface_vertex(s.session, vp, viewport, pixel, scratch);
  if (s.show_bones) {
    const rig::Skeleton& sk = s.session.rig().skeleton;
    const uint8_t* shown = s.deforming_only ? s.session.deforming().data() : nullptr;
    float depth = 2.0f;
    const int j = render::pick_joint(sk, s.session.pose().model().data(), vp, viewport, pixel, 8.0f, shown, &depth);
    const bool in_front = render::joint_role(sk, j, s.selected_joint()) != render::JointRole::kOther;
    // A small allowance: a bone on the surface (a finger's tip) should still win.
    if (j >= 0 && (s.xray || in_front || surface.mesh < 0 || depth <= surface.depth + 1e-4f)) {
      out.joint = j;
      return out;
    }
  }
  out.mesh = surface.mesh;
  out.vertex = surface.vertex;
  return out;
}

}  // namespace session
