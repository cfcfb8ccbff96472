// Issue 5's degenerate data, each case made in the constructed scene and converted: the warning
// it must raise, and no NaN or infinity in the weights, poses and skinning matrices after it.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "io/constructed_scene.h"
#include "io/scene_convert.h"
#include "rig/pose.h"
#include "rig/schemes.h"
#include "rig/skinning.h"

namespace {

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Converts, poses every clip at several times and skins with every scheme: nothing non-finite.
rig::Rig convert_and_exercise(const aiScene& scene) {
  const io::LoadResult r = io::convert_scene(scene, "constructed");
  EXPECT_TRUE(r.ok()) << r.error;
  if (!r.ok()) return {};
  const rig::Rig& rig = *r.rig;
  rig::Pose pose;
  pose.reset(rig.skeleton, rig.clips.empty() ? nullptr : &rig.clips[0]);
  auto check_pose = [&](const char* what) {
    for (const glm::mat4& m : pose.skinning()) EXPECT_TRUE(finite(m)) << what;
    for (const rig::Mesh& mesh : rig.meshes) {
      for (rig::Scheme scheme : {rig::Scheme::kAuthored, rig::Scheme::kNearest, rig::Scheme::kTwoBone}) {
        const rig::VertexWeights w =
            rig::compute_weights(scheme, mesh, rig::make_candidates(rig.skeleton, rig::Candidates::kBones));
        for (const rig::Influence& i : w.influences) EXPECT_TRUE(std::isfinite(i.weight)) << what;
        std::vector<glm::vec3> p(mesh.vertex_count()), n(mesh.vertex_count());
        rig::skin_linear_blend(pose.skinning().data(), rig.skeleton.joint_count(), w, mesh.positions.data(),
                               mesh.normals.data(), mesh.vertex_count(), p.data(), n.data());
        for (size_t v = 0; v < p.size(); ++v) {
          EXPECT_TRUE(std::isfinite(p[v].x) && std::isfinite(p[v].y) && std::isfinite(p[v].z)) << what;
          EXPECT_TRUE(std::isfinite(n[v].x) && std::isfinite(n[v].y) && std::isfinite(n[v].z)) << what;
        }
      }
    }
  };
  check_pose("rest");
  for (const rig::Clip& c : rig.clips) {
    pose.reset(rig.skeleton, &c);
    for (float t : {-1.0f, 0.0f, 0.3f, 1.0f, 2.0f, 100.0f}) {
      pose.evaluate(rig.skeleton, c, t, false);
      check_pose(c.name.c_str());
    }
  }
  return rig;
}

int count(const rig::Rig& rig, const char* code) {
  return rig::count_code(rig.warnings, code);
}

std::string message(const rig::Rig& rig, const char* code) {
  for (const rig::Diagnostic& d : rig.warnings)
    if (d.code == code) return d.message;
  return {};
}

aiNodeAnim* channel(aiAnimation* anim, const char* node) {
  aiNodeAnim** grown = new aiNodeAnim*[anim->mNumChannels + 1];
  for (unsigned i = 0; i < anim->mNumChannels; ++i) grown[i] = anim->mChannels[i];
  aiNodeAnim* ch = new aiNodeAnim();
  ch->mNodeName = node;
  grown[anim->mNumChannels++] = ch;
  delete[] anim->mChannels;
  anim->mChannels = grown;
  return ch;
}

aiNode* add_child(aiNode* parent, const char* name, const aiVector3D& offset) {
  aiNode* n = ConstructedScene::node(name, parent, offset);
  parent->addChildren(1, &n);
  return n;
}

void add_bone(aiMesh* mesh, aiBone* bone) {
  aiBone** grown = new aiBone*[mesh->mNumBones + 1];
  for (unsigned i = 0; i < mesh->mNumBones; ++i) grown[i] = mesh->mBones[i];
  grown[mesh->mNumBones++] = bone;
  delete[] mesh->mBones;
  mesh->mBones = grown;
}

using Degenerate = ConstructedScene;

TEST_F(Degenerate, CoincidentJointsAndZeroLengthBones) {
  // Bone "twin" sits where bone "hand" is (2, 0, 0) without being its parent or child; bone
  // "tip" sits on "hand", its parent. Animated nodes that are not bones ("still") never count.
  add_child(scene->mRootNode, "twin", aiVector3D(2, 0, 0));
  add_child(scene->mRootNode->mChildren[0]->mChildren[0], "tip", aiVector3D(0, 0, 0));
  add_child(scene->mRootNode, "still", aiVector3D(2, 0, 0));
  channel(scene->mAnimations[0], "still");
  for (const char* name : {"twin", "tip"}) {
    aiBone* b = ConstructedScene::bone(name, 1, 0.25f);
    aiMatrix4x4::Translation(aiVector3D(-2, 0, 0), b->mOffsetMatrix);
    add_bone(scene->mMeshes[0], b);
  }
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "skeleton.coincident_joints"), 1);
  EXPECT_NE(message(rig, "skeleton.coincident_joints").find("'hand' and 'twin'"), std::string::npos)
      << message(rig, "skeleton.coincident_joints");
  EXPECT_EQ(count(rig, "skeleton.zero_length_bone"), 1);
  EXPECT_NE(message(rig, "skeleton.zero_length_bone").find("'tip'"), std::string::npos);
}

