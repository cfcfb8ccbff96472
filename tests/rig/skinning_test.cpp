#include "rig/skinning.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "rig/demo_rig.h"
#include "rig/pose.h"
#include "rig/synthetic_rig.h"
#include "test_math.h"

namespace {

rig::VertexWeights weights_of(const std::vector<std::vector<rig::Influence>>& per_vertex) {
  rig::WeightsBuilder b;
  for (size_t v = 0; v < per_vertex.size(); ++v)
    for (const rig::Influence& i : per_vertex[v]) b.add(static_cast<uint32_t>(v), i.joint, i.weight);
  return b.build(per_vertex.size());
}

TEST(Skinning, BlendsMatricesByWeight) {
  const glm::mat4 m[2] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0))};
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}, {{1, 1.0f}}, {{0, 0.5f}, {1, 0.5f}}});
  const glm::vec3 p[3] = {glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)};
  const glm::vec3 n[3] = {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
  glm::vec3 op[3], on[3];
  rig::skin_linear_blend(m, 2, w, p, n, 3, op, on);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(1, 0, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(op[1], glm::vec3(1, 2, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(op[2], glm::vec3(1, 1, 0), 1e-6f));
  for (const glm::vec3& v : on) EXPECT_TRUE(testing_math::near_vec3(v, glm::vec3(0, 0, 1), 1e-6f));
}

TEST(Skinning, WeightsThatDoNotSumToOneAreNormalised) {
  const glm::mat4 m[1] = {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5))};
  const rig::VertexWeights w = weights_of({{{0, 0.3f}}});
  const glm::vec3 p[1] = {glm::vec3(1, 1, 1)};
  glm::vec3 op[1];
  rig::skin_linear_blend(m, 1, w, p, nullptr, 1, op, nullptr);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(1, 1, 6), 1e-5f));
}

TEST(Skinning, UnweightedAndZeroSumVerticesKeepTheirBindPosition) {
  const glm::mat4 m[1] = {glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5))};
  const rig::VertexWeights w = weights_of({{}, {{0, 0.0f}}, {{0, -1.0f}}});
  const glm::vec3 p[3] = {glm::vec3(1, 0, 0), glm::vec3(2, 0, 0), glm::vec3(3, 0, 0)};
  glm::vec3 op[3];
  rig::skin_linear_blend(m, 1, w, p, nullptr, 3, op, nullptr);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(testing_math::near_vec3(op[i], p[i], 0.0f));
}

TEST(Skinning, NormalsStayPerpendicularUnderNonUniformScale) {
  // A 45-degree surface scaled by 2 along X: its normal must tilt towards X less, not more.
  const glm::mat4 m[1] = {glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1))};
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}});
  const glm::vec3 p[1] = {glm::vec3(0)};
  const glm::vec3 n[1] = {glm::normalize(glm::vec3(1, 1, 0))};
  glm::vec3 op[1], on[1];
  rig::skin_linear_blend(m, 1, w, p, n, 1, op, on);
  const glm::vec3 tangent = glm::vec3(m[0] * glm::vec4(1, -1, 0, 0));  // lies in the surface
  EXPECT_NEAR(glm::dot(on[0], tangent), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(on[0]), 1.0f, 1e-6f);
}

TEST(Skinning, MirroredMatricesKeepNormalsFacingOut) {
  glm::mat4 mirror(1.0f);
  mirror[0][0] = -1.0f;
  const rig::VertexWeights w = weights_of({{{0, 1.0f}}});
  const glm::vec3 p[1] = {glm::vec3(1, 0, 0)};
  const glm::vec3 n[1] = {glm::vec3(1, 0, 0)};  // points away from the origin
  glm::vec3 op[1], on[1];
  rig::skin_linear_blend(&mirror, 1, w, p, n, 1, op, on);
  EXPECT_TRUE(testing_math::near_vec3(op[0], glm::vec3(-1, 0, 0), 1e-6f));
  EXPECT_TRUE(testing_math::near_vec3(on[0], glm::vec3(-1, 0, 0), 1e-6f));
}

