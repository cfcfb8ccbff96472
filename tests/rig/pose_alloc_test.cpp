// A frame allocates nothing: Pose::evaluate and CPU skinning run under a counting operator new.

#include <array>

#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "rig/demo_rig.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"

namespace {

TEST(PoseAllocation, EvaluatingAndSkinningFramesAllocatesNothing) {
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r));
    const rig::Clip& clip = r.clips[0];
    const rig::Mesh& mesh = r.meshes[0];
    rig::Pose pose;
    pose.reset(r.skeleton, &clip);
    std::vector<glm::vec3> positions(mesh.vertex_count()), normals(mesh.vertex_count());
    rig::PackedWeights packed;
    rig::pack_weights(mesh.authored, &packed);
    // One palette per method, grown once before counting (as the session's are at load).
    std::array<rig::SkinningPalette, rig::kSkinningMethodCount> palettes;
    for (const rig::SkinningMethodInfo& row : rig::skinning_methods())
      palettes[static_cast<size_t>(row.id)].build(row.id, pose.skinning().data(), r.skeleton.joint_count());
    alloc_counter::allocations = 0;
    alloc_counter::counting = true;
    for (int frame = 0; frame < 240; ++frame) {
      // Forward playback, a backwards scrub every 50 frames, and the bind and rest poses.
      const float t = frame % 50 == 49 ? 0.1f : static_cast<float>(frame) / 60.0f;
      pose.evaluate(r.skeleton, clip, t, true);
      rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), mesh.authored, mesh.positions.data(),
                             mesh.normals.data(), mesh.vertex_count(), positions.data(), normals.data());
      rig::skin_packed(pose.skinning().data(), nullptr, packed, mesh.positions.data(), mesh.normals.data(),
                       mesh.vertex_count(), positions.data(), normals.data());
      rig::pack_weights(mesh.authored, &packed);  // repacking reuses its storage
      for (const rig::SkinningMethodInfo& row : rig::skinning_methods()) {
        rig::SkinningPalette& palette = palettes[static_cast<size_t>(row.id)];
        palette.build(row.id, pose.skinning().data(), r.skeleton.joint_count());
        row.skin(palette, packed, mesh.positions.data(), mesh.normals.data(), mesh.vertex_count(), positions.data(),
                 normals.data());
      }
    }
    pose.evaluate_bind(r.skeleton);
    pose.evaluate_rest(r.skeleton);
    alloc_counter::counting = false;
    EXPECT_EQ(alloc_counter::allocations.load(), 0) << name;
  }
}

TEST(PoseAllocation, TheCounterSeesAllocations) {
  alloc_counter::allocations = 0;
  alloc_counter::counting = true;
  std::vector<int>* v = new std::vector<int>(10);
  alloc_counter::counting = false;
  delete v;
  EXPECT_GE(alloc_counter::allocations.load(), 2);
}

}  // namespace
