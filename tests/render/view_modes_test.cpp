// The view-mode table, row by row: a new row is checked here without new test code.

#include "render/view_modes.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/vertex_colors.h"
#include "render/view_mode_colors.h"
#include "rig/demo_rig.h"

namespace {

TEST(ViewModeTable, RowsAreInIdOrderWithUniqueNamesThatParseBack) {
  ASSERT_EQ(render::view_modes().size(), render::kViewModeCount);
  std::set<std::string> names;
  for (size_t i = 0; i < render::kViewModeCount; ++i) {
    const render::ViewModeInfo& row = render::view_modes()[i];
    EXPECT_EQ(static_cast<size_t>(row.id), i);
    EXPECT_EQ(&render::view_mode_info(row.id), &row);
    render::ViewMode parsed{};
    ASSERT_TRUE(render::parse_view_mode(row.name, &parsed)) << row.name;
    EXPECT_EQ(parsed, row.id);
    EXPECT_STREQ(render::to_string(row.id), row.name);
    EXPECT_EQ(std::string(row.name).find(' '), std::string::npos) << row.name;
    EXPECT_GT(std::string(row.label).size(), 0u);
    EXPECT_LE(static_cast<int>(row.legend), static_cast<int>(render::LegendKind::kGapRamp));
    EXPECT_NE(row.color, nullptr);
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
  }
  render::ViewMode untouched = render::ViewMode::kDominant;
  EXPECT_FALSE(render::parse_view_mode("no-such-view", &untouched));
  EXPECT_EQ(untouched, render::ViewMode::kDominant);
}

// Every row colours every vertex of the mannequin opaquely, the same way twice; a row that uses
// the selected joint changes with it, one that does not stays the same.
TEST(ViewModeTable, EveryRowColoursEveryVertexAndFollowsTheJointOnlyIfItSaysSo) {
  rig::Rig r;
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &r));
  const rig::Mesh& m = r.meshes[0];
  for (const render::ViewModeInfo& row : render::view_modes()) {
    render::ColorOptions o;
    o.mode = row.id;
    o.material = glm::vec3(m.color);
    o.selected_joint = 1;
    std::vector<glm::u8vec4> first, again, other;
    render::vertex_colors(m.authored, o, &first);
    render::vertex_colors(m.authored, o, &again);
    ASSERT_EQ(first.size(), m.vertex_count()) << row.name;
    EXPECT_TRUE(first == again) << row.name;
    for (const glm::u8vec4& c : first) ASSERT_EQ(c.a, 255) << row.name;
    o.selected_joint = r.skeleton.joint_count() - 1;
    render::vertex_colors(m.authored, o, &other);
    EXPECT_EQ(first != other, row.uses_joint) << row.name;
  }
}

// The difference view: blue where the weights equal the reference (after normalising: a vertex
// whose weights are doubled is the same), red where they are disjoint, the ramp's middle for a
// weighted vertex against none.
TEST(DifferenceView, DistanceToTheReferenceOnTheRamp) {
  rig::WeightsBuilder a, b;
  a.add(0, 0, 1.0f);
  b.add(0, 0, 2.0f);  // the same distribution
  a.add(1, 0, 1.0f);
  b.add(1, 1, 1.0f);  // disjoint
  a.add(2, 0, 0.5f);
  a.add(2, 1, 0.5f);
  b.add(2, 1, 1.0f);  // half apart: L1 1
  a.add(3, 2, 1.0f);  // against no weight: L1 1
  const rig::VertexWeights wa = a.build(4), wb = b.build(4);
  render::ColorOptions o;
  o.mode = render::ViewMode::kDifference;
  o.reference = &wb;
  std::vector<glm::u8vec4> c;
  render::vertex_colors(wa, o, &c);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], render::rgba8(render::distance_color(0.0f)));
  EXPECT_EQ(c[1], render::rgba8(render::distance_color(2.0f)));
  EXPECT_EQ(c[2], render::rgba8(render::distance_color(1.0f)));
  EXPECT_EQ(c[3], render::rgba8(render::distance_color(1.0f)));
  EXPECT_GT(c[1].r, 200);  // red
  EXPECT_GT(c[0].b, 200);  // blue
  o.reference = nullptr;   // nothing to compare with: every weighted vertex at 1
  render::vertex_colors(wa, o, &c);
  for (const glm::u8vec4& x : c) EXPECT_EQ(x, render::rgba8(render::distance_color(1.0f)));
}

// The 4-influences view paints the values it is given on the ramp, 1% of the height and more red.
TEST(FourInfluencesView, MotionOnTheRamp) {
  rig::WeightsBuilder b;
  const rig::VertexWeights w = b.build(3);
  const float motion[3] = {0.0f, 0.5f, 3.0f};
  render::ColorOptions o;
  o.mode = render::ViewMode::kFourInfluences;
  o.motion = motion;
  std::vector<glm::u8vec4> c;
  render::vertex_colors(w, o, &c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], render::rgba8(render::motion_color(0.0f)));
  EXPECT_EQ(c[1], render::rgba8(render::motion_color(0.5f)));
  EXPECT_EQ(c[2], render::rgba8(render::motion_color(1.0f)));
  EXPECT_GT(c[2].r, 200);
  EXPECT_GT(c[0].b, 200);
}

}  // namespace