TEST(SkinPacked, AgreesWithTheGeneralSkinnerForUpToFourInfluences) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 3001;  // not a multiple of anything: the last vertex takes the portable path
  spec.joints = 20;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::Mesh& m = r.meshes[0];
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.7f, true);
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  packed.weights[5] = glm::vec4(0.0f);  // an unweighted vertex keeps its bind position
  rig::VertexWeights general = m.authored;
  for (rig::Influence* i = general.influences.data() + general.offsets[5];
       i != general.influences.data() + general.offsets[6]; ++i)
    i->weight = 0.0f;
  const size_t n = m.vertex_count();
  // The posed matrices, and the same mirrored (negative determinants: normals must flip back).
  std::vector<glm::mat4> mirrored = pose.skinning();
  for (glm::mat4& s : mirrored) s = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)) * s;
  const std::vector<glm::mat4>* both[] = {&pose.skinning(), &mirrored};
  for (const std::vector<glm::mat4>* matrices : both) {
    std::vector<glm::vec3> p1(n), n1(n);
    rig::skin_linear_blend(matrices->data(), r.skeleton.joint_count(), general, m.positions.data(), m.normals.data(), n,
                           p1.data(), n1.data());
    for (rig::SkinKernel k :
         {rig::SkinKernel::kPortable, rig::SkinKernel::kSse, rig::SkinKernel::kAvx2, rig::SkinKernel::kAvx512}) {
      std::vector<glm::vec3> p2(n), n2(n);
      const rig::SkinKernel ran = rig::skin_packed_with(k, matrices->data(), nullptr, packed, m.positions.data(),
                                                        m.normals.data(), n, p2.data(), n2.data());
      const std::string what = "kernel " + std::to_string(static_cast<int>(ran));
      for (size_t v = 0; v < n; ++v) {
        ASSERT_TRUE(testing_math::near_vec3(p1[v], p2[v], 1e-5f)) << what << " vertex " << v;
        ASSERT_TRUE(testing_math::near_vec3(n1[v], n2[v], 1e-5f)) << what << " vertex " << v;
      }
      EXPECT_EQ(p2[5], m.positions[5]) << what;
      std::vector<glm::vec3> only(n);
      rig::skin_packed_with(k, matrices->data(), nullptr, packed, m.positions.data(), nullptr, n, only.data(), nullptr);
      EXPECT_EQ(only, p2) << what;
    }
  }
}

// Every kernel skin_packed can run against the general skinner, positions and normals, on the
// posed meshes of `r` at a few clip times. `general` holds each mesh's weights for the general
// skinner; the packed ones come from them through pack_weights.
void expect_kernels_agree(const rig::Rig& r, const std::vector<rig::VertexWeights>& general, float tolerance,
                          const std::string& what) {
  rig::Pose pose;
  pose.reset(r.skeleton, r.clips.empty() ? nullptr : &r.clips[0]);
  for (float t : {0.0f, 0.31f, 0.77f}) {
    if (r.clips.empty()) {
      pose.evaluate_rest(r.skeleton);
    } else {
      pose.evaluate(r.skeleton, r.clips[0], t * r.clips[0].duration_s, true);
    }
    for (size_t m = 0; m < r.meshes.size(); ++m) {
      const rig::Mesh& mesh = r.meshes[m];
      const size_t n = mesh.vertex_count();
      rig::PackedWeights packed;
      rig::pack_weights(general[m], &packed);
      std::vector<glm::vec3> p1(n), n1(n);
      rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), general[m], mesh.positions.data(),
                             mesh.normals.data(), n, p1.data(), n1.data());
      // The model's size sets the scale of float rounding in the positions.
      float size = 0.0f;
      for (const glm::vec3& p : p1) size = std::max(size, glm::length(p));
      for (rig::SkinKernel k :
           {rig::SkinKernel::kPortable, rig::SkinKernel::kSse, rig::SkinKernel::kAvx2, rig::SkinKernel::kAvx512}) {
        std::vector<glm::vec3> p2(n), n2(n);
        const rig::SkinKernel ran =
            rig::skin_packed_with(k, pose.skinning().data(), nullptr, packed, mesh.positions.data(),
                                  mesh.normals.data(), n, p2.data(), n2.data());
        const std::string where = what + " mesh " + std::to_string(m) + " t " + std::to_string(t) + " kernel " +
                                  std::to_string(static_cast<int>(ran));
        for (size_t v = 0; v < n; ++v) {
          ASSERT_TRUE(testing_math::near_vec3(p1[v], p2[v], tolerance * std::max(size, 1.0f)))
              << where << " vertex " << v;
          ASSERT_TRUE(testing_math::near_vec3(n1[v], n2[v], tolerance)) << where << " vertex " << v;
        }
      }
    }
  }
}

