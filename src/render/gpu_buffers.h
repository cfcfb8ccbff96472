#pragma once
// Small GL resources of the renderer: the texture buffer of skinning matrices and a dynamic
// vertex buffer of overlay geometry. Need a current GL 3.3 context.

#include <vector>

#include <glm/glm.hpp>

#include "render/flat_geometry.h"
#include "rig/dual_quaternion.h"

namespace render {

// A pose's skinning palette (rig::SkinningPalette) as a GL_RGBA32F texture buffer: no fixed joint
// limit. Linear blend reads three texels per joint (the rows of the affine 3x4 part of each
// skinning matrix: skinning ignores the bottom row, as the CPU skinner does), dual quaternions
// four (rig::DualQuatJoint as it lies in memory).
class JointTexture {
 public:
  JointTexture() = default;
  ~JointTexture();
  JointTexture(const JointTexture&) = delete;
  JointTexture& operator=(const JointTexture&) = delete;
  // Sizes the buffer for `joints` joints (at least one) of any palette, identity matrices (in the
  // linear blend layout) at first.
  // Allocates; call per load.
  void create(int joints);
  // Uploads the rows of `count` matrices (at most the created size). No allocation.
  void upload(const glm::mat4* matrices, int count);
  // Uploads `count` dual quaternion joints (at most the created size). No allocation.
  void upload(const rig::DualQuatJoint* joints, int count);
  // Binds the texture to texture unit `unit`.
  void bind(int unit) const;

 private:
  unsigned buffer_ = 0, texture_ = 0;
  int capacity_ = 0;
  std::vector<glm::vec4> rows_;  // room for four per joint; matrices fill three per joint
};

// A growable vertex buffer of FlatVertex for lines and triangles; it only reallocates when a
// frame needs more vertices than any frame before.
class FlatBuffer {
 public:
  FlatBuffer() = default;
  ~FlatBuffer();
  FlatBuffer(const FlatBuffer&) = delete;
  FlatBuffer& operator=(const FlatBuffer&) = delete;
  // Uploads `vertices` (creating the GL objects on first use).
  void upload(const std::vector<FlatVertex>& vertices);
  // Draws the uploaded vertices as GL_LINES or GL_TRIANGLES with the bound program.
  void draw(unsigned mode) const;
  // Draws vertices [first, first + count) of the uploaded ones (clamped to them).
  void draw(unsigned mode, size_t first, size_t count) const;

 private:
  unsigned vao_ = 0, vbo_ = 0;
  size_t capacity_ = 0, count_ = 0;
};

}  // namespace render
