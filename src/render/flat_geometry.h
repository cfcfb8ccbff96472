#pragma once
// CPU-side geometry for unlit overlays: the ground grid and the bone gizmos. Pure functions over
// caller-owned vectors (cleared and refilled, storage reused), so they are tested without GL.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/skeleton.h"

namespace render {

// One vertex of an overlay: model-space position and RGBA8 colour.
struct FlatVertex {
  glm::vec3 position;
  glm::u8vec4 color;
};

// Lines (pairs of vertices) on the y = 0 plane around `center`, `half_extent` units out, one every
// `step` units; the two lines through the centre's axes are brighter. A step <= 0 gives none.
void build_grid(const glm::vec3& center, float half_extent, float step, std::vector<FlatVertex>* lines);

// How a joint relates to the selection, which decides its gizmo colour.
enum class JointRole : uint8_t { kOther, kSelected, kParent, kChild };

// Returns the role of `joint` when `selected` is the selected joint (-1: none).
JointRole joint_role(const rig::Skeleton& skeleton, int joint, int selected);

// The gizmo colour of each role.
glm::u8vec4 role_color(JointRole role);

// Triangles (triples of vertices) for the bone gizmos of a posed skeleton: an octahedral bone
// from each joint to each of its children, and a small octahedron at every joint. `model` holds
// one model matrix per joint; `joint_size` is the marker radius in model units (bones are as
// wide as a tenth of their length, at most 4 markers). Zero-length bones draw only markers.
void build_bones(const rig::Skeleton& skeleton, const glm::mat4* model, int selected, float joint_size,
                 std::vector<FlatVertex>* triangles);

}  // namespace render