std::vector<rig::VertexWeights> authored_weights(const rig::Rig& r) {
  std::vector<rig::VertexWeights> w;
  for (const rig::Mesh& m : r.meshes) w.push_back(m.authored);
  return w;
}

TEST(SkinPacked, EveryKernelAgreesWithTheGeneralSkinnerOnTheDemoRigs) {
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r)) << name;
    expect_kernels_agree(r, authored_weights(r), 1e-5f, name);
  }
}

TEST(SkinPacked, EveryKernelAgreesWithTheGeneralSkinnerForOneToFourInfluences) {
  for (int influences = 1; influences <= 4; ++influences) {
    for (size_t vertices : {size_t{1}, size_t{2}, size_t{3}, size_t{37}, size_t{5000}}) {
      rig::SyntheticRigSpec spec;
      spec.vertices = vertices;
      spec.joints = 33;
      spec.influences = influences;
      spec.seed = static_cast<uint32_t>(vertices * 7 + static_cast<size_t>(influences));
      const rig::Rig r = rig::make_synthetic_rig(spec);
      expect_kernels_agree(r, authored_weights(r), 1e-5f,
                           std::to_string(influences) + " influences, " + std::to_string(vertices) + " vertices");
    }
  }
}

// A rig without joints has no skinning matrices (null) and every vertex unweighted: every kernel
// keeps the bind positions and normals and reads no matrix. The AVX-512 kernel indexed the null
// array before looking at the weights (UBSan in fuzz_scene).
TEST(SkinPacked, EveryKernelKeepsTheBindPoseOfARigWithoutJoints) {
  for (size_t vertices : {size_t{1}, size_t{16}, size_t{37}}) {
    rig::PackedWeights weights;
    weights.joints.assign(vertices, glm::uvec4(0));
    weights.weights.assign(vertices, glm::vec4(0.0f));
    std::vector<glm::vec3> positions(vertices), normals(vertices, glm::vec3(0, 0, 1));
    for (size_t v = 0; v < vertices; ++v) positions[v] = glm::vec3(static_cast<float>(v), 1.0f, -2.0f);
    for (rig::SkinKernel kernel :
         {rig::SkinKernel::kPortable, rig::SkinKernel::kSse, rig::SkinKernel::kAvx2, rig::SkinKernel::kAvx512}) {
      std::vector<glm::vec3> p(vertices, glm::vec3(9.0f)), n(vertices, glm::vec3(9.0f));
      rig::skin_packed_with(kernel, nullptr, nullptr, weights, positions.data(), normals.data(), vertices, p.data(),
                            n.data());
      EXPECT_EQ(p, positions) << static_cast<int>(kernel) << " " << vertices;
      EXPECT_EQ(n, normals) << static_cast<int>(kernel) << " " << vertices;
    }
  }
}

