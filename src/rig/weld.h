#pragma once
// Vertices that share a position: importers split a surface's vertices per face corner (at UV
// seams, hard edges, material borders), so the triangles of one closed surface do not share
// indices. Welding maps each vertex to one id per distinct position, for the topology checks
// (rig/facing.h) and the solves that need a connected surface.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace rig {

// Writes to `ids` (resized to positions.size()) an id per vertex, equal for vertices whose
// positions are bit for bit equal (+0 and -0 counted as equal), numbered 0..N-1 in the order of
// each position's first vertex; returns N, the number of distinct positions. Allocates
// O(vertices) scratch; O(n log n).
uint32_t weld_positions(const std::vector<glm::vec3>& positions, std::vector<uint32_t>* ids);

}  // namespace rig
