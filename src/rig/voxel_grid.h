#pragma once
// Solid voxelisation of a triangle mesh, the first step of geodesic voxel binding (Dionne and de
// Lasa, SCA 2013): the cells that a triangle overlaps are the surface, the cells that a flood from
// the grid's border reaches without crossing the surface are the exterior, everything else is
// solid. Several shells and intersecting pieces need nothing special; a shell with a hole lets the
// flood in and keeps only its surface cells, so it degrades to a thin solid instead of failing.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace rig {

class SchemeProgress;

// A cell's class. kEmpty exists only between mark_surface and fill_exterior.
enum class VoxelLabel : uint8_t { kEmpty = 0, kSurface = 1, kExterior = 2, kInterior = 3 };

// A box of cubic cells, x fastest, then y, then z. The outermost layer of cells on every side is
// a border that no triangle is marked in, so a flood from it reaches every exterior cell and a
// cell's 26 neighbours of any inner cell exist. One byte per cell.
struct VoxelGrid {
  glm::ivec3 dims{0};          // cells per axis, the border included
  glm::vec3 origin{0.0f};      // the low corner of cell (0, 0, 0), in the units of the positions
  float cell = 0.0f;           // a cell's edge length, same units
  std::vector<uint8_t> label;  // a VoxelLabel per cell

  size_t cell_count() const { return static_cast<size_t>(dims.x) * dims.y * dims.z; }
  size_t index(int x, int y, int z) const { return (static_cast<size_t>(z) * dims.y + y) * dims.x + x; }
  glm::ivec3 coords(size_t i) const {
    const size_t x = i % dims.x, yz = i / dims.x;
    return {static_cast<int>(x), static_cast<int>(yz % dims.y), static_cast<int>(yz / dims.y)};
  }
  glm::vec3 center(const glm::ivec3& c) const { return origin + (glm::vec3(c) + 0.5f) * cell; }
  // The cell holding `p`, clamped into the inner box (never the border); `p` must be finite.
  glm::ivec3 cell_of(const glm::vec3& p) const;
  bool solid(size_t i) const {
    return label[i] == uint8_t(VoxelLabel::kSurface) || label[i] == uint8_t(VoxelLabel::kInterior);
  }
};

// Sizes `grid` to hold the box [lo, hi] (finite, lo <= hi) with `resolution` (>= 1) cells along
// its longest side (at least one cell along every side) plus the border, every cell kEmpty.
// Returns false, leaving `grid` empty, when the box has no extent (its longest side is not above
// 0) or the grid would need more than `max_cells` cells. Allocates one byte per cell.
bool layout_grid(const glm::vec3& lo, const glm::vec3& hi, int resolution, size_t max_cells, VoxelGrid* grid);

// Sizes `grid` as the inner cells first..last (inclusive, in the cells of `parent`) of `parent`
// plus a border: a window on the parent grid with the same cell size and aligned cells, every cell
// kEmpty. Allocates one byte per cell.
void layout_window(const VoxelGrid& parent, const glm::ivec3& first, const glm::ivec3& last, VoxelGrid* grid);

// True when the triangle (a, b, c) and the axis-aligned cube around `center` with half edge `half`
// overlap (the separating axis test of Akenine-Moeller, "Fast 3D Triangle-Box Overlap Testing",
// 2001: the box's three axes, the triangle's normal and the nine edge-axis cross products). A
// triangle of zero area is tested as its segment or point. Touching counts as overlapping.
bool triangle_overlaps_cube(const glm::vec3& center, float half, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c);

// Marks kSurface every inner cell of `grid` that one of the `triangle_count` triangles overlaps
// (`indices` three per triangle into `positions`, `count` of them). Triangles with an index out of
// range or a corner that is not finite are skipped. Cells are slightly enlarged (by 1e-4 of their
// edge) so that a surface lying on a cell face marks the cells on both sides. Checks `progress`
// (may be null) for a cancel request every few thousand triangles and returns false when it was
// set; returns true otherwise. Returns the triangles used in `*used` when given.
bool mark_surface(const glm::vec3* positions, size_t count, const uint32_t* indices, const uint32_t* triangles,
                  size_t triangle_count, VoxelGrid* grid, SchemeProgress* progress, size_t* used = nullptr);

// Labels kExterior every cell that a 6-connected flood from the border reaches through cells
// that are not kSurface, and kInterior the rest that are not kSurface. `queue` is working memory
// (up to 4 bytes per cell, kept for reuse). Returns the number of solid (surface or interior)
// cells.
size_t fill_exterior(VoxelGrid* grid, std::vector<uint32_t>* queue);

// Turns kInterior the exterior cells (after fill_exterior) that the triangles enclose, by a vote
// after the paper's (Dionne and de Lasa 2013, section 3): along each axis a cell looks both ways
// down its row of cells and sees the inside of a surface when the first triangle it meets faces
// away from it; it is inside on that axis when it sees an inside both ways, and inside when at
// least two of the three axes say so. (The paper takes either way; both ways keeps a lone open
// sheet, a cape, from filling the half of the grid behind it.) A hole lets the flood of
// fill_exterior into a shell, but it only changes the votes of the rows through it, so a body
// open at the neck or a sleeve stays solid. Facing comes from the winding, made outward by the
// sign of the volume the triangles enclose. `votes` is working memory (1 byte per cell, kept for
// reuse); the crossings of rows and triangles take 12 bytes each while it runs. Triangles as
// mark_surface takes them; returns the number of cells turned.
size_t fill_by_votes(const glm::vec3* positions, size_t count, const uint32_t* indices, const uint32_t* triangles,
                     size_t triangle_count, VoxelGrid* grid, std::vector<uint8_t>* votes);

}  // namespace rig
