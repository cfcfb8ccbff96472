#pragma once
// A joint's local transform split into translation, rotation and scale, the form in which
// animation keys are stored and interpolated.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rig {

// Translation (model units), unit rotation quaternion and per-axis scale. Composes as T * R * S,
// the order Assimp, glTF and Collada use.
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
};

// Returns the matrix T * R * S. The rotation is used as given; pass a unit quaternion.
glm::mat4 to_matrix(const Transform& t);

// Splits an affine matrix into T, R, S (shear is dropped, a negative determinant is folded into
// the X scale). Returns false, and leaves `out` as the identity transform, when the matrix is not
// finite or its upper 3x3 is singular.
bool decompose(const glm::mat4& m, Transform* out);

// True when every element of the matrix is finite.
bool is_finite(const glm::mat4& m);

}  // namespace rig
