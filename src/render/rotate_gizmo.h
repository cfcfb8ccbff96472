#pragma once
// The rotation gizmo of the selected joint, GL-free: three rings around the joint, each
// perpendicular to one axis of its frame (the columns of its model matrix), that the user drags
// to turn the joint about that axis (Blender's rotate gizmo). Geometry, hit test and drag angle
// are pure functions, so the editor's posing is tested without a window.

#include <vector>

#include <glm/glm.hpp>

#include "render/flat_geometry.h"

namespace render {

struct RotateGizmo {
  glm::vec3 center{0.0f};
  glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // unit length, in model space
  float radius = 1.0f;                                    // model units
};

// The gizmo of a joint whose model matrix is `joint_model`, with rings of `radius` model units
// (axes normalised; a degenerate column keeps the model axis).
RotateGizmo rotate_gizmo(const glm::mat4& joint_model, float radius);

// The rings' radius for a model of bounding radius `model_radius`: large enough to grab, small
// enough to leave the joint's neighbours in view.
float gizmo_radius(float model_radius);

// Lines (pairs of vertices) for the three rings, 48 segments each, X red, Y green, Z blue;
// `hot_axis` (0-2, or -1) drawn brighter. Storage is reused.
void build_rotate_gizmo(const RotateGizmo& gizmo, int hot_axis, std::vector<FlatVertex>* lines);

// The axis (0-2) whose ring passes within `max_px` pixels of `pixel`, the nearest; -1 for none.
// Same pixel conventions as render::pick_joint.
int pick_gizmo_axis(const RotateGizmo& gizmo, const glm::mat4& view_projection, const glm::vec2& viewport,
                    const glm::vec2& pixel, float max_px);

// The angle in radians (right-handed about the axis) by which a drag from pixel `from` to pixel
// `to` turns the ring of `axis`: the cursor's rays met with the ring's plane, the angle between the
// two points seen from the centre. 0 when a ray misses the plane (the ring seen edge-on).
float gizmo_drag_angle(const RotateGizmo& gizmo, int axis, const glm::mat4& view_projection, const glm::vec2& viewport,
                       const glm::vec2& from, const glm::vec2& to);

}  // namespace render
