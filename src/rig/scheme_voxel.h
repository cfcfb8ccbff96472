#pragma once
// The `voxel` scheme (issue 13, point 6): geodesic voxel binding (Dionne and de Lasa, "Geodesic
// Voxel Binding for Production Character Meshes", SCA 2013), the binding Maya uses by default.
// The mesh is voxelised as a solid (rig/voxel_grid.h), each candidate's bone segments are
// rasterised into it and the geodesic distance from them through the solid is computed for every
// voxel (rig/voxel_geodesic.h); a vertex's distance to a bone is its voxel's distance plus the
// distance from the vertex to that voxel's centre, turned into a weight by the paper's falloff,
// the largest few kept, smoothed over the mesh's edges and pruned (rig/influence_prune.h).
//
// Several shells, intersecting pieces, holes and non-manifold edges need no repair: they are all
// just voxels. A closed shell with bones inside it binds only to those bones (rig/voxel_shells.h),
// so two pieces that touch do not share weights; a shell with no bone inside (an eye, a tooth, a
// piece of clothing) binds through the solid it touches.

#include <cstddef>

#include "rig/schemes.h"

namespace rig {

// The falloff of the paper (section 4; Maya's "falloff", 0.2 there by default), alpha in [0, 1]:
//   w = (1 / ((1 - alpha) d + alpha d^2))^2,
// with d the geodesic distance in units of the model's longest side, so that the weights do not
// depend on the model's scale. Larger alpha falls off faster: 1 is the sharpest the formula gives
// (w = 1 / d^4). Chosen at 1 by measuring `rigscope compare` against the authored weights of the
// test models: artists' (and Blender's) weights are sharper than even this, and 1 gave the lower
// mean L1 on five of the seven (docs/WEIGHTS.md's models), 0.2 only on the two whose files blend
// six influences per vertex.
inline constexpr float kVoxelFalloff = 1.0f;

// The distance below which a vertex counts as on a bone (same units as d): every bone within it
// shares the vertex equally instead of one taking an infinite weight.
inline constexpr float kVoxelMinDistance = 1e-3f;

// The most cells a voxel grid may have (its box, the one-cell border included): a requested or
// chosen resolution that needs more is lowered until it fits, and a note says so.
inline constexpr size_t kVoxelMaxCells = size_t{1} << 23;

// The resolution (cells along the longest side of the model's bounds) when
// SchemeSettings::voxel_resolution is 0: 6 cells per cube root of the mesh's distinct vertex
// positions, within 48..160, lowered further (by eighths) while the grid's box would have more
// than kVoxelDefaultCells cells. A mesh's vertex count follows the detail it models (fingers,
// ears, the gap between the legs), and the voxels must resolve that detail to keep those parts
// apart; the bounds keep a bulky model's solid, and so the time, in check (0.16 s on two cores
// for the 10,000-vertex, 65-bone synthetic rig, under 0.2 s on each test model).
inline constexpr size_t kVoxelDefaultCells = size_t{1} << 21;

// A chosen resolution (not one set in SchemeSettings) is lowered further, down to 16, while the
// searches would visit more than this many cells (solid cells times the bones that pass through
// the solid): about 0.1 s on two cores, so that a file of 64 small boxes crossed by 66 bones each
// takes seconds, not half a minute.
inline constexpr size_t kVoxelDefaultVisits = size_t{1} << 21;
int default_voxel_resolution(size_t distinct_positions);

// The row function (see SchemeFunction). Memory, all of it allocated per call and released on
// return: per cell of the grid's box 5 bytes kept (label and solid number) and 5 while the solid
// is built (flood queue and votes), at most kVoxelMaxCells cells; per solid cell at most 112
// bytes (its number and its solid neighbours, 4 bytes each); per worker thread 5 bytes per solid
// cell plus the search's open front (4 bytes per entry), and 8 * max_influences bytes per
// distinct vertex position. The 10,000-vertex synthetic rig: a 1.3 million-cell box, 45,000 solid
// cells, about 17 MB at the peak. Work runs on every core, one bone at a time per thread.
//
// Never fails: without candidates every vertex gets no influence; a vertex whose position is not
// finite gets none either; when the mesh cannot be voxelised (no mesh, no triangle with finite
// corners, all positions equal) every vertex gets its nearest bone segment's joint with weight 1
// (nearest_segment_scheme's answer), and so does a vertex that lies outside the solid or that no
// bone reaches through it; scratch->notes then says how many. A cancel request (input.progress)
// is checked every few milliseconds; the call then returns early with `out` unspecified.
void voxel_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

}  // namespace rig
