// The editor's vertex pick: it skins with the packed top-4 weights the GPU draws with, and on
// rigs of up to 4 influences per vertex it picks what the general skinner's pick did before.

#include "session/vertex_pick.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/test_models.h"
#include "render/bounds.h"
#include "render/orbit_camera.h"
#include "render/picking.h"
#include "rig/skinning.h"
#include "session/rig_source.h"

namespace {

// Every mesh of `s` posed as the editor's pick posed it before: by rig::skin_linear_blend from
// the scheme's full weight lists.
std::vector<std::vector<glm::vec3>> general_posed(const session::RigSession& s) {
  std::vector<std::vector<glm::vec3>> posed(s.rig().meshes.size());
  for (size_t m = 0; m < posed.size(); ++m) {
    const rig::Mesh& mesh = s.rig().meshes[m];
    posed[m].resize(mesh.vertex_count());
    rig::skin_linear_blend(s.pose().skinning().data(), s.rig().skeleton.joint_count(), s.weights()[m],
                           mesh.positions.data(), nullptr, mesh.vertex_count(), posed[m].data(), nullptr);
  }
  return posed;
}

// The pick as the editor made it before, over the `posed` meshes; its depth in *depth.
session::VertexHit general_pick(const std::vector<std::vector<glm::vec3>>& posed, const glm::mat4& vp,
                                const glm::vec2& viewport, const glm::vec2& pixel, float max_px, float* depth) {
  session::VertexHit hit;
  *depth = 2.0f;
  for (size_t m = 0; m < posed.size(); ++m) {
    float d = 0.0f;
    const int v = render::pick_vertex(posed[m].data(), posed[m].size(), vp, viewport, pixel, max_px, &d);
    if (v >= 0 && d < *depth) {
      *depth = d;
      hit = {static_cast<int>(m), v};
    }
  }
  return hit;
}

// The number of vertices of `s` with more than 4 positive influences under its scheme.
size_t over_four(const session::RigSession& s) {
  size_t n = 0;
  for (const rig::PackedWeights& p : s.packed()) n += p.truncated_vertices;
  return n;
}

// Clicks on about 200 vertices of every mesh, each at its posed, projected pixel, and on one
// empty corner; the packed pick must equal the general one at each, but for rounding ties.
void expect_same_picks(const session::RigSession& s, const std::string& what) {
  render::OrbitCamera cam;
  std::vector<glm::vec3> scratch;
  const glm::vec2 viewport(300, 300);
  // Framed on the posed vertices, so the clicks spread over the view.
  render::Bounds b;
  for (size_t m = 0; m < s.rig().meshes.size(); ++m) {
    const rig::Mesh& mesh = s.rig().meshes[m];
    scratch.resize(mesh.vertex_count());
    rig::skin_packed(s.pose().skinning().data(), nullptr, s.packed()[m], mesh.positions.data(), nullptr,
                     mesh.vertex_count(), scratch.data(), nullptr);
    for (size_t v = 0; v < mesh.vertex_count(); ++v) b.add(scratch[v]);
  }
  cam.frame(b, 1.0f);
  const glm::mat4 vp = cam.projection(1.0f) * cam.view();
  const std::vector<std::vector<glm::vec3>> general = general_posed(s);
  int clicks = 0, hits = 0, ties = 0;
  for (size_t m = 0; m < s.rig().meshes.size(); ++m) {
    const rig::Mesh& mesh = s.rig().meshes[m];
    std::vector<glm::vec3> posed(mesh.vertex_count());
    rig::skin_packed(s.pose().skinning().data(), nullptr, s.packed()[m], mesh.positions.data(), nullptr,
                     mesh.vertex_count(), posed.data(), nullptr);
    const size_t step = mesh.vertex_count() / 200 + 1;
    for (size_t v = 0; v < mesh.vertex_count(); v += step) {
      glm::vec2 px;
      float depth;
      if (!render::project_to_pixels(vp, viewport, posed[v], &px, &depth)) continue;
      ++clicks;
      const session::VertexHit fast = session::pick_posed_vertex(s, vp, viewport, px, 10.0f, &scratch);
      float before_depth;
      const session::VertexHit before = general_pick(general, vp, viewport, px, 10.0f, &before_depth);
      if (fast.mesh != before.mesh || fast.vertex != before.vertex) {
        // A tie: two vertices under the cursor at the same depth to float rounding (seam
        // duplicates, neighbours seen edge-on), which the last bits of either skinner decide.
        // The old pick must have found the new one as near and as deep.
        ASSERT_GE(fast.vertex, 0) << what << " mesh " << m << " vertex " << v;
        glm::vec2 at;
        float d;
        ASSERT_TRUE(render::project_to_pixels(
            vp, viewport, general[static_cast<size_t>(fast.mesh)][static_cast<size_t>(fast.vertex)], &at, &d));
        EXPECT_LE(glm::length(at - px), 10.0f + 1e-3f) << what << " mesh " << m << " vertex " << v;
        EXPECT_NEAR(d, before_depth, 1e-6f) << what << " mesh " << m << " vertex " << v;
        ++ties;
      }
      hits += fast.vertex >= 0;
    }
  }
  EXPECT_GT(clicks, 0) << what;
  EXPECT_EQ(hits, clicks) << what;       // a click on a vertex always picks one
  EXPECT_LE(ties * 20, clicks) << what;  // ties are rare, or the comparison says little
  const session::VertexHit none =
      session::pick_posed_vertex(s, glm::mat4(1.0f), viewport, glm::vec2(-100.0f), 10.0f, &scratch);
  EXPECT_EQ(none.mesh, -1) << what;
  EXPECT_EQ(none.vertex, -1) << what;
}

session::RigSession posed_session(const rig::Rig& r) {
  session::RigSession s;
  s.reset(r);
  const rig::Clip* c = s.current_clip();
  s.evaluate(c ? 0.37f * c->duration_s : 0.0f, true, false);
  return s;
}

TEST(VertexPick, NothingLoadedPicksNothing) {
  session::RigSession s;
  std::vector<glm::vec3> scratch;
  const session::VertexHit hit =
      session::pick_posed_vertex(s, glm::mat4(1.0f), glm::vec2(100), glm::vec2(50), 10.0f, &scratch);
  EXPECT_EQ(hit.mesh, -1);
  EXPECT_EQ(hit.vertex, -1);
}

TEST(VertexPick, PicksWhatTheGeneralSkinnerPickedOnDemoAndSyntheticRigs) {
  for (const std::string source : {"demo:arm", "demo:mannequin", "demo:tentacle", "synthetic:20000x65"}) {
    io::LoadResult loaded = session::load_source(source);
    ASSERT_TRUE(loaded.ok()) << source;
    for (rig::Scheme scheme : {rig::Scheme::kAuthored, rig::Scheme::kNearest}) {
      session::RigSession s = posed_session(*loaded.rig);
      s.set_scheme(scheme);
      ASSERT_EQ(over_four(s), 0u) << source;
      expect_same_picks(s, source + " scheme " + std::to_string(static_cast<int>(scheme)));
    }
  }
}

class VertexPickModel : public testing::TestWithParam<test_models::Model> {};

TEST_P(VertexPickModel, PicksWhatTheGeneralSkinnerPickedWithAtMostFourInfluences) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is not on this machine";
  io::LoadResult loaded = session::load_source(model.path);
  ASSERT_TRUE(loaded.ok()) << model.path;
  session::RigSession s = posed_session(*loaded.rig);
  // Where the file has vertices with more than 4 influences, the GPU draws them from their top 4
  // and the pick follows it (the next test): compare under the nearest scheme (one each) there.
  if (over_four(s) > 0) s.set_scheme(rig::Scheme::kNearest);
  ASSERT_EQ(over_four(s), 0u) << model.label;
  expect_same_picks(s, model.label);
}

