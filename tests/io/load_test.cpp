// What the loader keeps of real files, checked against Assimp's own view of the same file, and
// the warnings it raises on constructed scenes.

#include <unistd.h>

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "io/constructed_scene.h"

#include "io/assimp_reference.h"
#include "io/export_names.h"
#include "io/load.h"
#include "io/scene_convert.h"
#include "io/test_models.h"
#include "rig/facing.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/weight_stats.h"

namespace {

class LoadReal : public reference::RealModelTest {};

TEST_P(LoadReal, KeepsEveryMeshClipAndWeightAssimpReports) {
  const reference::ModelPair& pair = pair_;
  const aiScene* scene = pair.scene;
  const rig::Rig& r = *pair.loaded.rig;
  EXPECT_EQ(rig::validate(r), "");

  ASSERT_EQ(r.meshes.size(), scene->mNumMeshes);
  std::set<std::string> node_names;
  std::vector<const aiNode*> stack{scene->mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    node_names.insert(n->mName.C_Str());
    for (unsigned i = 0; i < n->mNumChildren; ++i) stack.push_back(n->mChildren[i]);
  }
  std::set<std::string> bones_without_node;
  size_t over_four = 0, sum_off = 0;
  uint32_t max_influences = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* src = scene->mMeshes[m];
    EXPECT_EQ(r.meshes[m].vertex_count(), src->mNumVertices);
    if (src->mNumBones == 0) continue;
    std::vector<uint32_t> count(src->mNumVertices, 0);
    std::vector<float> sum(src->mNumVertices, 0.0f);
    for (unsigned b = 0; b < src->mNumBones; ++b) {
      const aiBone* bone = src->mBones[b];
      if (!node_names.count(bone->mName.C_Str())) bones_without_node.insert(bone->mName.C_Str());
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        ++count[bone->mWeights[w].mVertexId];
        sum[bone->mWeights[w].mVertexId] += bone->mWeights[w].mWeight;
      }
    }
    for (unsigned v = 0; v < src->mNumVertices; ++v) {
      max_influences = std::max(max_influences, count[v]);
      over_four += count[v] > 4 ? 1 : 0;
      sum_off += (count[v] > 0 && std::fabs(sum[v] - 1.0f) > 1e-3f) ? 1 : 0;
    }
  }
  rig::WeightStats stats;
  for (const rig::Mesh& m : r.meshes) rig::accumulate(m.authored, r.skeleton.joint_count(), &stats);
  EXPECT_EQ(stats.max_influences, max_influences);
  EXPECT_EQ(stats.over_four, over_four);
  EXPECT_EQ(stats.sum_off, sum_off);
  EXPECT_EQ(rig::count_code(r.warnings, "weights.over_four"), over_four > 0 ? 1 : 0);
  EXPECT_EQ(rig::count_code(r.warnings, "weights.sum"), sum_off > 0 ? 1 : 0);

  int synthetic = 0;
  for (uint8_t f : r.skeleton.flags) synthetic += (f & rig::kJointSynthetic) ? 1 : 0;
  EXPECT_EQ(synthetic, static_cast<int>(bones_without_node.size()));
  EXPECT_EQ(rig::count_code(r.warnings, "bones.no_node"), bones_without_node.empty() ? 0 : 1);

  ASSERT_EQ(r.clips.size(), scene->mNumAnimations);
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation* anim = scene->mAnimations[a];
    const rig::Clip& c = r.clips[a];
    EXPECT_EQ(c.name, anim->mName.C_Str());
    EXPECT_EQ(c.ticks_per_second_raw, anim->mTicksPerSecond);
    EXPECT_EQ(c.duration_ticks, anim->mDuration);
    const double tps = anim->mTicksPerSecond > 0.0 ? anim->mTicksPerSecond : 25.0;
    EXPECT_NEAR(c.duration_s, anim->mDuration / tps, 1e-5);
    EXPECT_EQ(c.channel_count(), static_cast<int>(anim->mNumChannels));
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, LoadReal, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

