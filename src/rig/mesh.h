#pragma once
// A triangle mesh in its bind pose, with the weights its file gives.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/weights.h"

namespace rig {

// Bind-pose geometry in model space: the mesh node's global transform is already applied, so
// that skinning matrices (model x inverse bind) act on these positions directly.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;         // model units
  std::vector<glm::vec3> normals;           // unit length, one per position
  std::vector<uint32_t> indices;            // three per triangle, each < positions.size()
  glm::vec4 color{0.8f, 0.8f, 0.8f, 1.0f};  // the material's diffuse colour, linear RGBA
  bool has_color = false;
  // The material's base-colour texture: an index into Rig::textures, or -1 for none. A mesh with
  // a texture has one texture coordinate per position in `uvs` (the channel the material names,
  // OpenGL's convention: v = 0 at the bottom row of the image, 1 at the top); `uvs` is empty
  // for a mesh without one.
  int texture = -1;
  std::vector<glm::vec2> uvs;
  glm::mat4 node_to_model{1.0f};  // the global transform of the node that holds the mesh
  VertexWeights authored;         // every influence the file gives, uncut and unnormalised

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
};

// Returns an empty string when normals (and texture coordinates, when there are any) match
// positions, a texture index comes with texture coordinates, indices are whole triangles within
// range and the weights fit the vertex count and `joint_count`; otherwise the first problem.
// Whether the texture index names a texture of the rig is rig::validate(const Rig&)'s check.
std::string validate(const Mesh& mesh, int joint_count);

// Returns area-weighted vertex normals of the triangles (a vertex in no triangle gets +Z).
std::vector<glm::vec3> compute_normals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

}  // namespace rig
