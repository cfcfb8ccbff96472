#include "rig/schemes.h"
#include "rig/scheme_nearest.h"
#include "rig/scheme_two_bone.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rig/clip_fixture.h"
#include "rig/demo_rig.h"

namespace {

rig::CandidateSet set_of(const std::vector<glm::vec3>& positions) {
  rig::CandidateSet c;
  for (size_t i = 0; i < positions.size(); ++i) c.joints.push_back(static_cast<uint32_t>(i));
  c.positions = positions;
  return c;
}

// A row function over bare positions (no mesh), as a lone picked vertex is computed.
rig::VertexWeights run_scheme(rig::SchemeFunction f, const std::vector<glm::vec3>& positions,
                              const rig::CandidateSet& c) {
  rig::SchemeInput in;
  in.positions = positions.data();
  in.count = positions.size();
  in.candidates = &c;
  rig::SchemeScratch scratch;
  rig::VertexWeights w;
  f(in, &scratch, &w);
  return w;
}
rig::VertexWeights nearest_of(const std::vector<glm::vec3>& p, const rig::CandidateSet& c) {
  return run_scheme(rig::nearest_scheme, p, c);
}
rig::VertexWeights two_bone_of(const std::vector<glm::vec3>& p, const rig::CandidateSet& c) {
  return run_scheme(rig::two_bone_scheme, p, c);
}

// Every vertex: influences finite, in [0,1], summing to 1, joints among the candidates.
void expect_well_formed(const rig::VertexWeights& w, const rig::CandidateSet& c, size_t vertices) {
  ASSERT_EQ(w.vertex_count(), vertices);
  ASSERT_EQ(rig::validate(w, vertices, 1 << 20), "");
  for (size_t v = 0; v < vertices; ++v) {
    ASSERT_GE(w.count(v), 1u) << "vertex " << v;
    float sum = 0.0f;
    for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
      ASSERT_TRUE(std::isfinite(i->weight));
      ASSERT_GE(i->weight, 0.0f);
      ASSERT_LE(i->weight, 1.0f);
      ASSERT_NE(std::find(c.joints.begin(), c.joints.end(), i->joint), c.joints.end());
      sum += i->weight;
    }
    ASSERT_NEAR(sum, 1.0f, 1e-6f) << "vertex " << v;
  }
}

TEST(Scheme, NamesRoundTrip) {
  for (rig::Scheme s : {rig::Scheme::kAuthored, rig::Scheme::kNearest, rig::Scheme::kTwoBone}) {
    rig::Scheme back = rig::Scheme::kAuthored;
    ASSERT_TRUE(rig::parse_scheme(rig::to_string(s), &back));
    EXPECT_EQ(back, s);
  }
  rig::Scheme untouched = rig::Scheme::kNearest;
  EXPECT_FALSE(rig::parse_scheme("linear", &untouched));
  EXPECT_EQ(untouched, rig::Scheme::kNearest);
}

TEST(Nearest, PicksTheClosestJointAndBreaksTiesByIndex) {
  const rig::CandidateSet c = set_of({glm::vec3(0), glm::vec3(2, 0, 0), glm::vec3(4, 0, 0)});
  const std::vector<glm::vec3> v = {glm::vec3(0.9f, 0, 0), glm::vec3(1.1f, 0, 0), glm::vec3(1, 0, 0),
                                    glm::vec3(9, 0, 0)};
  const rig::VertexWeights w = nearest_of(v, c);
  expect_well_formed(w, c, v.size());
  EXPECT_EQ(w.begin(0)->joint, 0u);
  EXPECT_EQ(w.begin(1)->joint, 1u);
  EXPECT_EQ(w.begin(2)->joint, 0u);  // equidistant: the lower index
  EXPECT_EQ(w.begin(3)->joint, 2u);
}

TEST(TwoBone, WeightsAreInverseDistanceShares) {
  const rig::CandidateSet c = set_of({glm::vec3(0), glm::vec3(4, 0, 0), glm::vec3(0, 50, 0)});
  const std::vector<glm::vec3> v = {glm::vec3(1, 0, 0)};  // d1 = 1 (joint 0), d2 = 3 (joint 1)
  const rig::VertexWeights w = two_bone_of(v, c);
  expect_well_formed(w, c, 1);
  ASSERT_EQ(w.count(0), 2u);
  EXPECT_EQ(w.begin(0)[0].joint, 0u);
  EXPECT_NEAR(w.begin(0)[0].weight, 0.75f, 1e-6f);  // d2 / (d1 + d2)
  EXPECT_EQ(w.begin(0)[1].joint, 1u);
  EXPECT_NEAR(w.begin(0)[1].weight, 0.25f, 1e-6f);  // d1 / (d1 + d2)
}

