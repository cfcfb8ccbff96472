// The rig session's derived data: the weighted-vertex counts and the heatmap's default joint;
// its weight cache and the computations on the worker.

#include "session/rig_session.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "rig/demo_rig.h"
#include "rig/synthetic_rig.h"
#include "rig/weight_compare.h"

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
// The 4-influences view counts the vertices that keeping 4 influences moves by more than 1% of
// the height: none on the demo arm (at most 2 per vertex), the vertices given 5 equal influences
// on a copy of it (the dropped fifth moves them as the arm bends), unknown before the view is shown.
TEST(RigSession, TheFourInfluencesViewCountsTheVerticesThatMoveMoreThanOnePercent) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  rig::Rig five = arm;
  session::RigSession s;
  s.reset(std::move(arm));
  EXPECT_EQ(s.four_influence_moved(), -1);
  s.set_view_mode(render::ViewMode::kFourInfluences);
  EXPECT_EQ(s.four_influence_moved(), 0);
  rig::Mesh& m = five.meshes[0];
  rig::WeightsBuilder b;
  const size_t spread = m.vertex_count() / 2;  // the first half get five joints each
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    if (v < spread) {
      for (uint32_t j = 0; j < 5; ++j) b.add(v, j, 0.2f);
    } else {
      for (const rig::Influence* i = m.authored.begin(v); i != m.authored.end(v); ++i) b.add(v, i->joint, i->weight);
    }
  }
  m.authored = b.build(m.vertex_count());
  std::vector<std::vector<float>> per_vertex;
  rig::compare_deformation(five, rig::distinct_positions(five), {m.authored}, rig::Skinner::kEveryInfluence,
                           {m.authored}, rig::Skinner::kTopFour, &per_vertex);
  long expected = 0;
  for (size_t v = 0; v < per_vertex[0].size(); ++v) {
    expected += per_vertex[0][v] > 1.0f ? 1 : 0;
    if (v >= spread) {
      EXPECT_LT(per_vertex[0][v], 1e-3f) << v;  // rounding only
    }
  }
  s.reset(std::move(five));
  EXPECT_GT(expected, 0);
  EXPECT_EQ(s.four_influence_moved(), expected);
}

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

