#pragma once
// Whether straight paths between points cross a triangle mesh: the visibility test of the heat
// scheme (a vertex is attached only to the bones it can see). Embree's BVH behind a plain
// interface, so no other file of the core sees Embree.

#include <cstddef>
#include <cstdint>
#include <memory>

#include <glm/vec3.hpp>

namespace rig {

class RayOcclusion {
 public:
  RayOcclusion();
  ~RayOcclusion();
  RayOcclusion(const RayOcclusion&) = delete;
  RayOcclusion& operator=(const RayOcclusion&) = delete;

  // Builds the acceleration structure over `triangle_count` triangles (three indices each into
  // the `point_count` points, any units). Triangles with an index out of range, a non-finite or a
  // zero-area corner are left out. With `facing` 0 every triangle blocks a path; with +1 only a
  // triangle whose front (the side its corners turn counter-clockwise on, cross(b - a, c - a))
  // faces the path's start blocks it, so a path leaving the surface from inside is clear and one
  // entering another part of it is blocked; -1 the same for clockwise fronts. Returns false (and
  // every later query answers "clear") when Embree cannot be started or the build fails;
  // `error()` then says why. The points and indices are copied.
  bool build(const glm::vec3* points, size_t point_count, const uint32_t* indices, size_t triangle_count,
             int facing = 0);

  // True when the open segment from `from` to `to` crosses a blocking triangle, ignoring hits
  // within `margin` (the points' units) of either end, where the surfaces the ends lie on are.
  // Safe to call from several threads at once after build(); allocates nothing.
  bool blocked(const glm::vec3& from, const glm::vec3& to, float margin) const;

  const char* error() const { return error_; }

  // Embree's side (defined in the .cpp; public only so that its filter callback can name it).
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  const char* error_ = "";
};

}  // namespace rig