TEST(TwoBone, VertexOnAJointGetsWeightOne) {
  const rig::CandidateSet c = set_of({glm::vec3(0), glm::vec3(1, 0, 0)});
  const rig::VertexWeights w = two_bone_of({glm::vec3(1, 0, 0)}, c);
  expect_well_formed(w, c, 1);
  ASSERT_EQ(w.count(0), 1u);
  EXPECT_EQ(w.begin(0)->joint, 1u);
  EXPECT_EQ(w.begin(0)->weight, 1.0f);
}

TEST(TwoBone, EquidistantJointsShareEqually) {
  const rig::CandidateSet c = set_of({glm::vec3(-1, 0, 0), glm::vec3(1, 0, 0)});
  const rig::VertexWeights w = two_bone_of({glm::vec3(0, 3, 0)}, c);
  expect_well_formed(w, c, 1);
  ASSERT_EQ(w.count(0), 2u);
  EXPECT_NEAR(w.begin(0)[0].weight, 0.5f, 1e-6f);
}

TEST(TwoBone, CoincidentJointsGiveFiniteWeights) {
  const rig::CandidateSet c = set_of({glm::vec3(1, 1, 1), glm::vec3(1, 1, 1), glm::vec3(5, 5, 5)});
  // On the coincident pair (d1 = d2 = 0) and away from it (d1 = d2 > 0).
  const rig::VertexWeights w = two_bone_of({glm::vec3(1, 1, 1), glm::vec3(1, 2, 1)}, c);
  expect_well_formed(w, c, 2);
  for (size_t v = 0; v < 2; ++v) {
    ASSERT_EQ(w.count(v), 2u);
    EXPECT_NEAR(w.begin(v)[0].weight, 0.5f, 1e-6f);
  }
}

TEST(Schemes, DegenerateCandidateSets) {
  const std::vector<glm::vec3> v = {glm::vec3(0), glm::vec3(1)};
  // No candidate: no influences, but well-formed offsets.
  const rig::VertexWeights none = two_bone_of(v, rig::CandidateSet{});
  EXPECT_EQ(rig::validate(none, 2, 0), "");
  EXPECT_EQ(none.influences.size(), 0u);
  EXPECT_EQ(nearest_of(v, rig::CandidateSet{}).influences.size(), 0u);
  // One candidate: weight 1 everywhere.
  const rig::CandidateSet one = set_of({glm::vec3(3)});
  expect_well_formed(two_bone_of(v, one), one, 2);
  // No vertices.
  EXPECT_EQ(nearest_of({}, one).vertex_count(), 0u);
  // A NaN vertex still gets one finite influence.
  const rig::CandidateSet two = set_of({glm::vec3(0), glm::vec3(1)});
  expect_well_formed(two_bone_of({glm::vec3(std::nanf(""))}, two), two, 1);
  expect_well_formed(nearest_of({glm::vec3(std::nanf(""))}, two), two, 1);
}

TEST(Candidates, BonesByDefaultAllJointsOnRequest) {
  rig::Skeleton s = fixture::chain(4);
  s.flags[0] = 0;  // a root that binds nothing
  EXPECT_EQ(rig::candidate_joints(s, rig::Candidates::kBones), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(rig::candidate_joints(s, rig::Candidates::kAllJoints), (std::vector<uint32_t>{0, 1, 2, 3}));
  for (uint8_t& f : s.flags) f = 0;  // no bones at all: every joint
  EXPECT_EQ(rig::candidate_joints(s, rig::Candidates::kBones).size(), 4u);
  const rig::CandidateSet c = rig::make_candidates(fixture::chain(3), rig::Candidates::kBones);
  ASSERT_EQ(c.positions.size(), 3u);
  EXPECT_NEAR(c.positions[2].x, 2.0f, 1e-6f);
}

TEST(Schemes, DemoArmDiffersBetweenNearestAndTwoBoneOnlyNearJoints) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  const rig::Mesh& m = arm.meshes[0];
  const rig::CandidateSet c = rig::make_candidates(arm.skeleton, rig::Candidates::kBones);
  const rig::VertexWeights nearest = rig::compute_weights(rig::Scheme::kNearest, m, c);
  const rig::VertexWeights two = rig::compute_weights(rig::Scheme::kTwoBone, m, c);
  expect_well_formed(nearest, c, m.vertex_count());
  expect_well_formed(two, c, m.vertex_count());
  // Nearest binds each vertex wholly; two-bone blends, so the dominant joint agrees while the
  // dominant weight drops below 1 between joints.
  size_t blended = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_EQ(rig::dominant_joint(nearest, v), rig::dominant_joint(two, v));
    if (two.begin(v)->weight < 0.99f) ++blended;
  }
  EXPECT_GT(blended, m.vertex_count() / 2);
  EXPECT_EQ(rig::compute_weights(rig::Scheme::kAuthored, m, c).influences.size(), m.authored.influences.size());
}

}  // namespace