namespace worker {

// Issue 13 point 7: weights are computed when first asked for, kept per (scheme, candidates,
// settings), and computed on the worker while the weights shown stay. The background vertex limit
// at 0 sends every computed scheme to the worker, as a slow scheme goes there on any rig.

rig::Rig synthetic(size_t vertices) {
  rig::SyntheticRigSpec spec;
  spec.vertices = vertices;
  spec.joints = 30;
  return rig::make_synthetic_rig(spec);
}

// Polls the session as the editor does, once a "frame", until it shows new weights or `seconds` pass.
bool poll_until_shown(session::RigSession* s, double seconds = 20.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (s->poll()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

bool same(const rig::VertexWeights& a, const rig::VertexWeights& b) {
  if (a.offsets != b.offsets || a.influences.size() != b.influences.size()) return false;
  for (size_t i = 0; i < a.influences.size(); ++i)
    if (a.influences[i].joint != b.influences[i].joint || a.influences[i].weight != b.influences[i].weight)
      return false;
  return true;
}

TEST(RigSessionWorker, ALoadComputesOnlyTheSchemeShown) {
  session::RigSession s;
  s.reset(synthetic(2000));
  ASSERT_EQ(s.cache().sets().size(), 1u);
  EXPECT_EQ(s.cache().sets()[0]->key.scheme, rig::Scheme::kAuthored);
  EXPECT_NE(s.scheme_report(rig::Scheme::kAuthored), nullptr);
  for (const rig::SchemeInfo& row : rig::schemes())
    if (row.id != rig::Scheme::kAuthored) {
      EXPECT_EQ(s.scheme_report(row.id), nullptr) << row.name;
    }
  EXPECT_TRUE(s.has_authored_weights());
  s.set_scheme(rig::Scheme::kNearest);
  const session::SchemeReport* nearest = s.scheme_report(rig::Scheme::kNearest);
  ASSERT_NE(nearest, nullptr);
  EXPECT_TRUE(nearest->computed);
  EXPECT_TRUE(nearest->vs_authored_known);  // the figures come with the weights
  EXPECT_EQ(nearest->stats.vertices, s.rig().vertex_count());
}

TEST(RigSessionWorker, WeightsComputedOnTheWorkerAreShownWhenPolledAndTheOldOnesStayMeanwhile) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  s.set_view_mode(render::ViewMode::kHeatmap);
  s.reset(synthetic(20000), session::RigSession::Compute::kAuto);
  EXPECT_EQ(s.scheme(), rig::Scheme::kAuthored);  // the file's weights are never sent to the worker
  EXPECT_FALSE(s.computing());
  const uint64_t weights = s.weights_version(), colors = s.colors_version();
  const session::WeightSet* authored = &s.weight_set();
  EXPECT_FALSE(s.set_scheme(rig::Scheme::kTwoSegment, session::RigSession::Compute::kAuto));
  EXPECT_TRUE(s.computing());
  EXPECT_EQ(s.requested().scheme, rig::Scheme::kTwoSegment);
  EXPECT_EQ(s.scheme(), rig::Scheme::kAuthored);  // still shown, untouched
  EXPECT_EQ(&s.weight_set(), authored);
  EXPECT_EQ(s.weights_version(), weights);
  ASSERT_TRUE(poll_until_shown(&s));
  EXPECT_FALSE(s.computing());
  EXPECT_EQ(s.scheme(), rig::Scheme::kTwoSegment);
  EXPECT_GT(s.weights_version(), weights);
  EXPECT_GT(s.colors_version(), colors);
  EXPECT_FLOAT_EQ(s.computation_fraction(), 0.0f);
  const rig::VertexWeights direct =
      rig::compute_weights(rig::Scheme::kTwoSegment, s.rig().meshes[0], s.candidate_set());
  EXPECT_TRUE(same(s.weights()[0], direct));  // the worker's weights are the scheme's
  EXPECT_EQ(s.packed()[0].weights.size(), s.rig().meshes[0].vertex_count());
  EXPECT_FALSE(s.poll());  // once
}

TEST(RigSessionWorker, CancelLeavesThePreviousWeightsAndScheme) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  s.reset(synthetic(20000));
  s.set_scheme(rig::Scheme::kNearest);  // now, on this thread
  const session::WeightSet* nearest = &s.weight_set();
  const uint64_t weights = s.weights_version(), colors = s.colors_version();
  EXPECT_FALSE(s.set_scheme(rig::Scheme::kTwoBone, session::RigSession::Compute::kAuto));
  EXPECT_FALSE(s.set_candidates(rig::Candidates::kAllJoints, session::RigSession::Compute::kAuto));
  EXPECT_EQ(s.requested().scheme, rig::Scheme::kTwoBone);  // the candidates switch kept the pending scheme
  EXPECT_EQ(s.requested().candidates, rig::Candidates::kAllJoints);
  const int cancelled = s.cancelled_computations();
  s.cancel_computation();
  EXPECT_FALSE(s.computing());
  EXPECT_EQ(s.cancelled_computations(), cancelled + 1);
  EXPECT_EQ(s.requested().scheme, rig::Scheme::kNearest);
  EXPECT_EQ(s.requested().candidates, rig::Candidates::kBones);
  // However long the worker takes to stop, its result never lands.
  EXPECT_FALSE(poll_until_shown(&s, 0.5));
  EXPECT_EQ(s.scheme(), rig::Scheme::kNearest);
  EXPECT_EQ(s.candidates(), rig::Candidates::kBones);
  EXPECT_EQ(&s.weight_set(), nearest);
  EXPECT_EQ(s.weights_version(), weights);
  EXPECT_EQ(s.colors_version(), colors);
  EXPECT_EQ(s.cached(rig::Scheme::kTwoBone), nullptr);
}

TEST(RigSessionWorker, SwitchingBackToComputedWeightsIsACacheHitWithoutAComputation) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  s.reset(synthetic(20000), session::RigSession::Compute::kAuto);
  s.set_scheme(rig::Scheme::kSegment, session::RigSession::Compute::kAuto);
  ASSERT_TRUE(poll_until_shown(&s));
  const session::WeightSet* segment = &s.weight_set();
  // Back to the file's, then to segment: both from the cache, at once, the same sets.
  EXPECT_TRUE(s.set_scheme(rig::Scheme::kAuthored, session::RigSession::Compute::kAuto));
  const session::WeightSet* authored = &s.weight_set();
  EXPECT_TRUE(s.set_scheme(rig::Scheme::kSegment, session::RigSession::Compute::kAuto));
  EXPECT_FALSE(s.computing());
  EXPECT_EQ(&s.weight_set(), segment);
  EXPECT_EQ(s.cache().sets().size(), 2u);
  // The file's weights are the same whatever the candidates: no second authored set.
  s.set_candidates(rig::Candidates::kAllJoints, session::RigSession::Compute::kAuto);
  ASSERT_TRUE(poll_until_shown(&s));
  EXPECT_TRUE(s.set_scheme(rig::Scheme::kAuthored, session::RigSession::Compute::kAuto));
  EXPECT_EQ(&s.weight_set(), authored);
  EXPECT_EQ(s.candidates(), rig::Candidates::kAllJoints);  // the choice stays for the computed schemes
  EXPECT_EQ(s.cache().sets().size(), 3u);
  // A click on the scheme shown while another computes cancels that one.
  EXPECT_FALSE(s.set_scheme(rig::Scheme::kNearest, session::RigSession::Compute::kAuto));
  EXPECT_TRUE(s.set_scheme(rig::Scheme::kAuthored, session::RigSession::Compute::kAuto));
  EXPECT_FALSE(s.computing());
  EXPECT_EQ(&s.weight_set(), authored);
}