TEST(LoadReal, TraitsTheFactsSheetPointsOut) {
  const std::string a = RIGSCOPE_ASSIMP_MODELS;
  if (!test_models::available(a + "/X/anim_test.x")) GTEST_SKIP() << "assimp-testmodels is not installed";
  const io::LoadResult anim_test = io::load_rig(a + "/X/anim_test.x");
  ASSERT_TRUE(anim_test.ok()) << anim_test.error;
  EXPECT_EQ(rig::count_code(anim_test.rig->warnings, "bones.no_node"), 1);
  const io::LoadResult wuson = io::load_rig(a + "/X/Testwuson.X");
  ASSERT_TRUE(wuson.ok());
  EXPECT_EQ(rig::count_code(wuson.rig->warnings, "clip.zero_duration"), 1);
  EXPECT_EQ(wuson.rig->clips[2].duration_s, 0.0f);
  EXPECT_EQ(wuson.rig->clips[0].ticks_per_second, 4800.0);
}

// Which of the real meshes are closed (their back faces culled when drawn, rig/facing.h):
// CesiumMan's body and huesitos' cylinder are closed counter-clockwise, animation_with_skeleton's
// cube is closed but wound clockwise; the Wuson and BCN_Epileptic meshes are open.
TEST(LoadReal, ClosedMeshesAndTheirWindingAreFound) {
  const std::string a = std::string(RIGSCOPE_ASSIMP_MODELS) + "/";
  const std::vector<std::pair<std::string, rig::Facing>> facts = {
      {std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf", rig::Facing::kCounterClockwise},
      {a + "FBX/huesitos.fbx", rig::Facing::kCounterClockwise},
      {a + "MD5/SimpleCube.md5mesh", rig::Facing::kCounterClockwise},
      {a + "FBX/animation_with_skeleton.fbx", rig::Facing::kClockwise},
      {a + "X/Testwuson.X", rig::Facing::kTwoSided},
      {a + "X/BCN_Epileptic.X", rig::Facing::kTwoSided}};
  for (const auto& [path, facing] : facts) {
    if (!test_models::available(path)) continue;
    const io::LoadResult r = io::load_rig(path);
    ASSERT_TRUE(r.ok()) << path << ": " << r.error;
    for (const rig::Mesh& m : r.rig->meshes) EXPECT_EQ(rig::mesh_facing(m), facing) << path << " " << m.name;
  }
}

TEST(Load, FailsWithAReasonOnMissingAndUnreadableFiles) {
  io::LoadResult r = io::load_rig("/nonexistent/model.dae");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "no such file");
  r = io::load_rig("/tmp");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("folder"), std::string::npos);
  const std::string bad = testing::TempDir() + "/rigscope_not_a_model_" + std::to_string(getpid()) + ".gltf";
  FILE* f = std::fopen(bad.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("{ this is not a glTF file", f);
  std::fclose(f);
  r = io::load_rig(bad);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.error.empty());
}

TEST_F(ConstructedScene, ConvertsAndWarns) {
  const io::LoadResult r = io::convert_scene(*scene, "constructed");
  ASSERT_TRUE(r.ok()) << r.error;
  const rig::Rig& rig = *r.rig;
  EXPECT_EQ(rig::validate(rig), "");
  ASSERT_EQ(rig.skeleton.joint_count(), 4);  // root, arm, hand, ghost
  EXPECT_EQ(rig.skeleton.names[3], "ghost");
  EXPECT_TRUE(rig.skeleton.flags[3] & rig::kJointSynthetic);
  EXPECT_EQ(rig::count_code(rig.warnings, "bones.no_node"), 1);
  EXPECT_EQ(rig::count_code(rig.warnings, "clip.ticks_per_second"), 1);
  EXPECT_EQ(rig::count_code(rig.warnings, "clip.unsorted_keys"), 1);
  EXPECT_EQ(rig::count_code(rig.warnings, "clip.unbound_channel"), 1);
  EXPECT_EQ(rig::count_code(rig.warnings, "weights.sum"), 1);  // the hand vertex sums to 0.5
  const rig::Clip& c = rig.clips[0];
  EXPECT_EQ(c.ticks_per_second, 25.0);
  EXPECT_NEAR(c.duration_s, 2.0f, 1e-6f);
  const rig::Track& t = c.joints[2].translation;
  ASSERT_EQ(t.count, 2u);
  EXPECT_EQ(c.times_s(t)[0], 0.0f);  // sorted
  EXPECT_NEAR(c.times_s(t)[1], 2.0f, 1e-6f);
  EXPECT_EQ(c.translation_values[t.value_index(0)].x, 1.0f);
}

