#pragma once
// The heat scheme: bone heat diffusion (Baran and Popovic, "Automatic Rigging and Animation of
// 3D Characters", SIGGRAPH 2007), the method behind Blender's "With Automatic Weights", made
// robust where Blender's fails. For each candidate joint j the weights w_j solve
//
//   (L + M H) w_j = M H p_j
//
// over the welded surface: L the cotangent Laplacian (rig/cotangent_laplacian.h), M the lumped
// areas, H_i = c / d_i^2 with d_i the distance from point i to the nearest bone segment it can
// see (rig/bone_attachment.h: stretched where the surface faces away from the bone; a path to a
// bone is blocked only where it enters the surface through a front face, so a bone lying partly
// outside a thin limb still counts), p_j,i = 1 when that bone is j's, c = 4 (scheme_heat.cpp says
// why). The weights are the equilibrium
// temperature of the surface when each bone heats what it sees: smooth, 1 near a bone's own
// surface, blending across joints. One sparse Cholesky factorisation (Eigen's SimplicialLDLT)
// and one solve per attached joint.
//
// What Blender's lacks: positions are welded first (importers split vertices per face corner,
// which cuts the surface into pieces the heat cannot cross) and mapped back; the model is scaled
// to unit size; pieces of surface (connected components) are solved together but each is kept
// solvable: a piece no bone can see is attached to its nearest bones through the mesh, and
// points in no triangle (or only degenerate ones) take the two-segment scheme's weights, both
// counted in the scheme's notes.

#include "rig/schemes.h"

namespace rig {

// The row function (see SchemeFunction): needs input.mesh (no mesh: no influence). Weights are
// clipped to [0, 1], pruned and capped by input.settings (rig/influence_prune.h), summing to 1.
// Reports progress and stops early on cancel. Allocates O(vertices x influences); the
// factorisation's memory grows with the mesh's fill-in (docs/PERFORMANCE.md gives figures).
void heat_scheme(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

}  // namespace rig
