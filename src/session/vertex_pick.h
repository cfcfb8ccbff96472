#pragma once
// What a click on the 3D view picks among the mesh vertices: the posed vertex under the cursor,
// skinned on the CPU exactly as the GPU draws it. No GL, so the editor's pick is unit tested.

#include <vector>

#include <glm/glm.hpp>

#include "session/rig_session.h"

namespace session {

// A vertex of one of the rig's meshes; both -1 when nothing was picked.
struct VertexHit {
  int mesh = -1;
  int vertex = -1;
};

// Skins every mesh of `session` at its current pose as the GPU draws it (RigSession::skin_mesh:
// the session's skinning method on the packed top-4 weights, fastest kernel) and returns the
// vertex that projects within `max_px` pixels of `pixel` and lies nearest the camera, over all
// meshes. `view_projection` and `viewport` (pixels, width and height > 0) are the 3D view's;
// pixels count from its top-left corner. Returns {-1, -1} when no rig is loaded or no vertex is
// near enough. `scratch` holds the posed positions and is only grown (to the largest mesh), so a
// click after the first allocates nothing.
VertexHit pick_posed_vertex(const RigSession& session, const glm::mat4& view_projection, const glm::vec2& viewport,
                            const glm::vec2& pixel, float max_px, std::vector<glm::vec3>* scratch);

}  // namespace session