// The scheme table, row by row: a new row is checked here without new test code.
namespace table {

// The demo rigs and a synthetic one, each with its bones as candidates.
std::vector<rig::Rig> table_rigs() {
  std::vector<rig::Rig> rigs;
  for (const char* name : {"arm", "mannequin", "tentacle"}) {
    rig::Rig r;
    EXPECT_TRUE(rig::make_demo_rig(name, &r)) << name;
    rigs.push_back(std::move(r));
  }
  return rigs;
}

TEST(SchemeTable, RowsAreInIdOrderWithUniqueNamesThatParseBack) {
  ASSERT_EQ(rig::schemes().size(), rig::kSchemeCount);
  for (size_t i = 0; i < rig::kSchemeCount; ++i) {
    const rig::SchemeInfo& row = rig::schemes()[i];
    EXPECT_EQ(static_cast<size_t>(row.id), i);
    EXPECT_EQ(&rig::scheme_info(row.id), &row);
    rig::Scheme parsed{};
    ASSERT_TRUE(rig::parse_scheme(row.name, &parsed)) << row.name;
    EXPECT_EQ(parsed, row.id);
    EXPECT_STREQ(rig::to_string(row.id), row.name);
    EXPECT_EQ(std::string(row.name).find(' '), std::string::npos) << row.name;
    EXPECT_GT(std::string(row.label).size(), 0u);
    EXPECT_GT(std::string(row.summary).size(), 0u);
    EXPECT_NE(row.compute, nullptr);
    for (size_t k = 0; k < i; ++k) EXPECT_STRNE(rig::schemes()[k].name, row.name);
  }
  rig::Scheme untouched = rig::Scheme::kNearest;
  EXPECT_FALSE(rig::parse_scheme("no-such-scheme", &untouched));
  EXPECT_EQ(untouched, rig::Scheme::kNearest);
}

// Every row gives each vertex weights in [0, 1] on candidate joints; the computed ones sum to 1,
// and the file's row gives the file's weights. The reused-storage path gives the same weights.
TEST(SchemeTable, EveryRowGivesValidWeightsOnTheDemoRigs) {
  for (const rig::Rig& r : table_rigs()) {
    const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
    rig::SchemeScratch scratch;
    for (const rig::SchemeInfo& row : rig::schemes()) {
      for (const rig::Mesh& m : r.meshes) {
        const rig::VertexWeights w = rig::compute_weights(row.id, m, candidates);
        ASSERT_EQ(w.vertex_count(), m.vertex_count()) << row.name << " on " << r.source;
        rig::VertexWeights reused;
        rig::compute_weights(row.id, m, candidates, &scratch, &reused);
        EXPECT_EQ(reused.offsets, w.offsets) << row.name;
        if (row.work == rig::SchemeWork::kFile) {
          EXPECT_EQ(w.offsets, m.authored.offsets) << row.name;
          continue;
        }
        for (size_t v = 0; v < w.vertex_count(); ++v) {
          float sum = 0.0f;
          for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
            EXPECT_TRUE(i->weight >= 0.0f && i->weight <= 1.0f) << row.name << " vertex " << v;
            EXPECT_TRUE(std::find(candidates.joints.begin(), candidates.joints.end(), i->joint) !=
                        candidates.joints.end())
                << row.name << " binds vertex " << v << " to joint " << i->joint;
            sum += i->weight;
          }
          ASSERT_NEAR(sum, 1.0f, 1e-5f) << row.name << " vertex " << v << " of " << r.source;
        }
      }
    }
  }
}

// A per-vertex row computes a lone vertex as it does inside its mesh; other kinds refuse to.
TEST(SchemeTable, PerVertexRowsComputeALoneVertexAsInTheMesh) {
  for (const rig::Rig& r : table_rigs()) {
    const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
    const rig::Mesh& m = r.meshes[0];
    rig::SchemeScratch scratch;
    for (const rig::SchemeInfo& row : rig::schemes()) {
      const rig::VertexWeights whole = rig::compute_weights(row.id, m, candidates);
      rig::VertexWeights one;
      for (size_t v = 0; v < m.vertex_count(); v += 7) {
        const bool computed = rig::compute_one_vertex(row.id, m.positions[v], candidates, &scratch, &one);
        EXPECT_EQ(computed, row.work == rig::SchemeWork::kPerVertex) << row.name;
        if (!computed) break;
        ASSERT_EQ(one.vertex_count(), 1u);
        ASSERT_EQ(one.end(0) - one.begin(0), whole.end(v) - whole.begin(v)) << row.name << " vertex " << v;
        for (long k = 0; k < one.end(0) - one.begin(0); ++k) {
          EXPECT_EQ(one.begin(0)[k].joint, whole.begin(v)[k].joint) << row.name;
          EXPECT_FLOAT_EQ(one.begin(0)[k].weight, whole.begin(v)[k].weight) << row.name;
        }
      }
    }
  }
}

}  // namespace table
