#include "rig/weight_stats.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

TEST(WeightStats, CountsEveryKindOfProblem) {
  rig::WeightsBuilder b;
  for (uint32_t j = 0; j < 6; ++j) b.add(0, j, 1.0f / 6.0f);  // six influences, sums to 1
  b.add(1, 0, 0.5f);                                          // sums to 0.5
  b.add(2, 1, 1.5f);                                          // outside [0,1]
  b.add(3, 2, std::nanf(""));                                 // not finite, and no usable weight
  // vertex 4 has no influence
  const rig::VertexWeights w = b.build(5);
  rig::WeightStats s;
  rig::accumulate(w, 6, &s);
  EXPECT_EQ(s.vertices, 5u);
  EXPECT_EQ(s.max_influences, 6u);
  EXPECT_EQ(s.over_four, 1u);
  EXPECT_EQ(s.sum_off, 2u);
  EXPECT_EQ(s.out_of_range, 2u);
  EXPECT_EQ(s.unweighted, 2u);
  EXPECT_EQ(s.dominant[0], 2u);  // vertex 0 (tie -> first) and vertex 1
  EXPECT_EQ(s.dominant[1], 1u);
  rig::Diagnostics d;
  rig::report(s, "authored", &d);
  EXPECT_EQ(rig::count_code(d, "weights.over_four"), 1);
  EXPECT_EQ(rig::count_code(d, "weights.sum"), 1);
  EXPECT_EQ(rig::count_code(d, "weights.range"), 1);
  EXPECT_EQ(rig::count_code(d, "weights.unweighted"), 1);
  // Each sentence agrees with its count: one vertex over four, two off their sum.
  auto message = [&](const char* code) {
    for (const rig::Diagnostic& x : d)
      if (x.code == code) return x.message;
    return std::string();
  };
  EXPECT_EQ(message("weights.over_four").rfind("1 vertex has more than 4 authored influences (at most 6)", 0), 0u)
      << message("weights.over_four");
  EXPECT_NE(message("weights.over_four").find("of its weight"), std::string::npos) << message("weights.over_four");
  EXPECT_EQ(message("weights.sum").rfind("2 vertices have authored weights", 0), 0u) << message("weights.sum");
  EXPECT_EQ(message("weights.range").rfind("2 authored weights lie outside", 0), 0u) << message("weights.range");
  EXPECT_EQ(message("weights.unweighted").rfind("2 vertices have no authored weight: they stay", 0), 0u)
      << message("weights.unweighted");
}

TEST(WeightStats, CleanWeightsRaiseNoWarning) {
  rig::WeightsBuilder b;
  b.add(0, 0, 0.25f);
  b.add(0, 1, 0.75f);
  rig::WeightStats s;
  rig::accumulate(b.build(1), 2, &s);
  rig::Diagnostics d;
  rig::report(s, "authored", &d);
  EXPECT_TRUE(d.empty());
}

// Per joint, the vertices with a weight > 0 on it: once per vertex even when the joint is listed
// twice, not for zero, negative or NaN weights, and not for a joint past the counts (which are
// added to, so several meshes accumulate).
TEST(WeightStats, WeightedVertexCountsCountEachVertexOncePerJoint) {
  rig::WeightsBuilder b;
  b.add(0, 0, 0.5f);
  b.add(0, 0, 0.25f);  // joint 0 twice on vertex 0: one vertex
  b.add(0, 1, 0.25f);
  b.add(1, 1, 0.0f);           // zero: not weighted
  b.add(1, 2, -0.5f);          // negative: not weighted
  b.add(2, 2, std::nanf(""));  // NaN: not weighted
  b.add(2, 3, 1.0f);           // past the counts: skipped
  b.add(3, 1, 1.0f);
  const rig::VertexWeights w = b.build(5);  // vertex 4 has no influence
  std::vector<uint32_t> counts(3, 0);
  rig::count_weighted_vertices(w, &counts);
  EXPECT_EQ(counts, (std::vector<uint32_t>{1, 2, 0}));
  rig::count_weighted_vertices(w, &counts);
  EXPECT_EQ(counts, (std::vector<uint32_t>{2, 4, 0}));
  std::vector<uint32_t> none;
  rig::count_weighted_vertices(w, &none);  // no joints: nothing to count into
  EXPECT_TRUE(none.empty());
  std::vector<uint32_t> empty_mesh(2, 7);
  rig::count_weighted_vertices(rig::VertexWeights{}, &empty_mesh);
  EXPECT_EQ(empty_mesh, (std::vector<uint32_t>{7, 7}));
}

}  // namespace
