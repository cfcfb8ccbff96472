#pragma once
// The table of skinning methods: how a vertex follows its joints, one row each, on the CPU (the
// product's own posed positions: the vertex pick, later the deformation error and posed export)
// and on the GPU (the vertex shader's method file). The CLI's --skinning names and --help, the
// Weights panel, the renderer and the tests read this table, so a new method is its CPU file,
// its GLSL file and one row in skinning_methods.cpp plus one enumerator here (and, for a new
// kind of per-joint data, a JointPalette that SkinningPalette builds and the renderer uploads).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "rig/packed_weights.h"

namespace rig {

// A method's id: its row in skinning_methods(), in table order.
enum class SkinningMethod : uint8_t { kLinearBlend, kDualQuaternion };
inline constexpr size_t kSkinningMethodCount = 2;

// What a method reads per joint, made from the pose once per frame (rig::SkinningPalette): the
// skinning matrices (Pose::skinning(), model x inverse bind), which the GPU receives as the three
// rows of their affine part, or each one split into a stretch and a unit dual quaternion
// (rig::DualQuatJoint), four texels per joint (render::JointTexture).
enum class JointPalette : uint8_t { kSkinningMatrices, kDualQuaternions };

class SkinningPalette;

// Skins `count` bind-pose positions and normals (model space) with a palette built for this
// method and the packed top-4 weights (what the GPU draws), writing the posed ones to
// out_positions / out_normals; normals and out_normals may both be null. A vertex whose weights
// are all 0 keeps its bind position. Every joint of `weights` must be below the palette's joint
// count. Allocates nothing.
using CpuSkinFunction = void (*)(const SkinningPalette& palette, const PackedWeights& weights,
                                 const glm::vec3* positions, const glm::vec3* normals, size_t count,
                                 glm::vec3* out_positions, glm::vec3* out_normals);

// One row of the table.
struct SkinningMethodInfo {
  SkinningMethod id;
  const char* name;         // the CLI's --skinning value: lower case, no spaces
  const char* label;        // for people: the Weights panel
  const char* summary;      // one sentence for --help and the panel's tooltip
  JointPalette palette;     // what the pose hands the method per joint
  const char* shader_file;  // the GLSL file in shaders/ that defines the vertex shader's skin()
  CpuSkinFunction skin;     // the CPU path, on the fastest kernels this machine runs
};

// The table: kSkinningMethodCount rows, row i has id SkinningMethod(i).
const std::array<SkinningMethodInfo, kSkinningMethodCount>& skinning_methods();

// The row of `method` (any value of the enum).
const SkinningMethodInfo& skinning_method_info(SkinningMethod method);

// Returns the row's name ("lbs", ...).
const char* to_string(SkinningMethod method);

// Parses a row's name (exact, lower case); returns false and leaves `out` alone otherwise.
bool parse_skinning_method(const std::string& name, SkinningMethod* out);

}  // namespace rig