// With more than 4 influences the packed kernels skin the top 4, renormalised, as the GPU does:
// exactly what the general skinner gives for those 4 alone.
TEST(SkinPacked, MoreThanFourInfluencesSkinAsTheirTopFour) {
  rig::SyntheticRigSpec spec;
  spec.vertices = 2001;
  spec.joints = 40;
  const rig::Rig r = rig::make_synthetic_rig(spec);
  const rig::Mesh& m = r.meshes[0];
  rig::WeightsBuilder b;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    for (const rig::Influence* i = m.authored.begin(v); i != m.authored.end(v); ++i)
      b.add(static_cast<uint32_t>(v), i->joint, i->weight);
    // Three more small influences on joints far along the chain.
    for (uint32_t k = 0; k < 3; ++k)
      b.add(static_cast<uint32_t>(v), (static_cast<uint32_t>(v) + 13 * k + 5) % 40, 0.01f * (k + 1));
  }
  const rig::VertexWeights many = b.build(m.vertex_count());
  rig::PackedWeights packed;
  rig::pack_weights(many, &packed);
  ASSERT_GT(packed.truncated_vertices, m.vertex_count() / 2);
  rig::WeightsBuilder top;
  for (size_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < rig::kGpuInfluences; ++k)
      if (packed.weights[v][k] > 0.0f) top.add(static_cast<uint32_t>(v), packed.joints[v][k], packed.weights[v][k]);
  rig::Rig cut = r;
  cut.meshes[0].authored = top.build(m.vertex_count());
  expect_kernels_agree(cut, {cut.meshes[0].authored}, 1e-5f, "top 4 of 7");
  // And the general skinner on all 7 does differ: the fast path is not a substitute for it there.
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.5f, true);
  std::vector<glm::vec3> all(m.vertex_count()), four(m.vertex_count());
  rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), many, m.positions.data(), nullptr,
                         m.vertex_count(), all.data(), nullptr);
  rig::skin_packed(pose.skinning().data(), nullptr, packed, m.positions.data(), nullptr, m.vertex_count(), four.data(),
                   nullptr);
  float largest = 0.0f;
  for (size_t v = 0; v < m.vertex_count(); ++v) largest = std::max(largest, glm::length(all[v] - four[v]));
  EXPECT_GT(largest, 1e-3f);
}

}  // namespace

// ---- The AVX-512 kernel's loops per influence count, and the similarity classification ----

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(ClassifySimilarity, AcceptsRotationsTimesUniformScaleAndNothingElse) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  glm::mat4 mirror = turn;
  mirror[0] = -mirror[0];
  glm::mat4 shear(1.0f);
  shear[1][0] = 1e-3f;
  glm::mat4 nan = turn;
  nan[2][1] = std::nanf("");
  const glm::mat4 m[] = {
      glm::mat4(1.0f),
      glm::translate(glm::mat4(1.0f), glm::vec3(4, 5, 6)) * turn * glm::scale(glm::mat4(1.0f), glm::vec3(0.01f)),
      turn * glm::scale(glm::mat4(1.0f), glm::vec3(250.0f)),
      glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, 1.01f)),
      mirror,
      shear,
      glm::mat4(0.0f),
      nan};
  const uint8_t expected[] = {1, 1, 1, 0, 0, 0, 0, 0};
  uint8_t out[8];
  rig::classify_similarity(m, 8, out);
  for (int j = 0; j < 8; ++j) EXPECT_EQ(out[j], expected[j]) << "matrix " << j;
}