// An export that had to make "hand" unique as "arm_1" (io::export_names) and kept its own name as
// node metadata (assbin) reads back with that name, still bound and animated by "arm_1".
TEST_F(ConstructedScene, AJointTakesBackTheNameItsExportMadeUnique) {
  aiNode* hand = scene->mRootNode->mChildren[0]->mChildren[0];
  hand->mName = "arm_1";
  hand->mMetaData = aiMetadata::Alloc(1);
  hand->mMetaData->Set(0, io::kOriginalNameKey, aiString("arm"));
  scene->mMeshes[0]->mBones[1]->mName = "arm_1";
  scene->mAnimations[0]->mChannels[0]->mNodeName = "arm_1";
  const io::LoadResult r = io::convert_scene(*scene, "constructed");
  ASSERT_TRUE(r.ok()) << r.error;
  const rig::Rig& rig = *r.rig;
  ASSERT_EQ(rig.skeleton.joint_count(), 4);
  EXPECT_EQ(rig.skeleton.names[1], "arm");
  EXPECT_EQ(rig.skeleton.names[2], "arm");
  EXPECT_TRUE(rig.skeleton.is_bone(2));
  EXPECT_EQ(rig.meshes[0].authored.begin(1)->joint, 2u);
  EXPECT_EQ(rig.clips[0].joints[2].translation.count, 2u);
}

// The mesh hangs under a node moved 5 units up: positions must come out in model space and the
// rest pose (bound at rest) must skin them in place.
TEST_F(ConstructedScene, MeshNodeTransformIsKept) {
  aiNode* root = scene->mRootNode;
  aiNode* body = node("body", root, aiVector3D(0, 5, 0));
  root->addChildren(1, &body);
  delete[] root->mMeshes;
  root->mMeshes = nullptr;
  root->mNumMeshes = 0;
  body->mNumMeshes = 1;
  body->mMeshes = new unsigned[1]{0};
  // Offsets now map the body's space to each bone: inverse(bone global) * body global.
  aiMatrix4x4 up;
  aiMatrix4x4::Translation(aiVector3D(0, 5, 0), up);
  for (unsigned b = 0; b < 3; ++b) {
    aiBone* bone = scene->mMeshes[0]->mBones[b];
    bone->mOffsetMatrix = bone->mOffsetMatrix * up;
  }
  const io::LoadResult r = io::convert_scene(*scene, "constructed");
  ASSERT_TRUE(r.ok()) << r.error;
  const rig::Mesh& m = r.rig->meshes[0];
  EXPECT_NEAR(m.positions[0].y, 5.0f, 1e-6f);
  EXPECT_NEAR(m.positions[2].y, 6.0f, 1e-6f);
  EXPECT_EQ(rig::count_code(r.rig->warnings, "pose.rest_differs"), 0);
  rig::Pose pose;
  pose.reset(r.rig->skeleton, nullptr);
  std::vector<glm::vec3> skinned(3);
  rig::skin_linear_blend(pose.skinning().data(), r.rig->skeleton.joint_count(), m.authored, m.positions.data(), nullptr,
                         3, skinned.data(), nullptr);
  for (int v = 0; v < 3; ++v) EXPECT_LE(glm::length(skinned[v] - m.positions[v]), 1e-5f) << v;
}

TEST_F(ConstructedScene, RejectsASceneWithoutNodes) {
  aiScene empty;
  const io::LoadResult r = io::convert_scene(empty, "empty");
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.error.empty());
}

TEST_F(ConstructedScene, DropsOutOfRangeWeightsAndFacesWithAWarning) {
  scene->mMeshes[0]->mBones[0]->mWeights[0].mVertexId = 99;
  scene->mMeshes[0]->mFaces[0].mIndices[2] = 7;
  const io::LoadResult r = io::convert_scene(*scene, "constructed");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(rig::count_code(r.rig->warnings, "weights.bad_vertex"), 1);
  EXPECT_EQ(rig::count_code(r.rig->warnings, "mesh.bad_index"), 1);
  EXPECT_EQ(r.rig->meshes[0].triangle_count(), 0u);
}

}  // namespace
