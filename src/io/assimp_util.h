#pragma once
// Internal to src/io's implementation files: small conversions from Assimp's types. One of the
// three headers that include Assimp (with caching_io.h and memory_output_io.h); nothing outside
// src/io includes any of them.

#include <string>

#include <assimp/anim.h>
#include <assimp/matrix4x4.h>
#include <assimp/types.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace io::detail {

// Assimp matrices are row-major with translation in a4, b4, c4; glm is column-major.
inline glm::mat4 to_glm(const aiMatrix4x4& m) {
  return glm::mat4(m.a1, m.b1, m.c1, m.d1,   // column 0
                   m.a2, m.b2, m.c2, m.d2,   // column 1
                   m.a3, m.b3, m.c3, m.d3,   // column 2
                   m.a4, m.b4, m.c4, m.d4);  // column 3
}

inline glm::vec3 to_glm(const aiVector3D& v) {
  return glm::vec3(v.x, v.y, v.z);
}

// aiQuaternion stores w first; glm::quat's constructor takes (w, x, y, z) too.
inline glm::quat to_glm(const aiQuaternion& q) {
  return glm::quat(q.w, q.x, q.y, q.z);
}

inline std::string to_string(const aiString& s) {
  return std::string(s.data, s.length);
}

}  // namespace io::detail
