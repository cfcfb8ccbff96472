// The rig session's derived data: the weighted-vertex counts and the heatmap's default joint.

#include "session/rig_session.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"

namespace {

// Per joint, the vertices with a positive weight on it, counted the plain way.
std::vector<uint32_t> brute_counts(const session::RigSession& s) {
  std::vector<uint32_t> out(static_cast<size_t>(s.rig().skeleton.joint_count()), 0);
  for (const rig::VertexWeights& w : s.weights())
    for (size_t v = 0; v < w.vertex_count(); ++v) {
      std::set<uint32_t> joints;
      for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
        if (i->weight > 0.0f) joints.insert(i->joint);
      for (uint32_t j : joints) ++out[j];
    }
  return out;
}

// Issue 12: `render --view=heatmap` without --joint painted joint 0, which on most files weights
// nothing. Without a chosen joint the heatmap paints the most weighted one, under every scheme.
TEST(RigSession, WithoutAChosenJointTheHeatmapPaintsTheMostWeightedOne) {
  session::RigSession s;
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &r));
  s.set_view_mode(render::ViewMode::kHeatmap);
  s.reset(std::move(r));
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    s.set_scheme(scheme.id);
    const std::vector<uint32_t> counts = brute_counts(s);
    EXPECT_EQ(s.weighted_vertex_counts(), counts) << scheme.name;
    const int most = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
    EXPECT_EQ(s.heatmap_joint(), -1);
    EXPECT_EQ(s.painted_joint(), most) << scheme.name;
  }
  s.set_heatmap_joint(3);
  EXPECT_EQ(s.painted_joint(), 3);
  s.set_heatmap_joint(-1);
  EXPECT_NE(s.painted_joint(), -1);
}

}  // namespace

namespace regions {

// The dominant view's colours tell touching regions apart (golden-ratio hues by index repeated
// on rigs of many joints), and hovering a legend row dims every other region.
TEST(RigSession, NeighbouringRegionsGetDifferentColoursAndAHoveredOneStaysBright) {
  session::RigSession s;
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("tentacle", &r));  // 300 joints in a row: each touches the next
  s.set_view_mode(render::ViewMode::kDominant);
  s.reset(std::move(r));
  const rig::Mesh& m = s.rig().meshes[0];
  const rig::VertexWeights& w = s.weights()[0];
  const std::vector<glm::u8vec4>& colors = s.joint_colors();
  int touching = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const int a = rig::dominant_joint(w, m.indices[t + k]), b = rig::dominant_joint(w, m.indices[t + (k + 1) % 3]);
      if (a < 0 || b < 0 || a == b) continue;
      ++touching;
      EXPECT_NE(colors[static_cast<size_t>(a)], colors[static_cast<size_t>(b)]) << a << " and " << b;
    }
  EXPECT_GT(touching, 100);
  const std::vector<glm::u8vec4> before = s.colors()[0];
  s.set_highlight_joint(10);
  const std::vector<glm::u8vec4>& after = s.colors()[0];
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (rig::dominant_joint(w, v) == 10) {
      EXPECT_EQ(after[v], before[v]);
    } else {
      EXPECT_LT(after[v].r + after[v].g + after[v].b, before[v].r + before[v].g + before[v].b) << v;
    }
  }
  s.set_highlight_joint(-1);
  EXPECT_EQ(s.colors()[0], before);
}

}  // namespace regions

namespace hand_pose {

// Posing a joint by hand moves the vertices it and its descendants weight, and no others; the
// bind pose ignores it; clearing it gives the clip's pose back.
TEST(RigSession, AHandRotationMovesOnlyTheJointsRegion) {
  session::RigSession s;
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &r));
  s.reset(std::move(r));
  const rig::Skeleton& sk = s.rig().skeleton;
  const int forearm = rig::find_joint(sk, "forearm_l");
  ASSERT_GE(forearm, 0);
  std::vector<uint8_t> region(static_cast<size_t>(sk.joint_count()), 0);  // the joint and its descendants
  for (int j = forearm; j < sk.joint_count(); ++j)
    region[static_cast<size_t>(j)] = j == forearm || (sk.parents[j] >= 0 && region[static_cast<size_t>(sk.parents[j])]);
  const rig::Mesh& m = s.rig().meshes[0];
  const size_t n = m.vertex_count();
  std::vector<glm::vec3> before(n), after(n), bind(n);
  ASSERT_TRUE(s.evaluate(0.3f, true, false));
  s.skin_mesh(0, before.data(), nullptr);
  const glm::vec3 pivot(s.pose().model()[static_cast<size_t>(forearm)][3]);
  s.set_hand_rotation(forearm, glm::angleAxis(glm::radians(70.0f), glm::vec3(0, 0, 1)));
  EXPECT_EQ(s.hand_posed_count(), 1);
  EXPECT_TRUE(s.hand_posed(forearm));
  ASSERT_TRUE(s.evaluate(0.3f, true, false));
  s.skin_mesh(0, after.data(), nullptr);
  const rig::PackedWeights& w = s.packed()[0];
  int moved = 0;
  for (size_t v = 0; v < n; ++v) {
    float in_region = 0.0f;
    for (int k = 0; k < 4; ++k)
      if (region[w.joints[v][k]]) in_region += w.weights[v][k];
    const float d = glm::length(after[v] - before[v]);
    if (in_region == 0.0f) {
      EXPECT_LT(d, 1e-5f) << "vertex " << v << " outside the forearm's region moved";
    } else if (in_region > 0.5f && glm::length(before[v] - pivot) > 0.05f) {  // not on the pivot
      EXPECT_GT(d, 1e-3f) << "vertex " << v << " of the forearm did not move";
      ++moved;
    }
  }
  EXPECT_GT(moved, 20);
  ASSERT_TRUE(s.evaluate(0.3f, true, true));  // the bind pose is the file's
  s.skin_mesh(0, bind.data(), nullptr);
  for (size_t v = 0; v < n; v += 17) EXPECT_LT(glm::length(bind[v] - m.positions[v]), 1e-4f);
  s.clear_hand_pose();
  EXPECT_EQ(s.hand_posed_count(), 0);
  ASSERT_TRUE(s.evaluate(0.3f, true, false));
  s.skin_mesh(0, after.data(), nullptr);
  for (size_t v = 0; v < n; ++v) ASSERT_LT(glm::length(after[v] - before[v]), 1e-6f);
  s.set_hand_rotation(forearm, glm::quat(0, 0, 0, 0));  // no rotation: clears, never NaN
  EXPECT_FALSE(s.hand_posed(forearm));
  s.set_hand_rotation(999, glm::quat(1, 0, 0, 0));  // outside the rig: ignored
  EXPECT_EQ(s.hand_posed_count(), 0);
}

}  // namespace hand_pose
