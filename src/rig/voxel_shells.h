#pragma once
// Which bones a closed shell of a mesh holds: the part of geodesic voxel binding that keeps two
// touching pieces apart. The voxel solid of a whole mesh joins every piece that touches another
// (their surface voxels meet), so a box resting on another would share its bone's weights; but a
// closed shell with a bone inside is a rigid or separately deforming piece, which an artist binds
// to the bones inside it only. A shell with no bone inside (an eye, a tooth, a button) or one that
// is not closed (clothing, a surface with a hole) keeps every bone.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "rig/voxel_grid.h"

namespace rig {

class SchemeProgress;

// Per distinct vertex its shell, and per shell the candidates it may bind to.
struct ShellBones {
  std::vector<uint32_t> shell_of;  // per vertex: its shell (vertices joined by triangles)
  std::vector<int32_t> row_of;     // per shell: its row of `allowed`, or -1 when it may bind to every candidate
  std::vector<uint8_t> allowed;    // rows of candidate_count bytes: 1 where the candidate's bone is inside
  size_t candidate_count = 0;
  size_t restricted_shells = 0;  // shells with a row

  // True when vertex `v` may bind to candidate `c`.
  bool allows(size_t v, size_t c) const {
    const int32_t row = row_of[shell_of[v]];
    return row < 0 || allowed[static_cast<size_t>(row) * candidate_count + c] != 0;
  }
};

// Finds the shells of the `count` vertices at `positions` (in the units of `grid`) joined by the
// `triangle_count` triangles of `triangles` (three vertex numbers each; a triangle with a number
// >= count or a corner that is not finite joins nothing), voxelises each shell alone in a window
// of `grid` (`grid` must be the whole mesh's solid, after fill_exterior), and gives a row to each
// shell that is closed (its solid has interior cells) and holds some candidate's bone: candidate c
// is inside when one of the grid cells raster_cells[raster_first[c] .. raster_first[c + 1]) (grid
// indices of the cells its bone segments pass through) is solid in the shell's own voxelisation.
// With one shell the grid itself is that shell's solid. Windows are voxelised largest shells
// first while their cells sum to at most twice the grid's; shells past that keep every candidate.
// Returns false when `progress` (may be null) asked to cancel; allocates O(vertices + triangles +
// grid cells).
bool find_shell_bones(const VoxelGrid& grid, const glm::vec3* positions, size_t count, const uint32_t* triangles,
                      size_t triangle_count, const uint32_t* raster_first, const uint32_t* raster_cells,
                      size_t candidate_count, SchemeProgress* progress, ShellBones* out);

}  // namespace rig
