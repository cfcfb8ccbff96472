// rigscope's pose against the independent reference of assimp_reference.h on every real skinned
// model: joint frames agree within 1e-4 of the model size at several times of every clip.

#include <cmath>

#include <gtest/gtest.h>

#include "io/assimp_reference.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/pose.h"

namespace {

class ReferencePose : public ::testing::TestWithParam<test_models::Model> {};

// Largest distance between the images of the joint origin and of three points `size` away along
// the axes under the two transforms.
float frame_difference(const glm::mat4& ours, const aiMatrix4x4& ref, float size) {
  float worst = 0.0f;
  const aiVector3D probes[] = {aiVector3D(0, 0, 0), aiVector3D(size, 0, 0), aiVector3D(0, size, 0),
                               aiVector3D(0, 0, size)};
  for (const aiVector3D& p : probes) {
    const aiVector3D r = ref * p;
    const glm::vec4 o = ours * glm::vec4(p.x, p.y, p.z, 1.0f);
    worst = std::fmax(worst, std::sqrt((o.x - r.x) * (o.x - r.x) + (o.y - r.y) * (o.y - r.y) + (o.z - r.z) * (o.z - r.z)));
  }
  return worst;
}

TEST_P(ReferencePose, JointFramesMatchAssimpsNodeTreeThroughEveryClip) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is not installed";
  Assimp::Importer importer;
  const aiScene* scene = reference::import(&importer, model.path);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const io::LoadResult loaded = io::load_rig(model.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  const float size = reference::model_size(*scene);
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

INSTANTIATE_TEST_SUITE_P(RealModels, ReferencePose, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
