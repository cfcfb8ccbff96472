#include "session/vertex_pick.h"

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
    }
  }
  return hit;
}

}  // namespace session
