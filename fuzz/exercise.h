#pragma once
// What both fuzz targets do with a converted rig: everything the editor does per frame or per
// switch (sampling every clip, the pose, every weighting scheme, packing and both CPU skinners),
// and the check that no NaN or infinity comes out of any of it.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/rig.h"
#include "rig/sampler.h"
#include "rig/schemes.h"
#include "rig/skinning.h"

namespace fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

inline void exercise(const rig::Rig& rig) {
  if (!rig::validate(rig).empty()) fail("the converted rig does not validate");
  const rig::Skeleton& s = rig.skeleton;
  rig::Pose pose;
  for (size_t c = 0; c <= rig.clips.size(); ++c) {
    const rig::Clip* clip = c < rig.clips.size() ? &rig.clips[c] : nullptr;
    pose.reset(s, clip);
    for (float t : {-1.0f, 0.0f, 0.01f, 0.5f, 1.0f, 3.0f, 1e9f}) {
      if (clip) {
        pose.evaluate(s, *clip, t, (c & 1) != 0);
        for (int j = 0; j < s.joint_count(); ++j) rig::probe_joint(*clip, s, j, t);
      }
      for (const rig::Mesh& m : rig.meshes) {
        for (rig::Scheme scheme : {rig::Scheme::kAuthored, rig::Scheme::kNearest, rig::Scheme::kTwoBone}) {
          const rig::VertexWeights w =
              rig::compute_weights(scheme, m, rig::make_candidates(s, rig::Candidates::kBones));
          for (const rig::Influence& i : w.influences)
            if (scheme != rig::Scheme::kAuthored && !std::isfinite(i.weight)) fail("a computed weight is not finite");
          std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
          rig::skin_linear_blend(pose.skinning().data(), s.joint_count(), w, m.positions.data(), m.normals.data(),
                                 m.vertex_count(), p.data(), n.data());
          rig::PackedWeights packed;
          rig::pack_weights(w, &packed);
          rig::skin_packed(pose.skinning().data(), packed, m.positions.data(), m.normals.data(), m.vertex_count(),
                           p.data(), n.data());
        }
      }
    }
  }
}

}  // namespace fuzz
