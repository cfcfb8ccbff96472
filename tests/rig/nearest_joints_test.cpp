// The SIMD, multi-threaded scheme search against its plain scalar reference: the same joints,
// bit for bit, on real-sized inputs, tails that do not fill a SIMD group, ties and bad values.

#include "rig/nearest_joints.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rig/scheme_nearest.h"
#include "rig/scheme_two_bone.h"
#include "rig/schemes.h"
#include "rig/synthetic_rig.h"

namespace {

std::vector<glm::vec3> scattered(size_t n, uint32_t seed) {
  std::vector<glm::vec3> p(n);
  for (size_t i = 0; i < n; ++i) {
    seed = seed * 1664525u + 1013904223u;
    const float a = static_cast<float>(seed >> 8) / 16777216.0f;
    seed = seed * 1664525u + 1013904223u;
    const float b = static_cast<float>(seed >> 8) / 16777216.0f;
    seed = seed * 1664525u + 1013904223u;
    const float c = static_cast<float>(seed >> 8) / 16777216.0f;
    p[i] = glm::vec3(a, b, c) * 10.0f - 5.0f;
  }
  return p;
}

void expect_same_search(const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& c) {
  std::vector<rig::NearestPair> fast(p.size()), one(p.size()), ref(p.size());
  rig::nearest_two(p.data(), p.size(), c, fast.data());
  rig::nearest_one(p.data(), p.size(), c, one.data());
  rig::nearest_two_reference(p.data(), p.size(), c, ref.data());
  for (size_t v = 0; v < p.size(); ++v) {
    ASSERT_EQ(fast[v].first, ref[v].first) << "vertex " << v;
    ASSERT_EQ(fast[v].second, ref[v].second) << "vertex " << v;
    ASSERT_TRUE(fast[v].d1 == ref[v].d1 || (std::isnan(fast[v].d1) && std::isnan(ref[v].d1))) << v;
    ASSERT_TRUE(fast[v].d2 == ref[v].d2 || (std::isnan(fast[v].d2) && std::isnan(ref[v].d2))) << v;
    ASSERT_EQ(one[v].first, ref[v].first) << "vertex " << v;
  }
}

TEST(NearestJoints, FastSearchEqualsTheReferenceAtEverySize) {
  for (size_t candidates : {1u, 2u, 3u, 16u, 65u, 256u}) {
    const std::vector<glm::vec3> c = scattered(candidates, 11u + static_cast<uint32_t>(candidates));
    for (size_t n : {0u, 1u, 7u, 8u, 15u, 17u, 31u, 33u, 1000u, 50001u}) expect_same_search(scattered(n, 3u), c);
  }
}

TEST(NearestJoints, TiesAndCoincidentCandidatesGoToTheLowerIndex) {
  const std::vector<glm::vec3> c = {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 5, 0)};
  std::vector<glm::vec3> p(40, glm::vec3(0.0f));  // equidistant from 0, 1 and 2
  p[3] = glm::vec3(1, 0, 0);                      // on the coincident pair
  expect_same_search(p, c);
  std::vector<rig::NearestPair> out(p.size());
  rig::nearest_two(p.data(), p.size(), c, out.data());
  EXPECT_EQ(out[0].first, 0u);
  EXPECT_EQ(out[0].second, 1u);
  EXPECT_EQ(out[3].first, 0u);
  EXPECT_EQ(out[3].second, 2u);
}

TEST(NearestJoints, NonFiniteInputBehavesLikeTheReference) {
  std::vector<glm::vec3> p = scattered(37, 5u);
  p[2] = glm::vec3(std::nanf(""), 0, 0);
  p[20] = glm::vec3(INFINITY, 0, 0);
  p[33] = glm::vec3(0, -INFINITY, 1);
  std::vector<glm::vec3> c = scattered(9, 6u);
  expect_same_search(p, c);
  c[4] = glm::vec3(std::nanf(""));
  expect_same_search(p, c);
}

TEST(NearestJoints, SchemesEqualTheirReferencesOnASyntheticRig) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 20000;
  spec.joints = 65;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::CandidateSet c = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  const std::vector<glm::vec3>& p = r.meshes[0].positions;
  rig::SchemeScratch scratch;
  rig::VertexWeights reused;
  for (rig::Scheme scheme : {rig::Scheme::kNearest, rig::Scheme::kTwoBone}) {
    const rig::VertexWeights fast = rig::compute_weights(scheme, r.meshes[0], c);
    const rig::VertexWeights ref =
        scheme == rig::Scheme::kNearest ? rig::reference_nearest(p, c) : rig::reference_two_bone(p, c);
    rig::compute_weights(scheme, r.meshes[0], c, &scratch, &reused);  // into storage from the last scheme
    const rig::VertexWeights* both[] = {&fast, &reused};
    for (const rig::VertexWeights* w : both) {
      ASSERT_EQ(w->offsets, ref.offsets);
      for (size_t i = 0; i < ref.influences.size(); ++i) {
        ASSERT_EQ(w->influences[i].joint, ref.influences[i].joint) << i;
        ASSERT_NEAR(w->influences[i].weight, ref.influences[i].weight, 1e-6f) << i;
      }
    }
  }
}

}  // namespace