TEST_F(Degenerate, VerticesOnJoints) {
  // Vertices 0, 1 and 2 sit on the bind positions of arm, hand and ghost.
  rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(message(rig, "mesh.vertex_on_joint").rfind("3 vertices", 0), 0u) << message(rig, "mesh.vertex_on_joint");
  for (unsigned v = 0; v < 3; ++v) scene->mMeshes[0]->mVertices[v].z = 0.25f;
  rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "mesh.vertex_on_joint"), 0);
}

TEST_F(Degenerate, ZeroAndNaNScaleKeys) {
  aiNodeAnim* ch = scene->mAnimations[0]->mChannels[0];  // "hand"
  ch->mNumScalingKeys = 3;
  ch->mScalingKeys = new aiVectorKey[3]{aiVectorKey(0.0, aiVector3D(1, 1, 1)), aiVectorKey(10.0, aiVector3D(1, 0, 1)),
                                        aiVectorKey(20.0, aiVector3D(std::nanf(""), 1, 1))};
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "clip.zero_scale"), 1);
  EXPECT_EQ(count(rig, "clip.non_finite_key"), 1);  // the NaN key is dropped
}

TEST_F(Degenerate, NonInvertibleBindMatrix) {
  scene->mMeshes[0]->mBones[1]->mOffsetMatrix = aiMatrix4x4(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "bind.singular"), 1);
}

TEST_F(Degenerate, TicksPerSecondZeroAndZeroDuration) {
  scene->mAnimations[0]->mDuration = 0.0;
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "clip.ticks_per_second"), 1);
  EXPECT_EQ(count(rig, "clip.zero_duration"), 1);
}

TEST_F(Degenerate, SingleDuplicateAndNegativeKeyTimes) {
  aiNodeAnim* ch = scene->mAnimations[0]->mChannels[0];  // "hand"
  ch->mNumRotationKeys = 1;
  ch->mRotationKeys = new aiQuatKey[1]{aiQuatKey(5.0, aiQuaternion())};
  aiNodeAnim* arm = channel(scene->mAnimations[0], "arm");
  arm->mNumPositionKeys = 3;
  arm->mPositionKeys =
      new aiVectorKey[3]{aiVectorKey(-5.0, aiVector3D(1, 0, 0)), aiVectorKey(10.0, aiVector3D(1, 1, 0)),
                         aiVectorKey(10.0, aiVector3D(1, 2, 0))};
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "clip.single_key"), 1);
  EXPECT_NE(message(rig, "clip.single_key").find("'hand'"), std::string::npos);
  EXPECT_EQ(count(rig, "clip.duplicate_key_times"), 1);
  EXPECT_EQ(count(rig, "clip.negative_key_times"), 1);
  EXPECT_EQ(count(rig, "clip.unsorted_keys"), 1);  // the hand's translation keys, as before
}

TEST_F(Degenerate, ChannelsForNodesNotInTheSkeleton) {
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "clip.unbound_channel"), 1);  // "tail"
}

TEST_F(Degenerate, MoreThanFourInfluencesReportTheDroppedWeight) {
  // Vertex 0 gets six influences: 1 (arm) and five of 0.1 from new bones at the root.
  aiMesh* mesh = scene->mMeshes[0];
  const char* names[] = {"b1", "b2", "b3", "b4", "b5"};
  for (const char* name : names) {
    add_child(scene->mRootNode, name, aiVector3D(0, 3, 0));
    aiBone* b = ConstructedScene::bone(name, 0, 0.1f);
    aiMatrix4x4::Translation(aiVector3D(0, -3, 0), b->mOffsetMatrix);
    add_bone(mesh, b);
  }
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "weights.over_four"), 1);
  // Kept 1 + 0.1 * 3 of 1.5: 0.2 / 1.5 = 13.3 % dropped.
  EXPECT_NE(message(rig, "weights.over_four").find("dropping up to 13.3%"), std::string::npos)
      << message(rig, "weights.over_four");
}

TEST_F(Degenerate, WeightsSummingToZero) {
  scene->mMeshes[0]->mBones[0]->mWeights[0].mWeight = 0.0f;  // vertex 0's only weight
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_EQ(count(rig, "weights.unweighted"), 1);
}

TEST_F(Degenerate, MoreJointsThanEightBitIndicesAddress) {
  aiNode* parent = scene->mRootNode;
  for (int i = 0; i < 300; ++i) {
    const std::string name = "chain" + std::to_string(i);
    parent = add_child(parent, name.c_str(), aiVector3D(0, 0.01f, 0));
    channel(scene->mAnimations[0], name.c_str());
  }
  const rig::Rig rig = convert_and_exercise(*scene);
  EXPECT_GT(rig.skeleton.joint_count(), 300);
  EXPECT_EQ(count(rig, "skeleton.joint_limit"), 1);
}

}  // namespace
