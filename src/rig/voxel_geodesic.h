#pragma once
// Geodesic distances through a solid voxel grid (rig/voxel_grid.h), the second step of geodesic
// voxel binding (Dionne and de Lasa, SCA 2013): Dijkstra's algorithm from a set of seed cells
// over the 26 neighbours of each solid cell, a step as long as the line between the two cells'
// centres (1, sqrt 2 or sqrt 3 cell edges), so a distance never leaves the solid: from a hand to
// the hip it runs up the arm and down the body, not through the air.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig/voxel_grid.h"

namespace rig {

class SchemeProgress;

// The solid cells of a grid, numbered 0..size()-1 in grid order, with their solid neighbours.
// 4 bytes per grid cell (id_of) plus 8 per solid cell and 4 per pair of solid 26-neighbours (at
// most 26 per cell, so at most 112 bytes per solid cell in all).
struct SolidCells {
  std::vector<int32_t> id_of;  // per grid cell: its solid number, or -1 when it is exterior
  std::vector<uint32_t> cell;  // per solid number: its grid cell index
  // The neighbours of solid cell s: edge[edge_first[s] .. edge_first[s + 1]), each a solid number
  // in the low 30 bits and in the top two the step: 1 (a face), 2 (an edge) or 3 (a corner)
  // coordinates that differ, so its length is sqrt of that in cell edges.
  std::vector<uint32_t> edge_first, edge;

  size_t size() const { return cell.size(); }
};

// Numbers the solid cells of `grid` (after fill_exterior) into `out` (storage reused). Returns
// false, leaving `out` empty, when there are 2^30 solid cells or more.
bool number_solid(const VoxelGrid& grid, SolidCells* out);

// One search's working memory: 5 bytes per solid cell, and the open cells of three distance
// buckets (4 bytes per entry; a cell can wait in a bucket once per shortening of its path, so at
// most 26 times, and in practice the buckets hold the front of the search). Grown by the first
// searches on a grid and reused after.
struct GeodesicWork {
  std::vector<float> distance;  // per solid cell, in the grid's units; +inf where no seed reaches
  std::vector<uint8_t> done;    // per solid cell: its distance is final
  std::vector<uint32_t> bucket[3];
  std::vector<uint32_t> waiting;  // seeds not yet reached by the sweep
};

// Computes into work->distance, for every solid cell, the shortest path length from the seeds
// (`seed_count` solid numbers, each starting at its own `initial` distance, in the grid's units,
// finite and >= 0; a repeated seed keeps its smallest start) through solid cells, steps between
// the centres of 26-neighbours. Cells no seed reaches keep +inf. Checks `progress` (may be null)
// for a cancel every 65536 settled cells and returns false when it is set (distances then
// unspecified); true otherwise.
bool geodesic_distances(const VoxelGrid& grid, const SolidCells& solid, const uint32_t* seeds, const float* initial,
                        size_t seed_count, GeodesicWork* work, SchemeProgress* progress);

}  // namespace rig
