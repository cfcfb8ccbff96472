#pragma once
// The first half of bone heat (Baran and Popovic 2007): for each surface point, the bone it is
// attached to, the nearest bone segment it can see, and how strongly (1 / distance squared).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "rig/candidates.h"
#include "rig/ray_occlusion.h"

namespace rig {

// A point's attachment: up to two candidates (indices into the CandidateSet) at the same nearest
// distance (`second` == -1 when one; two shares of 1/2 otherwise), at distance `distance` in the
// points' units. `first` == -1 when the point sees no bone (or is not finite).
struct BoneAttachment {
  int32_t first = -1, second = -1;
  float distance = 0.0f;
};

// Attaches each of the `count` points to its nearest candidate by distance to the candidates'
// bone segments (a candidate's distance is its nearest segment's), among those the straight path
// to the segment's nearest point does not cross the mesh in `occlusion` (hits within `margin` of
// either end ignored). At most `max_rays` candidates are tried per point, nearest first; a point
// whose tries are all blocked gets first == -1. With `see_through` true every candidate counts as
// visible (the fallback of a piece of surface no bone can see). Candidates within 0.1% of the
// nearest distance tie. Runs on every core; allocates per thread only.
//
// With `normals` (one unit outward normal per point, or null) a bone behind the surface counts as
// farther: the distance d becomes d * 2 / (1.001 + cos), cos the cosine between the normal and the
// direction from the bone to the point, so a bone straight under the surface keeps its distance
// and one the surface faces away from doubles it or more (the other leg, seen from an inner thigh).
void attach_to_bones(const glm::vec3* points, const glm::vec3* normals, size_t count, const CandidateSet& candidates,
                     const RayOcclusion& occlusion, float margin, int max_rays, bool see_through, BoneAttachment* out);

}  // namespace rig
