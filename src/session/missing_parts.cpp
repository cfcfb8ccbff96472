#include "session/missing_parts.h"

namespace session {

int missing_parts(const rig::Rig& r, const char* out[kMaxMissingParts]) {
  int n = 0;
  bool bones = false;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) bones = bones || r.skeleton.is_bone(j);
  if (r.meshes.empty()) out[n++] = "No mesh: only the skeleton is drawn.";
  if (r.skeleton.joint_count() == 0) {
    out[n++] = "No skeleton: nothing to weight or animate.";
  } else if (!bones && !r.meshes.empty()) {
    out[n++] =
        "No skin: no vertex is bound to a bone, each mesh follows its node; the computed schemes "
        "bind it to the joints.";
  }
  if (r.clips.empty()) out[n++] = "No animation: the rest pose is shown.";
  return n;
}

}  // namespace session
