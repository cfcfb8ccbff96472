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

// How a joint relates to the selection, which decides its gizmo colour and whether it is drawn
// in front of the mesh: the selected joint, its ancestors up to the root and its children form
// the selection's chain.
enum class JointRole : uint8_t { kOther, kSelected, kAncestor, kChild };

// Returns the role of `joint` when `selected` is the selected joint (-1: none).
JointRole joint_role(const rig::Skeleton& skeleton, int joint, int selected);

// The gizmo colour of each role: white for the selection, a warm grey for its chain, a cool grey
// for the rest; none is a hue of the heatmap ramp (blue, cyan, green, yellow, red).
glm::u8vec4 role_color(JointRole role);
// The colour of a joint that weights no vertex: dim, so scene roots and helpers stay out of the way.
glm::u8vec4 non_deforming_color();
// The dark outline drawn around the selected bone.
glm::u8vec4 outline_color();

// How build_bones draws a skeleton.
struct BoneStyle {
  int selected = -1;                   // the selected joint, or -1
  float joint_size = 0.01f;            // the marker radius in model units
  const uint8_t* deforming = nullptr;  // per joint, non-zero when it weights a vertex; null: all do
  bool deforming_only = false;         // leave the other joints out entirely
};

// Triangles (triples of vertices) for the bone gizmos of a posed skeleton: an octahedral bone
// from each joint to each of its children (it belongs to the joint it starts at), and a small
// octahedron at every joint. `model` holds one model matrix per joint. Bones are as wide as a
// tenth of their length (at most 4 markers); non-deforming joints are thin and dim, or absent with
// deforming_only. Zero-length bones draw only markers. The triangles of the selection's chain
// (and the selected bone's dark outline, before it) come last, from vertex `*in_front_first` on:
// the renderer draws those over the mesh. Storage is reused; a call allocates only to grow it.
void build_bones(const rig::Skeleton& skeleton, const glm::mat4* model, const BoneStyle& style,
                 std::vector<FlatVertex>* triangles, size_t* in_front_first);

}  // namespace render