// The tolerance's promise: for an accepted matrix, A n is within kSimilarityTolerance radians of
// the cofactor's direction; just past the tolerance the matrix is refused.
TEST(ClassifySimilarity, AcceptedMatricesTurnNormalsAsTheirCofactorWithinTheTolerance) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 1.1f, glm::normalize(glm::vec3(-2, 1, 0.5f)));
  int accepted = 0, refused = 0;
  for (float stretch : {1e-6f, 3e-6f, 5e-6f, 1e-5f, 3e-5f}) {
    for (int axis = 0; axis < 3; ++axis) {
      glm::mat4 m = turn;
      glm::vec3 s(1.0f);
      s[axis] += stretch;
      m = m * glm::scale(glm::mat4(1.0f), s);
      uint8_t similar = 0;
      rig::classify_similarity(&m, 1, &similar);
      // ||A^T A / s^2 - I||_F for a stretch e of one axis is about 2e * sqrt(2/3).
      if (2.0f * stretch * 0.8165f < 0.9f * rig::kSimilarityTolerance) {
        EXPECT_EQ(similar, 1) << stretch;
      }
      if (2.0f * stretch * 0.8165f > 1.1f * rig::kSimilarityTolerance) {
        EXPECT_EQ(similar, 0) << stretch;
      }
      (similar ? accepted : refused)++;
      if (!similar) continue;
      const glm::mat3 a(m);
      const glm::mat3 cofactor = glm::transpose(glm::inverse(a)) * glm::determinant(a);
      for (int k = 0; k < 200; ++k) {
        const float t = 0.37f * static_cast<float>(k), u = 0.11f * static_cast<float>(k);
        const glm::vec3 n(std::cos(t) * std::sin(u), std::sin(t) * std::sin(u), std::cos(u));
        EXPECT_LE(angle_between(a * n, cofactor * n), rig::kSimilarityTolerance + 1e-6f);
      }
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
}

// A rig whose vertices have 0 to 4 influences in runs and at random, joints with and without
// non-uniform scale, and weights in any slot order: every block kind the AVX-512 kernel has.
struct MixedRig {
  rig::Rig rig;
  rig::PackedWeights packed;
  std::vector<glm::mat4> skinning;
  rig::VertexWeights general;
};

MixedRig mixed_rig(size_t vertices, bool stretch_some_joints) {
  MixedRig m;
  rig::SyntheticRigSpec spec;
  spec.vertices = vertices;
  spec.joints = 24;
  spec.influences = 4;
  m.rig = rig::make_synthetic_rig(spec);
  const rig::Mesh& mesh = m.rig.meshes[0];
  const size_t n = mesh.vertex_count();
  rig::Pose pose;
  pose.reset(m.rig.skeleton, &m.rig.clips[0]);
  pose.evaluate(m.rig.skeleton, m.rig.clips[0], 0.45f, true);
  m.skinning = pose.skinning();
  if (stretch_some_joints) {
    for (size_t j = 0; j < m.skinning.size(); j += 3)
      m.skinning[j] = m.skinning[j] * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.3f, 0.8f));
  }
  rig::pack_weights(mesh.authored, &m.packed);
  uint32_t state = 12345;
  auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (size_t v = 0; v < n; ++v) {
    // Runs of 40 vertices: rigid on one joint, one influence on varying joints, 0-4 at random.
    const size_t run = (v / 40) % 4;
    glm::uvec4& j = m.packed.joints[v];
    glm::vec4& w = m.packed.weights[v];
    if (run == 0) {
      j = glm::uvec4(static_cast<uint32_t>((v / 40) % 24), 0, 0, 0);
      w = glm::vec4(1, 0, 0, 0);
    } else if (run == 1) {
      j = glm::uvec4(static_cast<uint32_t>(v % 24), 0, 0, 0);
      w = glm::vec4(1, 0, 0, 0);
    } else if (run == 2) {
      const int count = static_cast<int>(next() % 5);
      for (int k = 0; k < 4; ++k) w[k] = k < count ? w[k] : 0.0f;
      const float sum = w.x + w.y + w.z + w.w;
      w = sum > 0.0f ? w / sum : glm::vec4(0.0f);
    }
    if (v % 97 == 5) w = glm::vec4(0.0f);  // unweighted among the others
    if (v % 89 == 7) {                     // the weight in slot 2 only
      j = glm::uvec4(0, 0, j.x, 0);
      w = glm::vec4(0, 0, 1, 0);
    }
  }
  rig::WeightsBuilder b;
  for (size_t v = 0; v < n; ++v)
    for (int k = 0; k < 4; ++k)
      if (m.packed.weights[v][k] > 0.0f) b.add(static_cast<uint32_t>(v), m.packed.joints[v][k], m.packed.weights[v][k]);
  m.general = b.build(n);
  return m;
}

