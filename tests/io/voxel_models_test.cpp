// The voxel scheme on every real skinned test model: weights in [0, 1] summing to 1 with no NaN
// on every vertex, never a fallback for the whole mesh.

#include <cmath>

#include <gtest/gtest.h>

#include "io/load.h"
#include "io/test_models.h"
#include "rig/candidates.h"
#include "rig/schemes.h"

namespace {

class VoxelReal : public ::testing::TestWithParam<test_models::Model> {};

TEST_P(VoxelReal, WeightsSumToOneWithoutNaN) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is not installed";
  const io::LoadResult loaded = io::load_rig(model.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  const rig::CandidateSet c = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  for (const rig::Mesh& m : r.meshes) {
    ASSERT_TRUE(rig::compute_weights(rig::Scheme::kVoxel, m, c, &scratch, &w));
    ASSERT_EQ(w.vertex_count(), m.vertex_count()) << m.name;
    EXPECT_EQ(scratch.notes.find("every vertex"), std::string::npos) << m.name << ": " << scratch.notes;
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      float sum = 0.0f;
      for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
        ASSERT_TRUE(std::isfinite(i->weight) && i->weight > 0.0f && i->weight <= 1.0f) << m.name << " vertex " << v;
        ASSERT_LT(i->joint, static_cast<uint32_t>(r.skeleton.joint_count())) << m.name;
        sum += i->weight;
      }
      ASSERT_NEAR(sum, 1.0f, 1e-5f) << m.name << " vertex " << v;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, VoxelReal, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
