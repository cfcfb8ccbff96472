// Every computed scheme on every real skinned model: each vertex's weights are finite, in (0, 1],
// on candidate joints and sum to 1, and no solving scheme fell back for a whole mesh.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "io/load.h"
#include "io/test_models.h"
#include "rig/schemes.h"

namespace {

class SchemesOnModels : public ::testing::TestWithParam<test_models::Model> {};

TEST_P(SchemesOnModels, EveryComputedSchemeGivesWeightsSummingToOne) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is absent";
  const io::LoadResult loaded = io::load_rig(model.path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  rig::SchemeScratch scratch;
  for (const rig::SchemeInfo& row : rig::schemes()) {
    if (row.work == rig::SchemeWork::kFile) continue;
    for (const rig::Mesh& m : r.meshes) {
      rig::VertexWeights w;
      ASSERT_TRUE(rig::compute_weights(row.id, m, candidates, &scratch, &w));
      ASSERT_EQ(w.vertex_count(), m.vertex_count()) << row.name;
      EXPECT_EQ(scratch.notes.find("every vertex"), std::string::npos)
          << row.name << " on " << m.name << ": " << scratch.notes;
      for (size_t v = 0; v < w.vertex_count(); ++v) {
        float sum = 0.0f;
        for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
          ASSERT_TRUE(std::isfinite(i->weight) && i->weight > 0.0f && i->weight <= 1.0f)
              << row.name << " vertex " << v << " weight " << i->weight;
          ASSERT_TRUE(std::binary_search(candidates.joints.begin(), candidates.joints.end(), i->joint)) << row.name;
          sum += i->weight;
        }
        ASSERT_NEAR(sum, 1.0f, 1e-5f) << row.name << " vertex " << v << " of " << m.name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Real, SchemesOnModels, ::testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

}  // namespace
