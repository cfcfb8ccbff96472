// The skinning-method table, row by row: a new row is checked here without new test code.

#include "rig/skinning_methods.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/skinning_palette.h"
#include "test_math.h"

namespace {

TEST(SkinningMethodTable, RowsAreInIdOrderWithUniqueNamesThatParseBack) {
  ASSERT_EQ(rig::skinning_methods().size(), rig::kSkinningMethodCount);
  std::set<std::string> names, shader_files;
  for (size_t i = 0; i < rig::kSkinningMethodCount; ++i) {
    const rig::SkinningMethodInfo& row = rig::skinning_methods()[i];
    EXPECT_EQ(static_cast<size_t>(row.id), i);
    EXPECT_EQ(&rig::skinning_method_info(row.id), &row);
    rig::SkinningMethod parsed{};
    ASSERT_TRUE(rig::parse_skinning_method(row.name, &parsed)) << row.name;
    EXPECT_EQ(parsed, row.id);
    EXPECT_STREQ(rig::to_string(row.id), row.name);
    EXPECT_GT(std::string(row.label).size(), 0u);
    EXPECT_GT(std::string(row.summary).size(), 0u);
    EXPECT_NE(row.skin, nullptr);
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_TRUE(shader_files.insert(row.shader_file).second) << row.shader_file;
  }
  rig::SkinningMethod untouched = rig::SkinningMethod::kLinearBlend;
  EXPECT_FALSE(rig::parse_skinning_method("no-such-method", &untouched));
}

// What any skinning method must do: the bind pose (identity skinning matrices) leaves every
// vertex where it is, and a vertex bound to one joint with weight 1 moves rigidly with it.
TEST(SkinningMethodTable, EveryRowKeepsTheBindPoseAndMovesSingleInfluencesRigidly) {
  for (const char* name : {"arm", "mannequin", "tentacle"}) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r));
    const rig::Mesh& m = r.meshes[0];
    rig::PackedWeights packed;
    rig::pack_weights(m.authored, &packed);
    rig::Pose pose;
    pose.reset(r.skeleton, &r.clips[0]);
    const size_t n = m.vertex_count();
    for (const rig::SkinningMethodInfo& row : rig::skinning_methods()) {
      std::vector<glm::vec3> p(n), normals(n);
      rig::SkinningPalette palette;
      pose.evaluate_bind(r.skeleton);
      palette.build(row.id, pose.skinning().data(), r.skeleton.joint_count());
      EXPECT_EQ(palette.method(), row.id);
      row.skin(palette, packed, m.positions.data(), m.normals.data(), n, p.data(), normals.data());
      for (size_t v = 0; v < n; ++v) {
        ASSERT_TRUE(testing_math::near_vec3(p[v], m.positions[v], 1e-4f)) << row.name << " " << name << " " << v;
        ASSERT_TRUE(testing_math::near_vec3(normals[v], m.normals[v], 1e-4f)) << row.name << " " << name << " " << v;
      }
      pose.evaluate(r.skeleton, r.clips[0], 0.4f * r.clips[0].duration_s, true);
      palette.build(row.id, pose.skinning().data(), r.skeleton.joint_count());
      row.skin(palette, packed, m.positions.data(), nullptr, n, p.data(), nullptr);
      int rigid = 0;
      for (size_t v = 0; v < n; ++v) {
        if (packed.weights[v].x != 1.0f) continue;
        const glm::vec3 expected = glm::vec3(pose.skinning()[packed.joints[v].x] * glm::vec4(m.positions[v], 1.0f));
        ASSERT_TRUE(testing_math::near_vec3(p[v], expected, 1e-4f)) << row.name << " " << name << " " << v;
        ++rigid;
      }
      EXPECT_GT(rigid, 0) << name;
    }
  }
}

}  // namespace