TEST(SkinPackedAvx512, PositionsAreTheAvx2KernelsBitForBitAndNormalsAgreeWithTheReference) {
  if (rig::best_skin_kernel() != rig::SkinKernel::kAvx512) GTEST_SKIP() << "no AVX-512 on this CPU";
  for (bool stretch : {false, true}) {
    for (size_t vertices : {size_t{1}, size_t{15}, size_t{16}, size_t{17}, size_t{47}, size_t{4001}}) {
      const MixedRig m = mixed_rig(vertices, stretch);
      const rig::Mesh& mesh = m.rig.meshes[0];
      const size_t n = mesh.vertex_count();
      std::vector<uint8_t> similar(m.skinning.size());
      rig::classify_similarity(m.skinning.data(), static_cast<int>(m.skinning.size()), similar.data());
      std::vector<glm::vec3> ref_p(n), ref_n(n), avx2_p(n), avx2_n(n);
      rig::skin_linear_blend(m.skinning.data(), static_cast<int>(m.skinning.size()), m.general, mesh.positions.data(),
                             mesh.normals.data(), n, ref_p.data(), ref_n.data());
      rig::skin_packed_with(rig::SkinKernel::kAvx2, m.skinning.data(), nullptr, m.packed, mesh.positions.data(),
                            mesh.normals.data(), n, avx2_p.data(), avx2_n.data());
      float size = 1.0f;
      for (const glm::vec3& p : ref_p) size = std::max(size, glm::length(p));
      for (const uint8_t* classes :
           {static_cast<const uint8_t*>(nullptr), static_cast<const uint8_t*>(similar.data())}) {
        std::vector<glm::vec3> p(n), nn(n), only(n);
        rig::skin_packed_with(rig::SkinKernel::kAvx512, m.skinning.data(), classes, m.packed, mesh.positions.data(),
                              mesh.normals.data(), n, p.data(), nn.data());
        rig::skin_packed_with(rig::SkinKernel::kAvx512, m.skinning.data(), classes, m.packed, mesh.positions.data(),
                              nullptr, n, only.data(), nullptr);
        const std::string what =
            std::to_string(vertices) + " vertices" + (stretch ? ", stretched" : "") + (classes ? ", classified" : "");
        const float normal_tolerance = 1e-5f + (classes ? rig::kSimilarityTolerance : 0.0f);
        for (size_t v = 0; v < n; ++v) {
          // The AVX2 kernel skins its last vertex with the portable loop.
          if (v + 1 < n) {
            ASSERT_EQ(p[v], avx2_p[v]) << what << " vertex " << v;
          }
          ASSERT_EQ(only[v], p[v]) << what << " vertex " << v;
          ASSERT_TRUE(testing_math::near_vec3(p[v], ref_p[v], 1e-5f * size)) << what << " vertex " << v;
          ASSERT_LE(angle_between(nn[v], ref_n[v]), normal_tolerance) << what << " vertex " << v;
          ASSERT_NEAR(glm::length(nn[v]), 1.0f, 1e-5f) << what << " vertex " << v;
          if (m.packed.weights[v] == glm::vec4(0.0f)) {
            EXPECT_EQ(p[v], mesh.positions[v]) << what << " vertex " << v;
            EXPECT_EQ(nn[v], mesh.normals[v]) << what << " vertex " << v;
          }
        }
      }
    }
  }
}

// Mirrored joints are never similar, and their rigid blocks still turn normals outwards.
TEST(SkinPackedAvx512, MirroredRigidBlocksKeepNormalsFacingOut) {
  const MixedRig m = mixed_rig(640, false);
  const rig::Mesh& mesh = m.rig.meshes[0];
  const size_t n = mesh.vertex_count();
  std::vector<glm::mat4> mirrored = m.skinning;
  for (glm::mat4& s : mirrored) s = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f)) * s;
  std::vector<uint8_t> similar(mirrored.size());
  rig::classify_similarity(mirrored.data(), static_cast<int>(mirrored.size()), similar.data());
  for (uint8_t s : similar) EXPECT_EQ(s, 0);
  std::vector<glm::vec3> ref_p(n), ref_n(n), p(n), nn(n);
  rig::skin_linear_blend(mirrored.data(), static_cast<int>(mirrored.size()), m.general, mesh.positions.data(),
                         mesh.normals.data(), n, ref_p.data(), ref_n.data());
  rig::skin_packed(mirrored.data(), similar.data(), m.packed, mesh.positions.data(), mesh.normals.data(), n, p.data(),
                   nn.data());
  for (size_t v = 0; v < n; ++v) ASSERT_LE(angle_between(nn[v], ref_n[v]), 1e-5f) << "vertex " << v;
}
