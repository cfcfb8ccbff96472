#pragma once
// Which side of a mesh's triangles can be seen: a renderer may skip the other side (back-face
// culling halves a software rasteriser's triangle work) only where the mesh says so.

#include <cstdint>

#include "rig/mesh.h"

namespace rig {

// kTwoSided: both sides may show (an open surface: a cape, hair cards, a neck hole; non-manifold
// or inconsistently wound triangles; a shell with no volume). Otherwise every shell of the mesh
// (after welding positions, rig/weld.h) is closed, each edge shared by exactly two triangles
// wound against each other, and encloses a volume on the same side: kCounterClockwise when its
// triangles are counter-clockwise seen from outside (OpenGL's default front face), kClockwise
// when clockwise. Degenerate triangles (two corners at one position) are left out.
enum class Facing : uint8_t { kTwoSided, kCounterClockwise, kClockwise };

// The facing of `mesh` in its bind pose (model space). Allocates O(vertices + triangles) scratch;
// O(n log n). Called once per mesh on load.
Facing mesh_facing(const Mesh& mesh);

}  // namespace rig
