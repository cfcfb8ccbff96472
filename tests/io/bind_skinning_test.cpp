// Bind-pose skinning with the file's own weights puts every vertex back where the file has it.

#include <cmath>

#include <gtest/gtest.h>

#include "io/assimp_reference.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/pose.h"
#include "rig/pose_reference.h"
#include "rig/skinning.h"

namespace {

class BindSkinning : public reference::RealModelTest {};

float distance(const glm::vec3& a, const aiVector3D& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

TEST_P(BindSkinning, AuthoredWeightsReproduceTheFilesVertices) {
  const reference::ModelPair& pair = pair_;
  const aiScene* scene = pair.scene;
  const rig::Rig& r = *pair.loaded.rig;
  const float tolerance = 1e-4f * pair.size;
  ASSERT_EQ(r.meshes.size(), scene->mNumMeshes);

  // The bind pose, rebuilt from its local transforms so that the whole chain is exercised.
  rig::Pose pose;
  pose.reset(r.skeleton, nullptr);
  pose.evaluate_bind(r.skeleton);
  const int n = r.skeleton.joint_count();
  std::vector<glm::mat4> model_m(static_cast<size_t>(n)), skinning(static_cast<size_t>(n));
  pose_reference::local_to_model(r.skeleton.parents.data(), n, pose.local().data(), model_m.data());
  pose_reference::skinning_matrices(n, model_m.data(), r.skeleton.inverse_bind.data(), skinning.data());

  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* src = scene->mMeshes[m];
    const rig::Mesh& mesh = r.meshes[m];
    ASSERT_EQ(mesh.vertex_count(), src->mNumVertices);
    const aiMatrix4x4 node = reference::mesh_node_global(*scene, m);
    std::vector<glm::vec3> skinned(mesh.vertex_count());
    rig::skin_linear_blend(skinning.data(), n, mesh.authored, mesh.positions.data(), nullptr, mesh.vertex_count(),
                           skinned.data(), nullptr);
    float worst_position = 0.0f, worst_skinned = 0.0f;
    for (unsigned v = 0; v < src->mNumVertices; ++v) {
      const aiVector3D expected = node * src->mVertices[v];
      worst_position = std::fmax(worst_position, distance(mesh.positions[v], expected));
      worst_skinned = std::fmax(worst_skinned, distance(skinned[v], expected));
    }
    EXPECT_LE(worst_position, tolerance) << "mesh " << m << ": bind positions are not the file's";
    EXPECT_LE(worst_skinned, tolerance) << "mesh " << m << ": bind-pose skinning moves vertices";
  }
}

// Where the file's node transforms are its bind pose (no "pose.rest_differs" warning), skinning
// the rest pose must reproduce the vertices too: this checks the offset matrices and the mesh
// node transform against the node tree, not against themselves. Where the loader warns that
// the rest pose differs, the rest pose must indeed move the mesh.
TEST_P(BindSkinning, RestPoseMovesVerticesExactlyWhenTheLoaderSaysItDiffers) {
  const reference::ModelPair& pair = pair_;
  const rig::Rig& r = *pair.loaded.rig;
  const bool warned = rig::count_code(r.warnings, "pose.rest_differs") > 0;
  const float tolerance = 1e-4f * pair.size;
  rig::Pose pose;
  pose.reset(r.skeleton, nullptr);
  float worst = 0.0f;
  for (const rig::Mesh& mesh : r.meshes) {
    std::vector<glm::vec3> skinned(mesh.vertex_count());
    rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), mesh.authored, mesh.positions.data(),
                           nullptr, mesh.vertex_count(), skinned.data(), nullptr);
    for (size_t v = 0; v < skinned.size(); ++v) worst = std::fmax(worst, glm::length(skinned[v] - mesh.positions[v]));
  }
  if (warned) {
    EXPECT_GT(worst, tolerance) << "the loader warns that the rest pose differs, but it skins like the bind pose";
  } else {
    EXPECT_LE(worst, tolerance) << "the rest pose moves the mesh, but the loader did not warn";
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, BindSkinning, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
