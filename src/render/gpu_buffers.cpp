#include "render/gpu_buffers.h"

#include <algorithm>
#include <cstddef>

#include <glad/gl.h>

namespace render {

JointTexture::~JointTexture() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (buffer_) glDeleteBuffers(1, &buffer_);
}

void JointTexture::create(int joints) {
  capacity_ = std::max(joints, 1);
  if (!buffer_) glGenBuffers(1, &buffer_);
  if (!texture_) glGenTextures(1, &texture_);
  // Room for the largest palette, four texels per joint (rows_ the same size, so that it is also
  // the buffer's first contents); the matrix layout's identity rows at first.
  rows_.assign(static_cast<size_t>(capacity_) * 4, glm::vec4(0.0f));
  for (int j = 0; j < capacity_; ++j)
    for (int r = 0; r < 3; ++r) rows_[static_cast<size_t>(j) * 3 + r][r] = 1.0f;
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(rows_.size() * sizeof(glm::vec4)), rows_.data(),
               GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void JointTexture::upload(const glm::mat4* matrices, int count) {
  count = std::min(count, capacity_);
  if (!buffer_ || count <= 0) return;
  for (int j = 0; j < count; ++j) {
    const glm::mat4& m = matrices[j];
    glm::vec4* row = &rows_[static_cast<size_t>(j) * 3];
    for (int r = 0; r < 3; ++r) row[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(static_cast<size_t>(count) * 3 * sizeof(glm::vec4)),
                  rows_.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void JointTexture::upload(const rig::DualQuatJoint* joints, int count) {
  count = std::min(count, capacity_);
  if (!buffer_ || count <= 0) return;
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0,
                  static_cast<GLsizeiptr>(static_cast<size_t>(count) * sizeof(rig::DualQuatJoint)), joints);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void JointTexture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_BUFFER, texture_);
}

FlatBuffer::~FlatBuffer() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void FlatBuffer::upload(const std::vector<FlatVertex>& vertices) {
  if (!vao_) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(FlatVertex),
                          reinterpret_cast<const void*>(offsetof(FlatVertex, color)));
    glBindVertexArray(0);
  }
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (vertices.size() > capacity_) {
    capacity_ = std::max(vertices.size(), capacity_ * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(FlatVertex)), nullptr, GL_DYNAMIC_DRAW);
  }
  if (!vertices.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices.size() * sizeof(FlatVertex)), vertices.data());
  count_ = vertices.size();
}

void FlatBuffer::draw(unsigned mode) const {
  draw(mode, 0, count_);
}

void FlatBuffer::draw(unsigned mode, size_t first, size_t count) const {
  if (!vao_ || first >= count_) return;
  count = std::min(count, count_ - first);
  if (count == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(mode, static_cast<GLint>(first), static_cast<GLsizei>(count));
  glBindVertexArray(0);
}

}  // namespace render
