#pragma once
// What a click on the 3D view picks among the mesh vertices: the posed vertex under the cursor,
// skinned on the CPU exactly as the GPU draws it. No GL, so the editor's pick is unit tested.

#include <vector>

#include <glm/glm.hpp>

#include "session/editor_state.h"
#include "session/rig_session.h"

namespace session {

// A vertex of one of the rig's meshes; both -1 when nothing was picked.
struct VertexHit {
  int mesh = -1;
  int vertex = -1;
  float depth = 2.0f;  // the vertex's normalised device depth, -1 near to 1 far; 2 without a hit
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

// The vertex the user sees under `pixel`: the nearest corner of the posed triangle drawn there
// (nearest the camera), or, where no triangle covers the pixel (a point cloud, a mesh seen
// edge-on), pick_posed_vertex within 10 pixels. Same conventions and scratch as pick_posed_vertex;
// the depth is that of the surface at the pixel.
VertexHit pick_surface_vertex(const RigSession& session, const glm::mat4& view_projection, const glm::vec2& viewport,
                              const glm::vec2& pixel, std::vector<glm::vec3>* scratch);

// What a click in the 3D view takes: a joint or a vertex (the other -1).
struct ViewHit {
  int joint = -1;
  int mesh = -1, vertex = -1;
};

// What the user sees under `pixel` of the 3D view (same conventions as pick_posed_vertex): a
// joint's gizmo when bones are shown (state.show_bones; without the non-deforming ones when
// state.deforming_only) and that gizmo is visible there, else the vertex pick_surface_vertex
// finds. A gizmo is visible
// when x-ray is on, when it belongs to the selection's chain (drawn in front), or when it lies in
// front of the mesh under the cursor; a bone hidden inside the mesh never takes the click from the
// surface. Allocates nothing once `scratch` has grown to the largest mesh.
ViewHit pick_in_view(const EditorState& state, const glm::mat4& view_projection, const glm::vec2& viewport,
                     const glm::vec2& pixel, std::vector<glm::vec3>* scratch);

}  // namespace session