INSTANTIATE_TEST_SUITE_P(Real, VertexPickModel, testing::ValuesIn(test_models::skinned_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

// One vertex with 5 influences, the fifth small, on a joint moved far away: the GPU drops the
// fifth and draws the vertex where its top 4 put it, so the pick must find it there, not where
// all 5 put it.
TEST(VertexPick, AVertexWithMoreThanFourInfluencesIsPickedWhereTheGpuDrawsIt) {
  rig::Rig r;
  // Joints 0 to 3 stay where they were bound; joint 4 rests 40 units up.
  r.skeleton.names = {"a", "b", "c", "d", "e"};
  r.skeleton.parents = {-1, 0, 0, 0, 0};
  r.skeleton.rest_local.assign(5, glm::mat4(1.0f));
  r.skeleton.rest_trs.assign(5, rig::Transform{});
  r.skeleton.rest_local[4][3] = glm::vec4(0.0f, 40.0f, 0.0f, 1.0f);
  r.skeleton.rest_trs[4].translation = glm::vec3(0.0f, 40.0f, 0.0f);
  r.skeleton.inverse_bind.assign(5, glm::mat4(1.0f));
  r.skeleton.flags.assign(5, rig::kJointIsBone);
  rig::Mesh mesh;
  mesh.positions = {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f)};
  mesh.normals = {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
  mesh.indices = {0, 1, 0};
  rig::WeightsBuilder w;
  for (uint32_t j = 0; j < 4; ++j) w.add(0, j, 0.24f);
  w.add(0, 4, 0.04f);
  w.add(1, 0, 1.0f);
  mesh.authored = w.build(2);
  r.meshes.push_back(mesh);
  session::RigSession s;
  s.reset(r);
  s.evaluate(0.0f, true, false);
  ASSERT_EQ(over_four(s), 1u);
  std::vector<glm::vec3> top4(2), all5(2), scratch;
  rig::skin_packed(s.pose().skinning().data(), nullptr, s.packed()[0], mesh.positions.data(), nullptr, 2, top4.data(),
                   nullptr);
  rig::skin_linear_blend(s.pose().skinning().data(), 5, s.weights()[0], mesh.positions.data(), nullptr, 2, all5.data(),
                         nullptr);
  ASSERT_GT(glm::length(top4[0] - all5[0]), 1.0f);  // the fifth influence moved it visibly
  render::OrbitCamera cam;
  render::Bounds b;
  for (const glm::vec3& p : {top4[0], top4[1], all5[0]}) b.add(p);
  cam.view_front();
  cam.frame(b, 1.0f);
  const glm::vec2 viewport(300, 300);
  const glm::mat4 vp = cam.projection(1.0f) * cam.view();
  glm::vec2 drawn, elsewhere;
  float depth;
  ASSERT_TRUE(render::project_to_pixels(vp, viewport, top4[0], &drawn, &depth));
  ASSERT_TRUE(render::project_to_pixels(vp, viewport, all5[0], &elsewhere, &depth));
  ASSERT_GT(glm::length(drawn - elsewhere), 20.0f);
  EXPECT_EQ(session::pick_posed_vertex(s, vp, viewport, drawn, 5.0f, &scratch).vertex, 0);
  EXPECT_EQ(session::pick_posed_vertex(s, vp, viewport, elsewhere, 5.0f, &scratch).vertex, -1);
}

}  // namespace

namespace in_view {

// The demo arm from the front, its tube around the bones: a click on the middle of the elbow's
// bone lands on the tube's surface in front of it.
struct ArmView {
  session::EditorState s;
  glm::mat4 vp{1.0f};
  glm::vec2 viewport{800.0f, 400.0f};
  glm::vec2 pixel{0.0f};
  std::vector<glm::vec3> scratch;

  explicit ArmView(float bone_x) {
    session::apply_load_result(&s, session::load_source("demo:arm"), "demo:arm");
    s.session.evaluate(0.0f, false, true);  // the bind pose
    s.camera.view_front();
    s.camera.frame(render::mesh_bounds(s.session.rig()), viewport.x / viewport.y);
    vp = s.camera.projection(viewport.x / viewport.y) * s.camera.view();
    float depth = 0.0f;
    render::project_to_pixels(vp, viewport, glm::vec3(bone_x, 0.0f, 0.0f), &pixel, &depth);
  }
  session::ViewHit pick() { return session::pick_in_view(s, vp, viewport, pixel, &scratch); }
};

// Issue 12: a bone hidden inside the mesh took the click from the surface in front of it.
TEST(PickInView, ABoneInsideTheMeshLeavesTheClickToTheSurface) {
  ArmView a(3.5f);  // the wrist's bone, inside the tube
  const session::ViewHit hit = a.pick();
  EXPECT_EQ(hit.joint, -1);
  EXPECT_GE(hit.vertex, 0);
}

TEST(PickInView, XRayAndTheSelectionsChainMakeABonePickable) {
  ArmView a(3.5f);
  a.s.xray = true;
  EXPECT_EQ(a.pick().joint, 3);
  a.s.xray = false;
  session::select_joint(&a.s, 2);  // joint 3 is its child: in the chain drawn in front
  EXPECT_EQ(a.pick().joint, 3);
  session::select_joint(&a.s, 0);  // 3 is not in the chain of joint 0 (only 1 is)
  EXPECT_EQ(a.pick().joint, -1);
  a.s.show_bones = false;
  a.s.xray = true;
  EXPECT_EQ(a.pick().joint, -1);  // hidden gizmos are never picked
}

}  // namespace in_view