TEST(RigSessionWorker, ANewRequestWhileOneRunsReplacesIt) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  s.reset(synthetic(20000));
  s.set_scheme(rig::Scheme::kTwoSegment, session::RigSession::Compute::kAuto);
  s.set_scheme(rig::Scheme::kNearest, session::RigSession::Compute::kAuto);
  ASSERT_TRUE(poll_until_shown(&s));
  EXPECT_EQ(s.scheme(), rig::Scheme::kNearest);
  EXPECT_EQ(s.cached(rig::Scheme::kTwoSegment), nullptr);
  EXPECT_FALSE(poll_until_shown(&s, 0.2));
}

// A load while the worker computes for the old rig cancels that computation; the worker keeps the
// old rig alive until it returns (the sanitizer builds check that nothing is touched after free
// or from two threads at once), and nothing of it lands on the new rig.
TEST(RigSessionWorker, ALoadDuringAComputationCancelsItCleanly) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  for (int round = 0; round < 4; ++round) {
    s.reset(synthetic(20000 + 1000 * static_cast<size_t>(round)), session::RigSession::Compute::kAuto);
    s.set_scheme(rig::Scheme::kTwoSegment, session::RigSession::Compute::kAuto);
    EXPECT_TRUE(s.computing());
    if (round % 2) std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  rig::Rig small;
  ASSERT_TRUE(rig::make_demo_rig("arm", &small));
  s.set_scheme(rig::Scheme::kAuthored);  // cancels; recorded for the load
  s.reset(std::move(small), session::RigSession::Compute::kAuto);
  EXPECT_FALSE(poll_until_shown(&s, 0.3));
  EXPECT_EQ(s.rig().source, "demo:arm");
  EXPECT_EQ(s.scheme(), rig::Scheme::kAuthored);
  ASSERT_EQ(s.weights().size(), s.rig().meshes.size());
  EXPECT_EQ(s.weights()[0].vertex_count(), s.rig().meshes[0].vertex_count());
  EXPECT_EQ(s.cache().sets().size(), 1u);
}

