#include "render/gpu_mesh.h"

#include <algorithm>
#include <utility>

#include <glad/gl.h>

namespace render {

namespace {

GLuint make_buffer(GLenum target, size_t bytes, const void* data, GLenum usage) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, usage);
  return b;
}

}  // namespace

GpuMesh::~GpuMesh() {
  release();
}

GpuMesh::GpuMesh(GpuMesh&& o) noexcept {
  *this = std::move(o);
}

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
  if (this != &o) {
    release();
    vao_ = std::exchange(o.vao_, 0);
    positions_ = std::exchange(o.positions_, 0);
    normals_ = std::exchange(o.normals_, 0);
    joints_ = std::exchange(o.joints_, 0);
    weights_ = std::exchange(o.weights_, 0);
    colors_ = std::exchange(o.colors_, 0);
    uvs_ = std::exchange(o.uvs_, 0);
    indices_ = std::exchange(o.indices_, 0);
    vertex_count_ = std::exchange(o.vertex_count_, 0);
    index_count_ = std::exchange(o.index_count_, 0);
    texture_ = std::exchange(o.texture_, -1);
  }
  return *this;
}

void GpuMesh::release() {
  if (!vao_) return;
  const GLuint buffers[] = {positions_, normals_, joints_, weights_, colors_, uvs_, indices_};
  glDeleteBuffers(7, buffers);  // a zero (no texture coordinates) is skipped
  glDeleteVertexArrays(1, &vao_);
  vao_ = 0;
}

void GpuMesh::create(const rig::Mesh& mesh) {
  release();
  vertex_count_ = mesh.vertex_count();
  index_count_ = static_cast<int>(mesh.indices.size());
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  const size_t n = vertex_count_;
  positions_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::vec3), mesh.positions.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  normals_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::vec3), mesh.normals.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  const std::vector<glm::uvec4> zero_joints(n, glm::uvec4(0));
  joints_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::uvec4), zero_joints.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 4, GL_UNSIGNED_INT, sizeof(glm::uvec4), nullptr);
  const std::vector<glm::vec4> zero_weights(n, glm::vec4(0.0f));
  weights_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::vec4), zero_weights.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  const std::vector<glm::u8vec4> grey(n, glm::u8vec4(200, 200, 200, 255));
  colors_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::u8vec4), grey.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(glm::u8vec4), nullptr);
  uvs_ = 0;
  texture_ = -1;
  if (mesh.uvs.size() == n && n > 0) {
    uvs_ = make_buffer(GL_ARRAY_BUFFER, n * sizeof(glm::vec2), mesh.uvs.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(5);
    glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    texture_ = mesh.texture;
  }
  indices_ =
      make_buffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
}

void GpuMesh::set_weights(const rig::PackedWeights& w) {
  if (!vao_) return;
  const size_t n = std::min(vertex_count_, w.joints.size());
  glBindBuffer(GL_ARRAY_BUFFER, joints_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(glm::uvec4)), w.joints.data());
  glBindBuffer(GL_ARRAY_BUFFER, weights_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(glm::vec4)), w.weights.data());
}

void GpuMesh::set_colors(const std::vector<glm::u8vec4>& colors) {
  if (!vao_) return;
  const size_t n = std::min(vertex_count_, colors.size());
  glBindBuffer(GL_ARRAY_BUFFER, colors_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(glm::u8vec4)), colors.data());
}

void GpuMesh::draw() const {
  if (!vao_ || index_count_ == 0) return;
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void GpuMesh::set_posed(const glm::vec3* positions, const glm::vec3* normals) {
  if (!vao_ || vertex_count_ == 0) return;
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(vertex_count_ * sizeof(glm::vec3));
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, positions);
  glBindBuffer(GL_ARRAY_BUFFER, normals_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, normals);
}

}  // namespace render
