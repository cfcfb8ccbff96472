// The segment schemes' search against its scalar reference (the same joints, bit for bit), the
// bone segments make_candidates builds, and the schemes on a tube with known answers.

#include "rig/nearest_segments.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "rig/scheme_segment.h"
#include "rig/schemes.h"
#include "rig/synthetic_rig.h"

namespace {

// A chain along +X: root at 0, mid at 1, tip at 2 (a leaf), each the child of the one before.
rig::Skeleton chain() {
  rig::Skeleton s;
  for (int j = 0; j < 3; ++j) {
    s.names.push_back("j" + std::to_string(j));
    s.parents.push_back(j - 1);
    s.rest_local.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(j > 0 ? 1.0f : 0.0f, 0, 0)));
    s.rest_trs.push_back(rig::Transform{});
    s.inverse_bind.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(-static_cast<float>(j), 0, 0)));
    s.flags.push_back(rig::kJointIsBone);
  }
  return s;
}

TEST(BoneSegments, JointsToTheirChildrenAndLeavesAlongTheirParentsBone) {
  const rig::CandidateSet c = rig::make_candidates(chain(), rig::Candidates::kBones);
  ASSERT_EQ(c.joints.size(), 3u);
  ASSERT_EQ(c.segment_first, (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(c.segment_start[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(c.segment_axis[0], glm::vec3(1, 0, 0));  // root to mid
  EXPECT_EQ(c.segment_start[2], glm::vec3(2, 0, 0));
  EXPECT_EQ(c.segment_axis[2], glm::vec3(1, 0, 0));  // the tip continues mid's bone, as long
  // A lone joint: a segment of length 0.
  rig::Skeleton lone;
  lone.names = {"a"};
  lone.parents = {-1};
  lone.rest_local = {glm::mat4(1.0f)};
  lone.rest_trs = {rig::Transform{}};
  lone.inverse_bind = {glm::mat4(1.0f)};
  lone.flags = {rig::kJointIsBone};
  const rig::CandidateSet one = rig::make_candidates(lone, rig::Candidates::kBones);
  ASSERT_EQ(one.segment_axis.size(), 1u);
  EXPECT_EQ(one.segment_axis[0], glm::vec3(0.0f));
}

// A tube of radius 0.2 around the chain: under segment every vertex along a bone has
// weight 1 on that bone's joint, also in the middle of the bone, where the nearest joint point
// is the next joint; two-segment gives weight 1 on the segment it lies on within the bone's
// span and shares only near the joints.
TEST(SegmentSchemes, ATubeBindsAlongEachBone) {
  const rig::CandidateSet c = rig::make_candidates(chain(), rig::Candidates::kBones);
  std::vector<glm::vec3> p;
  for (int k = 0; k <= 60; ++k)
    for (int a = 0; a < 8; ++a) {
      const float angle = 0.785398f * static_cast<float>(a), x = 0.05f * static_cast<float>(k);
      p.push_back({x, 0.2f * std::cos(angle), 0.2f * std::sin(angle)});
    }
  const rig::VertexWeights nearest = rig::reference_nearest_segment(p, c);
  rig::Mesh tube;
  tube.positions = p;
  tube.normals.assign(p.size(), glm::vec3(0, 0, 1));
  const rig::VertexWeights points = rig::compute_weights(rig::Scheme::kNearest, tube, c);
  for (size_t v = 0; v < p.size(); ++v) {
    const float x = p[v].x;
    ASSERT_EQ(nearest.count(v), 1u);
    const uint32_t expected = x < 1.0f - 1e-4f ? 0u : x < 2.0f - 1e-4f ? 1u : 2u;
    if (std::fabs(x - 1.0f) > 1e-3f && std::fabs(x - 2.0f) > 1e-3f) {
      EXPECT_EQ(nearest.begin(v)->joint, expected) << "x " << x;
    }
    EXPECT_EQ(nearest.begin(v)->weight, 1.0f);
  }
  // At x = 0.75 the joint point nearest is mid (1), the segment nearest is root's (0).
  const size_t at = 15 * 8;
  ASSERT_NEAR(p[at].x, 0.75f, 1e-6f);
  EXPECT_EQ(points.begin(at)->joint, 1u);
  EXPECT_EQ(nearest.begin(at)->joint, 0u);
  // Two-segment: every vertex's weights sum to 1, the bone it lies along gets the most.
  const rig::VertexWeights two = rig::reference_two_segment(p, c);
  for (size_t v = 0; v < p.size(); ++v) {
    float sum = 0.0f;
    for (const rig::Influence* i = two.begin(v); i != two.end(v); ++i) sum += i->weight;
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
  EXPECT_EQ(two.begin(at)->joint, 0u);
  EXPECT_GT(two.begin(at)->weight, 0.5f);
}

// The AVX2 search equals the scalar one bit for bit, on a synthetic rig's mesh (65 joints,
// branching, leaves) and on sizes that leave SIMD tails; the row functions equal their references.
TEST(SegmentSchemes, FastPathsEqualTheirReferences) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 20000;
  spec.joints = 65;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::CandidateSet c = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  const std::vector<glm::vec3>& p = r.meshes[0].positions;
  for (bool two : {false, true})
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{9}, p.size()}) {
      std::vector<rig::NearestPair> fast(n), ref(n);
      rig::nearest_segments_serial(p.data(), n, c, two, fast.data());
      rig::nearest_segments_reference(p.data(), n, c, two, ref.data());
      for (size_t v = 0; v < n; ++v) {
        ASSERT_EQ(fast[v].first, ref[v].first) << v;
        ASSERT_EQ(fast[v].d1, ref[v].d1) << v;
        if (two) {
          ASSERT_EQ(fast[v].second, ref[v].second) << v;
          ASSERT_EQ(fast[v].d2, ref[v].d2) << v;
        }
      }
    }
  const std::pair<rig::Scheme, rig::VertexWeights> cases[] = {
      {rig::Scheme::kSegment, rig::reference_nearest_segment(p, c)},
      {rig::Scheme::kTwoSegment, rig::reference_two_segment(p, c)}};
  for (const auto& [scheme, ref] : cases) {
    const rig::VertexWeights fast = rig::compute_weights(scheme, r.meshes[0], c);
    ASSERT_EQ(fast.offsets, ref.offsets) << rig::to_string(scheme);
    for (size_t i = 0; i < ref.influences.size(); ++i) {
      ASSERT_EQ(fast.influences[i].joint, ref.influences[i].joint) << i;
      ASSERT_NEAR(fast.influences[i].weight, ref.influences[i].weight, 1e-6f) << i;
    }
  }
}

// The fast paths skip, per block of vertices, the candidates whose segments' box lies beyond a
// bound: on points in shuffled order (blocks that span the model), points with exact ties between
// candidates (a grid against joints on the grid), and repeated and far-away points, they still
// pick what the plain loop picks, bit for bit.
TEST(SegmentSchemes, SkippingCandidatesPerBlockChangesNoResult) {
  // One candidate (no second nearest bounds anything), a count that leaves SIMD padding, and many.
  for (int joints : {1, 2, 17, 40}) {
    rig::CandidateSet c;
    for (int i = 0; i < joints; ++i) {
      c.joints.push_back(static_cast<uint32_t>(i));
      const glm::vec3 at(static_cast<float>(i % 5), static_cast<float>((i / 5) % 4), static_cast<float>(i / 20));
      c.positions.push_back(at);
      c.segment_first.push_back(static_cast<uint32_t>(c.segment_start.size()));
      c.segment_start.push_back(at);
      c.segment_axis.push_back(i % 3 == 0 ? glm::vec3(0.0f)
                                          : glm::vec3(i % 2 ? 1.0f : 0.0f, i % 2 ? 0.0f : 1.0f, 0.0f));
      if (i % 7 == 0) {  // a second segment
        c.segment_start.push_back(at);
        c.segment_axis.push_back(glm::vec3(0, 0, 1));
      }
    }
    c.segment_first.push_back(static_cast<uint32_t>(c.segment_start.size()));
    std::vector<glm::vec3> grid, shuffled;
    for (int x = -2; x <= 12; ++x)
      for (int y = -2; y <= 8; ++y)
        for (int z = -1; z <= 2; ++z) grid.push_back(0.5f * glm::vec3(x, y, z));
    grid.insert(grid.end(), 40, glm::vec3(1.0f, 1.0f, 0.0f));
    grid.push_back(glm::vec3(1e6f, -1e6f, 3.0f));
    // A NaN at the start of blocks of 32 and of 16 (where the block's box is taken from).
    grid[0] = grid[32] = grid[48] = glm::vec3(NAN, 0.0f, 0.0f);
    shuffled = grid;
    for (size_t k = 0; k < shuffled.size(); ++k) std::swap(shuffled[k], shuffled[(k * 7919) % shuffled.size()]);
    for (const std::vector<glm::vec3>* p : {&grid, &shuffled})
      for (bool two : {false, true}) {
        std::vector<rig::NearestPair> fast(p->size()), ref(p->size());
        rig::nearest_segments_serial(p->data(), p->size(), c, two, fast.data());
        rig::nearest_segments_reference(p->data(), p->size(), c, two, ref.data());
        for (size_t v = 0; v < p->size(); ++v) {
          ASSERT_EQ(fast[v].first, ref[v].first) << joints << " joints, vertex " << v;
          ASSERT_EQ(fast[v].d1, ref[v].d1) << v;
          if (two) {
            ASSERT_EQ(fast[v].second, ref[v].second) << joints << " joints, vertex " << v;
            ASSERT_EQ(fast[v].d2, ref[v].d2) << v;
          }
        }
      }
  }
}

}  // namespace