// A slow scheme chosen before a load (the editor's --scheme, or the last one shown) is computed
// on the worker after it, the file's weights shown meanwhile.
TEST(RigSessionWorker, ALoadWithASchemeForTheWorkerShowsTheFilesWeightsMeanwhile) {
  session::RigSession s;
  s.set_background_vertex_limit(0);
  s.set_scheme(rig::Scheme::kNearest);
  s.reset(synthetic(20000), session::RigSession::Compute::kAuto);
  EXPECT_EQ(s.scheme(), rig::Scheme::kAuthored);
  EXPECT_TRUE(s.computing());
  ASSERT_TRUE(poll_until_shown(&s));
  EXPECT_EQ(s.scheme(), rig::Scheme::kNearest);
}

// The command line's way: a progress that is cancelled before the computation keeps what is shown.
TEST(RigSessionWorker, AComputationCancelledByItsProgressKeepsTheWeightsShown) {
  session::RigSession s;
  s.reset(synthetic(2000));
  const session::WeightSet* authored = &s.weight_set();
  rig::SchemeProgress progress;
  progress.cancel();
  EXPECT_FALSE(s.set_scheme(rig::Scheme::kNearest, session::RigSession::Compute::kNow, &progress));
  EXPECT_EQ(s.scheme(), rig::Scheme::kAuthored);
  EXPECT_EQ(&s.weight_set(), authored);
  EXPECT_EQ(s.cached(rig::Scheme::kNearest), nullptr);
}

}  // namespace worker

// The lbs-dqs view: at each evaluated pose, per vertex the distance between the two methods'
// positions in percent of the height, none in the bind pose; the session's palette follows the
// chosen method.
TEST(RigSession, TheLbsDqsViewPaintsTheGapAtEachPose) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  session::RigSession s;
  s.reset(std::move(arm));
  s.set_skinning_method(rig::SkinningMethod::kDualQuaternion);
  EXPECT_EQ(s.palette().method(), rig::SkinningMethod::kDualQuaternion);
  EXPECT_EQ(s.palette().joint_count(), s.rig().skeleton.joint_count());
  s.set_view_mode(render::ViewMode::kSkinningGap);
  ASSERT_TRUE(s.evaluate(0.0f, false, true));
  EXPECT_LT(s.skinning_gap_max(), 1e-4f);
  const rig::Mesh& m = s.rig().meshes[0];
  const int joints = s.rig().skeleton.joint_count();
  float most = 0.0f;
  for (float share : {0.1f, 0.25f, 0.4f, 0.6f, 0.75f, 0.9f}) {
    const uint64_t before = s.colors_version();
    ASSERT_TRUE(s.evaluate(share * s.current_clip()->duration_s, false, false));
    EXPECT_GT(s.colors_version(), before);  // recoloured for the new pose
    // The same gap measured here from the pose.
    rig::SkinningPalette lbs, dqs;
    lbs.build(rig::SkinningMethod::kLinearBlend, s.pose().skinning().data(), joints);
    dqs.build(rig::SkinningMethod::kDualQuaternion, s.pose().skinning().data(), joints);
    std::vector<glm::vec3> a(m.vertex_count()), b(m.vertex_count());
    rig::skinning_method_info(lbs.method())
        .skin(lbs, s.packed()[0], m.positions.data(), nullptr, m.vertex_count(), a.data(), nullptr);
    rig::skinning_method_info(dqs.method())
        .skin(dqs, s.packed()[0], m.positions.data(), nullptr, m.vertex_count(), b.data(), nullptr);
    float largest = 0.0f;
    for (size_t v = 0; v < m.vertex_count(); ++v) largest = std::max(largest, glm::length(a[v] - b[v]));
    const float percent = static_cast<float>(100.0 * largest / rig::model_height(s.rig()));
    EXPECT_NEAR(s.skinning_gap_max(), percent, 1e-4f * percent + 1e-6f) << share;
    most = std::max(most, percent);
  }
  EXPECT_GT(most, 0.1f);  // the arm's clip bends and twists: the methods part somewhere
  s.set_view_mode(render::ViewMode::kShaded);
  EXPECT_EQ(s.skinning_gap_max(), 0.0f);
}
