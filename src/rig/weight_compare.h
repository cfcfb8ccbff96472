#pragma once
// How far one set of weights is from another (a computed scheme from the file's authored
// weights, or the authored weights from their 4 largest): the weights themselves and the posed
// positions they give over the clips. Each distinct bind position of a mesh counts once
// (rig/weld.h): importers split a vertex per face corner, and the copies carry the same weights.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig/rig.h"
#include "rig/skinning_methods.h"
#include "rig/weights.h"

namespace rig {

// One joint's share of a difference: the L1 distance of its weight summed over the positions.
struct JointDifference {
  uint32_t joint = 0;
  double l1 = 0.0;
};

// The weights compared position by position. Each vertex's weights are made a distribution first
// (a joint listed twice summed, weights that are not positive and finite left out, the rest
// divided by their sum), so the L1 distance lies in [0, 2]: 0 identical, 2 disjoint; a vertex
// without usable weight is the zero vector (L1 1 from any distribution) and has no dominant joint.
struct WeightDifference {
  size_t positions = 0;                 // distinct bind positions compared, over every mesh
  double mean_l1 = 0.0;                 // mean L1 distance per position
  double dominant_agreement = 0.0;      // share (0..1) of positions whose largest weight is on the
                                        // same joint in both (ties to the lower index), or none in both
  double share_above_half = 0.0;        // share (0..1) of positions with an L1 distance above 0.5
  std::vector<JointDifference> joints;  // every joint with a nonzero sum, the largest first
};

// True when the file skins a mesh to a bone (some joint is one). A mesh without bones is bound
// rigidly to its node on load (warning mesh.rigid): those weights are rigscope's, not the artist's,
// and there is nothing to compare a scheme with.
bool has_authored_weights(const Rig& rig);

// Per mesh of `rig`, the first vertex of each distinct bind position, in vertex order (what the
// comparisons count). Allocates; O(vertices log vertices).
std::vector<std::vector<uint32_t>> distinct_positions(const Rig& rig);

// Compares `a` with `b`, one VertexWeights per mesh of `rig` (each sized to its mesh), over
// `positions` (distinct_positions(rig), computed once for several comparisons). Allocates;
// O(influences). An empty rig gives positions 0 and agreement 1.
WeightDifference compare_weights(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                 const std::vector<VertexWeights>& a, const std::vector<VertexWeights>& b);

// How a set of weights is skinned for compare_deformation: as the editor draws it, the 4 largest
// renormalised (rig::pack_weights and the skinning method's CPU path: for linear blend the
// product's fast kernel), or with every influence by linear blend (rig::skin_linear_blend).
enum class Skinner : uint8_t { kTopFour, kEveryInfluence };

// The posed positions compared, at every frame of every clip at 30 per second (from 0 to the
// clip's end, its last frame included; a clip of no duration is one frame), or in the rest pose
// for a rig without clips. Distances are in percent of the model's height: the longest side of
// its bind-pose bounding box (a standing character's height; 1 model unit when it has no extent).
struct DeformationDifference {
  size_t frames = 0;                // poses compared
  double height = 0.0;              // model units
  double mean_percent = 0.0;        // mean distance over positions and frames
  double max_percent = 0.0;         // largest distance at any position and frame
  size_t moved_over_1_percent = 0;  // positions farther apart than 1% of the height at some frame
};

// The number of poses compare_deformation measures `rig` in (1 without clips). No allocation.
size_t comparison_frames(const Rig& rig);

// Skins every mesh of `rig` with `a` (by `skin_a`) and with `b` (by `skin_b`) in each pose and
// measures the distances between the two at `positions` (distinct_positions(rig)); Skinner::kTopFour
// skins with `method` (rig/skinning_methods.h), Skinner::kEveryInfluence always by linear blend. Every joint of `a` and
// `b` must be below the skeleton's joint count. Allocates; O(frames x vertices x influences). A position that is not
// finite in either pose is left out of that frame. With `per_vertex`, also writes per mesh, for
// every vertex (not only one per position), its largest distance over the poses in percent of
// the height.
DeformationDifference compare_deformation(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                          const std::vector<VertexWeights>& a, Skinner skin_a,
                                          const std::vector<VertexWeights>& b, Skinner skin_b,
                                          std::vector<std::vector<float>>* per_vertex = nullptr,
                                          SkinningMethod method = SkinningMethod::kLinearBlend);

// compare_deformation of `a` against `b`, both Skinner::kTopFour, under every skinning method
// (index SkinningMethod): each pose is evaluated and each side packed once for all of them.
using DeformationByMethod = std::array<DeformationDifference, kSkinningMethodCount>;
DeformationByMethod compare_deformation_by_method(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                                  const std::vector<VertexWeights>& a,
                                                  const std::vector<VertexWeights>& b);

// The model's height as the comparisons measure it: the longest side of its meshes' bind-pose
// bounding box, in model units; 1 when it has no finite extent. O(vertices), no allocation.
double model_height(const Rig& rig);

// The "4 influences" preview: per mesh and vertex, how far (in percent of the height, the
// largest over every clip's frames) the file's weights skinned with every influence and with
// their 4 largest renormalised put it apart; 0 for a vertex with 4 influences or fewer.
std::vector<std::vector<float>> four_influence_motion(const Rig& rig);

}  // namespace rig
