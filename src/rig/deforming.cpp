#include "rig/deforming.h"

#include <algorithm>
#include <cmath>

namespace rig {

std::vector<uint8_t> deforming_joints(const Rig& rig) {
  const size_t n = static_cast<size_t>(rig.skeleton.joint_count());
  std::vector<uint8_t> out(n, 0);
  bool any = false;
  for (const Mesh& m : rig.meshes) {
    for (const Influence& i : m.authored.influences) {
      if (i.joint < n && i.weight > 0.0f && std::isfinite(i.weight)) {
        out[i.joint] = 1;
        any = true;
      }
    }
  }
  if (!any) std::fill(out.begin(), out.end(), uint8_t{1});
  return out;
}

}  // namespace rig
