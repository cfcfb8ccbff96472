#pragma once
// Picking joints and vertices under the mouse: pure maths over projected positions, no GL.
// Pixels count from the top-left corner of a viewport of `viewport` pixels.

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "rig/skeleton.h"

namespace render {

// Projects a model-space point to pixels; returns false when it is behind the camera.
bool project_to_pixels(const glm::mat4& view_projection, const glm::vec2& viewport, const glm::vec3& p,
                       glm::vec2* pixel, float* depth);

// The joint whose marker or bone (drawn from a joint to each child, belonging to the joint it
// starts at) passes nearest to `pixel`, within `max_px`; markers win ties. `shown` (one flag per
// joint, null: all) leaves out the joints whose gizmos are hidden. Writes the depth of the point
// hit (normalised device depth, -1 near to 1 far) to `depth_out` when given. Returns -1 for none.
int pick_joint(const rig::Skeleton& skeleton, const glm::mat4* model, const glm::mat4& view_projection,
               const glm::vec2& viewport, const glm::vec2& pixel, float max_px, const uint8_t* shown = nullptr,
               float* depth_out = nullptr);

// Of the `count` posed positions projecting within `max_px` of `pixel`, the one nearest the
// camera (smallest depth); -1 when none does. Occlusion by other triangles is not tested.
int pick_vertex(const glm::vec3* positions, size_t count, const glm::mat4& view_projection, const glm::vec2& viewport,
                const glm::vec2& pixel, float max_px, float* depth_out = nullptr);

// The triangle (three entries of `indices` per triangle into `positions`) that covers `pixel` and
// lies nearest the camera there, as the rasteriser would draw it; writes the depth at the pixel
// (interpolated over the triangle) to `depth_out` and the triangle's corner nearest the pixel to
// `corner_out`. Triangles behind the camera or degenerate on screen are skipped. Returns the
// triangle's index, or -1 when none covers the pixel.
int pick_triangle(const glm::vec3* positions, const uint32_t* indices, size_t index_count,
                  const glm::mat4& view_projection, const glm::vec2& viewport, const glm::vec2& pixel, float* depth_out,
                  uint32_t* corner_out);

}  // namespace render
