// rigscope's pose against the independent reference of assimp_reference.h on every real skinned
// model: joint frames agree within 1e-4 of the model size at several times of every clip.

#include <cmath>

#include <gtest/gtest.h>

#include "io/assimp_reference.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/pose.h"

namespace {

class ReferencePose : public reference::RealModelTest {};

// Largest distance between the images of the joint origin and of three points that the reference
// transform puts `size` away from it along the joint's axes (a joint under a 100x scale would
// otherwise probe 100x further out and measure float rounding instead of disagreement).
float frame_difference(const glm::mat4& ours, const aiMatrix4x4& ref, float size) {
  float worst = 0.0f;
  const aiVector3D axes[] = {aiVector3D(ref.a1, ref.b1, ref.c1), aiVector3D(ref.a2, ref.b2, ref.c2),
                             aiVector3D(ref.a3, ref.b3, ref.c3)};
  aiVector3D probes[4] = {aiVector3D(0, 0, 0), aiVector3D(1, 0, 0), aiVector3D(0, 1, 0), aiVector3D(0, 0, 1)};
  for (int k = 0; k < 3; ++k) {
    const float len = axes[k].Length();
    probes[k + 1] *= len > 0.0f ? size / len : size;
  }
  for (const aiVector3D& p : probes) {
    const aiVector3D r = ref * p;
    const glm::vec4 o = ours * glm::vec4(p.x, p.y, p.z, 1.0f);
    worst =
        std::fmax(worst, std::sqrt((o.x - r.x) * (o.x - r.x) + (o.y - r.y) * (o.y - r.y) + (o.z - r.z) * (o.z - r.z)));
  }
  return worst;
}

TEST_P(ReferencePose, JointFramesMatchAssimpsNodeTreeThroughEveryClip) {
  const reference::ModelPair& pair = pair_;
  const aiScene* scene = pair.scene;
  const rig::Rig& r = *pair.loaded.rig;
  const float size = pair.size;
  const float tolerance = 1e-4f * size;
  ASSERT_EQ(r.clips.size(), scene->mNumAnimations);

  rig::Pose pose;
  int compared = 0;
  auto compare = [&](const std::map<std::string, aiMatrix4x4>& ref, const std::string& when) {
    for (int j = 0; j < r.skeleton.joint_count(); ++j) {
      if (r.skeleton.flags[j] & rig::kJointSynthetic) continue;  // no node to compare with
      auto it = ref.find(r.skeleton.names[j]);
      ASSERT_NE(it, ref.end()) << r.skeleton.names[j];
      EXPECT_LE(frame_difference(pose.model()[j], it->second, size), tolerance)
          << "joint '" << r.skeleton.names[j] << "' " << when;
      ++compared;
    }
  };

  pose.reset(r.skeleton, nullptr);
  compare(reference::globals_at(*scene, nullptr, 0.0), "at rest");
  for (size_t c = 0; c < r.clips.size(); ++c) {
    const rig::Clip& clip = r.clips[c];
    pose.reset(r.skeleton, &clip);
    for (double fraction : {0.0, 0.13, 0.37, 0.5, 0.77, 0.999, 1.0}) {
      const double t = fraction * clip.duration_s;
      pose.evaluate(r.skeleton, clip, static_cast<float>(t), false);
      compare(reference::globals_at(*scene, scene->mAnimations[c], t),
              "in clip " + std::to_string(c) + " at " + std::to_string(t) + " s");
    }
  }
  EXPECT_GT(compared, 0);
}

// FBX pivot helper nodes kept as joints: the pose must still match Assimp's tree with the same
// setting, and every joint the two imports share must sit at the same place.
TEST(ReferencePoseFbxPivots, KeptPivotsGiveTheSamePoseAsFoldedOnes) {
  const std::string a = RIGSCOPE_ASSIMP_MODELS;
  int files = 0;
  for (const std::string& path : {a + "/FBX/animation_with_skeleton.fbx", a + "/FBX/huesitos.fbx"}) {
    if (!test_models::available(path)) GTEST_SKIP() << path << " is not installed";
    io::LoadOptions keep;
    keep.preserve_fbx_pivots = true;
    const io::LoadResult kept = io::load_rig(path, keep);
    const io::LoadResult folded = io::load_rig(path);
    ASSERT_TRUE(kept.ok()) << path << " with its pivots kept: " << kept.error;
    ASSERT_TRUE(folded.ok()) << path << ": " << folded.error;
    ++files;
    Assimp::Importer importer;
    const aiScene* scene = reference::import(&importer, path, true);
    ASSERT_NE(scene, nullptr);
    const float size = reference::model_size(*scene);
    const rig::Rig& rk = *kept.rig;
    const rig::Rig& rf = *folded.rig;
    ASSERT_EQ(rk.clips.size(), rf.clips.size());
    rig::Pose pk, pf;
    for (size_t c = 0; c < rk.clips.size(); ++c) {
      pk.reset(rk.skeleton, &rk.clips[c]);
      pf.reset(rf.skeleton, &rf.clips[c]);
      for (double fraction : {0.0, 0.3, 0.71, 1.0}) {
        const float t = static_cast<float>(fraction * rk.clips[c].duration_s);
        pk.evaluate(rk.skeleton, rk.clips[c], t, false);
        pf.evaluate(rf.skeleton, rf.clips[c], t, false);
        const auto ref = reference::globals_at(*scene, scene->mAnimations[c], t);
        for (int j = 0; j < rk.skeleton.joint_count(); ++j) {
          EXPECT_LE(frame_difference(pk.model()[j], ref.at(rk.skeleton.names[j]), size), 1e-4f * size)
              << rk.skeleton.names[j] << " at " << t << " s";
          const int f = rig::find_joint(rf.skeleton, rk.skeleton.names[j]);
          if (f < 0) continue;
          const glm::vec3 moved = glm::vec3(pk.model()[j][3]) - glm::vec3(pf.model()[f][3]);
          EXPECT_LE(glm::length(moved), 1e-4f * size) << rk.skeleton.names[j] << " moved between imports";
        }
      }
    }
  }
  EXPECT_EQ(files, 2);
}

// Files whose pivots Assimp keeps when asked (static, mirrored and pivoted cubes): the meshes
// must land in the same model-space place whether the pivots are kept as joints or folded.
TEST(ReferencePoseFbxPivots, KeptPivotsPlaceMeshesWhereFoldedOnesDo) {
  const std::string a = RIGSCOPE_ASSIMP_MODELS;
  int pivots = 0;
  for (const std::string& path :
       {a + "/FBX/cubes_with_mirroring_and_pivot.fbx", a + "/FBX/close_to_identity_transforms.fbx"}) {
    if (!test_models::available(path)) GTEST_SKIP() << path << " is not installed";
    io::LoadOptions keep;
    keep.preserve_fbx_pivots = true;
    const io::LoadResult kept = io::load_rig(path, keep);
    const io::LoadResult folded = io::load_rig(path);
    ASSERT_TRUE(kept.ok()) << path << " with its pivots kept: " << kept.error;
    ASSERT_TRUE(folded.ok()) << path << ": " << folded.error;
    for (const std::string& name : kept.rig->skeleton.names)
      pivots += name.find("$AssimpFbx$") != std::string::npos ? 1 : 0;
    Assimp::Importer importer;
    const float size = reference::model_size(*reference::import(&importer, path));
    ASSERT_EQ(kept.rig->meshes.size(), folded.rig->meshes.size());
    for (size_t m = 0; m < kept.rig->meshes.size(); ++m) {
      const rig::Mesh& mk = kept.rig->meshes[m];
      const rig::Mesh& mf = folded.rig->meshes[m];
      ASSERT_EQ(mk.vertex_count(), mf.vertex_count());
      for (size_t v = 0; v < mk.vertex_count(); ++v)
        ASSERT_LE(glm::length(mk.positions[v] - mf.positions[v]), 1e-4f * size) << path << " mesh " << m;
    }
  }
  EXPECT_GT(pivots, 0) << "no pivot node was kept: the test exercised nothing";
}

INSTANTIATE_TEST_SUITE_P(RealModels, ReferencePose, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
