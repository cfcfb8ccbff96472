#pragma once
// One rig mesh on the GPU: bind-pose positions and normals, packed top-4 weights and a colour
// per vertex, texture coordinates when it has a texture, and triangle indices. Needs a current
// GL 3.3 context.

#include <vector>

#include <glm/glm.hpp>

#include "rig/mesh.h"
#include "rig/packed_weights.h"

namespace render {

class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh& operator=(GpuMesh&& other) noexcept;

  // Uploads the geometry of `mesh` (with its texture coordinates, attribute 5, when it has any;
  // otherwise that attribute reads (0, 0)) and sizes the weight and colour buffers (weights
  // zero, colours grey until set). Allocates GPU memory; call once per load.
  void create(const rig::Mesh& mesh);
  // Replaces the weights (one entry per vertex; fewer are ignored). No GPU allocation.
  void set_weights(const rig::PackedWeights& weights);
  // Replaces the colours (one RGBA8 per vertex). No GPU allocation.
  void set_colors(const std::vector<glm::u8vec4>& colors);
  // Replaces the positions and normals (one per vertex, model space) with posed ones skinned on
  // the CPU, for drawing without the shader's skinning. No GPU allocation.
  void set_posed(const glm::vec3* positions, const glm::vec3* normals);
  // Draws the triangles with whatever program is bound.
  void draw() const;
  // The mesh's texture (an index into the rig's textures), or -1 for none.
  int texture() const { return texture_; }

 private:
  void release();
  unsigned vao_ = 0, positions_ = 0, normals_ = 0, joints_ = 0, weights_ = 0, colors_ = 0, uvs_ = 0, indices_ = 0;
  size_t vertex_count_ = 0;
  int texture_ = -1;
  int index_count_ = 0;
};

}  // namespace render
