#pragma once
// The rows of the Skeleton panel's tree: which joints it lists and how deep it draws each, for the
// whole skeleton and for its "deforming only" filter. Computed when the rig or its weights change,
// never per frame; the panel only walks them.

#include <cstdint>
#include <vector>

#include "rig/skeleton.h"

namespace session {

// Joints in skeleton order (depth-first pre-order, parents first) with the depth each row is drawn
// at: depth 0 rows are roots, and a row's children are the rows after it one level deeper, up to
// the next row at its depth or above. `joints` and `depths` have the same length.
struct JointRows {
  std::vector<int> joints;
  std::vector<int> depths;
};

// Every joint of `skeleton` at its depth in the hierarchy (a root 0, its child 1, ...), into `out`
// (storage reused).
void all_joint_rows(const rig::Skeleton& skeleton, JointRows* out);

// Only the joints that weight a vertex (`weighted[j] > 0`, entries missing past weighted.size()
// taken as 0), into `out` (storage reused). Each is drawn under its nearest ancestor that weights a
// vertex too: every other joint is taken out and its children move up to its place, so the rows
// are still a tree in skeleton order, and a scene root or helper above the skeleton adds no level.
void deforming_joint_rows(const rig::Skeleton& skeleton, const std::vector<uint32_t>& weighted, JointRows* out);

}  // namespace session
