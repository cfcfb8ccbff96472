#pragma once
// What both fuzz targets do with a converted rig: everything the editor does per frame or per
// switch (sampling every clip, the pose, every weighting scheme, packing, the general CPU skinner
// and every skinning method's palette and CPU path), and the checks that no NaN or infinity
// comes out of the computed weights and the poses.

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/rig.h"
#include "rig/sampler.h"
#include "rig/schemes.h"
#include "rig/skinning.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"

namespace fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

// Whatever the keys, a pose hands on finite model and skinning matrices (rig::Pose holds joints
// that overflow).
inline void check_finite(const rig::Pose& pose) {
  const int n = static_cast<int>(pose.skinning().size());
  if (!rig::all_finite(pose.model().data(), n) || !rig::all_finite(pose.skinning().data(), n))
    fail("a pose matrix is not finite");
}

inline void exercise(const rig::Rig& rig) {
  if (!rig::validate(rig).empty()) fail("the converted rig does not validate");
  const rig::Skeleton& s = rig.skeleton;
  // Every scheme's weights once per mesh, as a scheme switch computes them.
  std::vector<std::vector<rig::VertexWeights>> weights(rig.meshes.size());
  std::vector<std::vector<rig::PackedWeights>> packed(rig.meshes.size());
  const rig::CandidateSet candidates = rig::make_candidates(s, rig::Candidates::kBones);
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    for (const rig::SchemeInfo& scheme : rig::schemes()) {
      weights[m].push_back(rig::compute_weights(scheme.id, rig.meshes[m], candidates));
      for (const rig::Influence& i : weights[m].back().influences)
        if (scheme.work != rig::SchemeWork::kFile && !std::isfinite(i.weight)) fail("a computed weight is not finite");
      packed[m].emplace_back();
      rig::pack_weights(weights[m].back(), &packed[m].back());
    }
  }
  // Every clip sampled and probed at seven times (and the rest pose); the meshes skinned with
  // every scheme for the first clips only: a file may hold thousands of clips, and the editor
  // plays one at a time.
  rig::Pose pose;
  std::array<rig::SkinningPalette, rig::kSkinningMethodCount> palettes;
  pose.reset(s, nullptr);
  pose.evaluate_bind(s);
  check_finite(pose);
  for (size_t c = 0; c <= rig.clips.size(); ++c) {
    const rig::Clip* clip = c < rig.clips.size() ? &rig.clips[c] : nullptr;
    pose.reset(s, clip);
    check_finite(pose);
    for (float t : {-1.0f, 0.0f, 0.01f, 0.5f, 1.0f, 3.0f, 1e9f}) {
      if (clip) {
        if (!pose.evaluate(s, *clip, t, (c & 1) != 0)) fail("the pose refused the clip it was reset for");
        check_finite(pose);
        for (int j = 0; j < s.joint_count() && j < 64; ++j) rig::probe_joint(*clip, s, j, t);
      }
      if (c >= 3 && clip) continue;
      for (const rig::SkinningMethodInfo& method : rig::skinning_methods())
        palettes[static_cast<size_t>(method.id)].build(method.id, pose.skinning().data(), s.joint_count());
      for (size_t m = 0; m < rig.meshes.size(); ++m) {
        const rig::Mesh& mesh = rig.meshes[m];
        std::vector<glm::vec3> p(mesh.vertex_count()), n(mesh.vertex_count());
        for (size_t k = 0; k < weights[m].size(); ++k) {
          rig::skin_linear_blend(pose.skinning().data(), s.joint_count(), weights[m][k], mesh.positions.data(),
                                 mesh.normals.data(), mesh.vertex_count(), p.data(), n.data());
          for (const rig::SkinningMethodInfo& method : rig::skinning_methods())
            method.skin(palettes[static_cast<size_t>(method.id)], packed[m][k], mesh.positions.data(),
                        mesh.normals.data(), mesh.vertex_count(), p.data(), n.data());
        }
      }
    }
  }
}

}  // namespace fuzz
