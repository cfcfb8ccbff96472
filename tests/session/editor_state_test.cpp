// The editor's state logic without a window: loading, selection, scheme switching, picking and
// the inspector's derived data.

#include "session/editor_state.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "session/rig_source.h"

namespace {

void load(session::EditorState* s, const std::string& source) {
  session::apply_load_result(s, session::load_source(source), source);
}

// Switches the scheme as the editor does and, for a scheme the worker computes, polls once a
// "frame" until its weights are shown (at most 20 s).
void switch_and_wait(session::EditorState* s, rig::Scheme scheme) {
  session::switch_scheme(s, scheme);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (s->session.computing() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    session::poll_weights(s);
  }
}

TEST(EditorState, ALoadReplacesTheRigAndAFailedOneKeepsIt) {
  session::EditorState s;
  load(&s, "demo:arm");
  ASSERT_TRUE(s.session.loaded());
  EXPECT_TRUE(s.error.empty());
  // Only the scheme shown is computed at a load (issue 13 point 7): the others when asked for.
  EXPECT_NE(s.session.scheme_report(rig::Scheme::kAuthored), nullptr);
  EXPECT_EQ(s.session.scheme_report(rig::Scheme::kNearest), nullptr);
  EXPECT_EQ(s.session.cache().sets().size(), 1u);
  EXPECT_EQ(s.joint_rows.depths, (std::vector<int>{0, 1, 2, 3, 4}));
  session::select_joint(&s, 2);
  session::apply_load_result(&s, session::load_source("/nonexistent.fbx"), "/nonexistent.fbx");
  EXPECT_EQ(s.session.rig().source, "demo:arm");
  EXPECT_EQ(s.selected_joint(), 2);
  EXPECT_NE(s.error.find("no such file"), std::string::npos);
  session::apply_load_result(&s, session::load_source("demo:mannequin"), "demo:mannequin");
  EXPECT_EQ(s.session.rig().source, "demo:mannequin");
  EXPECT_EQ(s.selected_joint(), -1);
  EXPECT_TRUE(s.error.empty());
}

// The pose file's default name follows the model (set on each load); a demo's ':' becomes '_'.
TEST(EditorState, ThePoseFileIsNamedAfterTheModel) {
  EXPECT_EQ(session::pose_file_name("/usr/share/models/cesium_man.gltf"), "cesium_man.pose.json");
  EXPECT_EQ(session::pose_file_name("demo:arm"), "demo_arm.pose.json");
  EXPECT_EQ(session::pose_file_name("synthetic:50000x65"), "synthetic_50000x65.pose.json");
  EXPECT_EQ(session::pose_file_name(""), "pose.pose.json");
  session::EditorState s;
  load(&s, "demo:arm");
  EXPECT_EQ(s.pose_path, "demo_arm.pose.json");
  load(&s, "demo:mannequin");
  EXPECT_EQ(s.pose_path, "demo_mannequin.pose.json");
}

// The messages of a failed load: the reason whole, and "kept" only when a model is there to keep
// (the Scene panel says "No model loaded." itself when there is none).
TEST(EditorState, AFailedLoadSaysItKeptTheModelOnlyWhenThereIsOne) {
  session::EditorState s;
  session::apply_load_result(&s, session::load_source("/nonexistent/rig.fbx"), "/nonexistent/rig.fbx");
  EXPECT_FALSE(s.session.loaded());
  EXPECT_EQ(s.error, "cannot load '/nonexistent/rig.fbx': no such file");
  EXPECT_EQ(s.status, "");
  load(&s, "demo:arm");
  EXPECT_EQ(s.error, "");
  EXPECT_EQ(s.status, "loaded 'demo:arm'");
  session::apply_load_result(&s, session::load_source("synthetic:0x2"), "synthetic:0x2");
  EXPECT_TRUE(s.session.loaded());
  const std::string reason = "cannot load 'synthetic:0x2': a rig needs at least 1 vertex: synthetic:VERTICESxJOINTS";
  EXPECT_EQ(s.error.rfind(reason, 0), 0u) << s.error;
  EXPECT_EQ(s.status, "kept the current model, 'demo:arm'");
}

// A second load requested while one runs (a file dropped during a load) starts nothing, says so,
// and leaves both the current rig and the running load alone.
TEST(EditorState, ALoadRequestedDuringAnotherIsRefusedWithAMessage) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::request_load(&s, "synthetic:1000000x65");  // takes a while to build
  ASSERT_TRUE(s.loader.busy());
  session::request_load(&s, "demo:mannequin");
  EXPECT_NE(s.status.find("still loading (synthetic:1000000x65)"), std::string::npos) << s.status;
  EXPECT_EQ(s.session.rig().source, "demo:arm");
  std::optional<io::LoadResult> done;
  while (!(done = s.loader.poll())) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  session::apply_load_result(&s, std::move(*done), s.loader.source());
  EXPECT_GT(s.session.rig().vertex_count(), 900000u);
  session::request_load(&s, "demo:mannequin");  // idle again: starts
  EXPECT_TRUE(s.loader.busy());
  while (!(done = s.loader.poll())) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(done->ok());
}

TEST(EditorState, SwitchingSchemesRecomputesWeightsAndColoursAtOnce) {
  session::EditorState s;
  load(&s, "demo:arm");
  s.session.set_view_mode(render::ViewMode::kHeatmap);
  session::select_joint(&s, 1);
  const uint64_t weights = s.session.weights_version(), colors = s.session.colors_version();
  const std::vector<glm::u8vec4> authored_colors = s.session.colors()[0];
  session::switch_scheme(&s, rig::Scheme::kNearest);
  EXPECT_EQ(s.session.scheme(), rig::Scheme::kNearest);
  EXPECT_GT(s.session.weights_version(), weights);
  EXPECT_GT(s.session.colors_version(), colors);
  EXPECT_NE(s.session.colors()[0], authored_colors);  // the heatmap followed the switch
  EXPECT_NE(s.status.find("nearest weights computed in"), std::string::npos);
  for (const rig::PackedWeights& p : s.session.packed()) EXPECT_EQ(p.weights[0].y, 0.0f);  // one influence
}

// Back to the file's weights, the status says where they come from: nothing was computed, so no
// time is claimed (it said "authored weights computed in 0.009 ms"). Every computed row of the
// table still says how long it took.
TEST(EditorState, TheStatusClaimsAComputationOnlyForAComputedScheme) {
  session::EditorState s;
  load(&s, "demo:arm");
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    switch_and_wait(&s, scheme.id);
    if (scheme.work == rig::SchemeWork::kFile) {
      EXPECT_EQ(s.status, std::string(scheme.name) + " weights (from the file)");
    } else {
      EXPECT_EQ(s.status.rfind(std::string(scheme.name) + " weights computed in ", 0), 0u) << s.status;
      EXPECT_EQ(s.status.substr(s.status.size() - 3), " ms") << s.status;
    }
  }
}

// The per-joint weighted-vertex counts are, under every scheme of the table, exactly a
// brute-force count over the drawn weights (per joint, every vertex of every mesh with an
// influence of weight > 0 on it, once), and the deforming rows are exactly the joints with a
// count; a scheme switch and a candidates switch refresh them.
void expect_counts_match_brute_force(const session::EditorState& s, const std::string& what) {
  const rig::Rig& r = s.session.rig();
  const int joints = r.skeleton.joint_count();
  ASSERT_EQ(s.session.weighted_vertex_counts().size(), static_cast<size_t>(joints)) << what;
  std::vector<int> deforming;
  for (int j = 0; j < joints; ++j) {
    uint32_t expected = 0;
    for (const rig::VertexWeights& w : s.session.weights())
      for (size_t v = 0; v < w.vertex_count(); ++v) {
        bool on = false;
        for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
          on = on || (static_cast<int>(i->joint) == j && i->weight > 0.0f);
        expected += on ? 1 : 0;
      }
    EXPECT_EQ(s.session.weighted_vertex_counts()[static_cast<size_t>(j)], expected)
        << what << " joint " << r.skeleton.names[j];
    if (expected > 0) deforming.push_back(j);
  }
  EXPECT_EQ(s.deforming_rows.joints, deforming) << what;
}

TEST(EditorState, WeightedVertexCountsMatchABruteForceCountUnderEveryScheme) {
  std::vector<std::string> sources = {"demo:mannequin"};
  const std::string cesium = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (std::filesystem::exists(cesium)) sources.push_back(cesium);
  for (const std::string& source : sources) {
    session::EditorState s;
    load(&s, source);
    ASSERT_TRUE(s.error.empty()) << s.error;
    expect_counts_match_brute_force(s, source + " at load");
    for (const rig::Candidates candidates : {rig::Candidates::kBones, rig::Candidates::kAllJoints}) {
      session::switch_candidates(&s, candidates);
      for (const rig::SchemeInfo& scheme : rig::schemes()) {
        session::switch_scheme(&s, scheme.id);
        expect_counts_match_brute_force(s, source + " " + scheme.name);
      }
    }
  }
  if (!std::filesystem::exists(cesium)) GTEST_SKIP() << cesium << " is absent (demo:mannequin was checked)";
}

// The counts follow a switch: the arm's authored weights blend two joints per vertex, nearest
// gives each vertex one joint (so the counts sum to the vertex count), and switching back
// restores the authored counts.
TEST(EditorState, WeightedVertexCountsRefreshOnASchemeSwitch) {
  session::EditorState s;
  load(&s, "demo:arm");
  const std::vector<uint32_t> authored = s.session.weighted_vertex_counts();
  session::switch_scheme(&s, rig::Scheme::kNearest);
  const std::vector<uint32_t> nearest = s.session.weighted_vertex_counts();
  EXPECT_NE(nearest, authored);
  uint32_t total = 0;
  for (uint32_t c : nearest) total += c;
  EXPECT_EQ(total, s.session.rig().vertex_count());  // nearest: one joint per vertex
  session::switch_scheme(&s, rig::Scheme::kAuthored);
  EXPECT_EQ(s.session.weighted_vertex_counts(), authored);
}

TEST(EditorState, SelectionIsOneValueForEveryPanel) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::select_joint(&s, 3);
  EXPECT_EQ(s.selected_joint(), 3);
  session::select_joint(&s, 99);  // out of range clears
  EXPECT_EQ(s.selected_joint(), -1);
}

TEST(EditorState, PickedVertexShowsEverySchemeSideBySide) {
  session::EditorState s;
  load(&s, "demo:arm");
  // A vertex on the ring nearest x = 1.7: between the elbow (1) and the forearm (2).
  const rig::Mesh& m = s.session.rig().meshes[0];
  int vertex = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v)
    if (std::abs(m.positions[v].x - 1.7f) < std::abs(m.positions[static_cast<size_t>(vertex)].x - 1.7f))
      vertex = static_cast<int>(v);
  session::pick_vertex(&s, 0, vertex);
  ASSERT_EQ(s.picked.vertex, vertex);
  ASSERT_GE(s.picked.rows.size(), 2u);
  std::array<float, rig::kSchemeCount> sums{};
  for (const auto& row : s.picked.rows)
    for (size_t k = 0; k < rig::kSchemeCount; ++k) sums[k] += row.weight[k];
  // Every scheme the pick knows (the file's, each per-vertex one, a solve's when current) sums to 1.
  for (size_t k = 0; k < rig::kSchemeCount; ++k) {
    const bool solve = rig::schemes()[k].work == rig::SchemeWork::kGlobalSolve;
    EXPECT_EQ(s.picked.known[k], !solve) << rig::schemes()[k].name;
    if (s.picked.known[k]) {
      EXPECT_NEAR(sums[k], 1.0f, 1e-5f) << rig::schemes()[k].name;
    }
  }
  EXPECT_LE(s.picked.rows[0].distance, s.picked.rows[1].distance);  // nearest joint first
  EXPECT_EQ(s.picked.rows[0].joint, 2u);
  EXPECT_TRUE(s.picked.rows[0].has[static_cast<int>(rig::Scheme::kNearest)]);
  session::pick_vertex(&s, 5, 0);  // a mesh that does not exist clears the pick
  EXPECT_EQ(s.picked.mesh, -1);
}

// With every row of the scheme table current in turn, a picked vertex shows every scheme it can
// know (a global solve once computed: current or in the cache), and the current scheme's column
// is exactly the weights the session draws with.
TEST(EditorState, APickShowsEverySchemeOfTheTableAndTheCurrentOneAsDrawn) {
  session::EditorState s;
  load(&s, "demo:mannequin");
  const rig::Mesh& m = s.session.rig().meshes[0];
  for (const rig::SchemeInfo& current : rig::schemes()) {
    switch_and_wait(&s, current.id);
    ASSERT_EQ(s.session.scheme(), current.id);
    for (size_t v = 0; v < m.vertex_count(); v += m.vertex_count() / 7) {
      session::pick_vertex(&s, 0, static_cast<int>(v));
      for (const rig::SchemeInfo& row : rig::schemes())
        EXPECT_EQ(s.picked.known[static_cast<size_t>(row.id)], row.work != rig::SchemeWork::kGlobalSolve ||
                                                                   row.id == current.id ||
                                                                   s.session.cached(row.id) != nullptr)
            << row.name;
      // The drawn weights summed per joint (a file may list a joint twice for one vertex).
      const rig::VertexWeights& drawn = s.session.weights()[0];
      std::map<uint32_t, float> expected;
      for (const rig::Influence* i = drawn.begin(v); i != drawn.end(v); ++i) expected[i->joint] += i->weight;
      const size_t k = static_cast<size_t>(current.id);
      std::map<uint32_t, float> shown;
      for (const auto& r : s.picked.rows)
        if (r.has[k]) shown[r.joint] = r.weight[k];
      ASSERT_EQ(shown.size(), expected.size()) << current.name << " vertex " << v;
      for (const auto& [joint, weight] : expected) EXPECT_FLOAT_EQ(shown[joint], weight) << current.name << " " << v;
    }
  }
}

bool same_rows(const session::PickedVertex& a, const session::PickedVertex& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (size_t k = 0; k < rig::kSchemeCount; ++k)
      if (a.rows[i].joint != b.rows[i].joint || a.rows[i].weight[k] != b.rows[i].weight[k] ||
          a.rows[i].has[k] != b.rows[i].has[k])
        return false;
  return true;
}

// Toggling the candidate joints refreshes the picked vertex's weights at once (the Vertex panel
// showed the old ones until the next pick): on CesiumMan, whose skeleton has joints that are not
// bones, a vertex near such a joint changes its computed weights, and the toggled state equals a
// fresh pick.
TEST(EditorState, TogglingTheCandidatesRefreshesThePickedVertex) {
  const std::string model = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is absent";
  session::EditorState s;
  load(&s, model);
  ASSERT_TRUE(s.status.find("cannot") == std::string::npos) << s.status;
  const rig::Rig& r = s.session.rig();
  const rig::Mesh& m = r.meshes[0];
  const std::vector<glm::vec3> joints = rig::bind_joint_positions(r.skeleton);
  bool checked = false;
  for (size_t j = 0; j < joints.size() && !checked; ++j) {
    if (r.skeleton.flags[j] & rig::kJointIsBone) continue;
    int vertex = 0;  // the vertex nearest this non-bone joint
    for (size_t v = 0; v < m.vertex_count(); ++v)
      if (glm::distance(m.positions[v], joints[j]) < glm::distance(m.positions[static_cast<size_t>(vertex)], joints[j]))
        vertex = static_cast<int>(v);
    session::switch_candidates(&s, rig::Candidates::kBones);
    session::pick_vertex(&s, 0, vertex);
    const session::PickedVertex with_bones = s.picked;
    session::switch_candidates(&s, rig::Candidates::kAllJoints);
    const session::PickedVertex toggled = s.picked;
    if (same_rows(with_bones, toggled)) continue;  // this joint changes nothing here: try another
    session::pick_vertex(&s, 0, vertex);
    EXPECT_TRUE(same_rows(toggled, s.picked)) << "vertex " << vertex;
    checked = true;
  }
  EXPECT_TRUE(checked) << "no vertex near a non-bone joint changed its weights with the candidates";
}

TEST(EditorState, KeyTimesAndCurvesFollowTheSelection) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::selected_key_times(s, &s.key_times);
  EXPECT_TRUE(s.key_times.empty());
  session::select_joint(&s, 1);
  session::selected_key_times(s, &s.key_times);
  EXPECT_EQ(s.key_times.size(), 61u);  // 2 s at 30 keys per second
  session::refresh_curves(&s);
  ASSERT_EQ(s.curves.size(), static_cast<size_t>(9 * session::EditorState::kCurveSamples));
  // The elbow bends about Z: its rotation curve varies, its translation does not.
  const int n = session::EditorState::kCurveSamples;
  const auto [zmin, zmax] = std::minmax_element(s.curves.begin() + 5 * n, s.curves.begin() + 6 * n);
  EXPECT_GT(*zmax - *zmin, 30.0f);
  const auto [xmin, xmax] = std::minmax_element(s.curves.begin(), s.curves.begin() + n);
  EXPECT_NEAR(*xmax - *xmin, 0.0f, 1e-6f);
}

// A joint turning from 170 to 190 degrees about Z: its Euler Z curve runs on through 180
// instead of jumping from +180 to -180 (which drew a vertical line across the plot).
TEST(EditorState, TheRotationCurveIsContinuousAcrossHalfATurn) {
  io::LoadResult arm = session::load_source("demo:arm");
  ASSERT_TRUE(arm.ok());
  rig::Clip& clip = arm.rig->clips[0];
  const rig::Track& track = clip.joints[1].rotation;
  ASSERT_GT(track.count, 1u);
  ASSERT_FALSE(track.constant);  // one value per key to change
  for (uint32_t k = 0; k < track.count; ++k) {
    const float degrees = 170.0f + 20.0f * static_cast<float>(k) / static_cast<float>(track.count - 1);
    clip.rotation_values[track.value_index(k)] = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
  }
  session::EditorState s;
  session::apply_load_result(&s, std::move(arm), "demo:arm");
  session::select_joint(&s, 1);
  session::refresh_curves(&s);
  const int n = session::EditorState::kCurveSamples;
  const float* z = s.curves.data() + 5 * n;
  EXPECT_NEAR(z[0], 170.0f, 0.01f);
  EXPECT_NEAR(z[n - 1], 190.0f, 0.01f);
  for (int i = 1; i < n; ++i) EXPECT_LT(std::fabs(z[i] - z[i - 1]), 1.0f) << i;
}

}  // namespace

namespace clips {

// Choosing a clip (the Timeline's list) rewinds playback and refreshes the selected joint's key
// times and curves at once, not on the panels' next lazy refresh; no clip clears them.
TEST(EditorState, SwitchingTheClipRefreshesPlaybackKeysAndCurves) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::select_joint(&s, 2);
  s.playback.set_time(0.5f, s.session.current_clip()->duration_s);
  session::switch_clip(&s, -1);
  EXPECT_EQ(s.session.clip(), -1);
  EXPECT_EQ(s.playback.time_s(), 0.0f);
  EXPECT_TRUE(s.key_times.empty());
  EXPECT_EQ(s.key_times_clip, -1);
  EXPECT_EQ(s.curves_clip, -1);
  session::switch_clip(&s, 0);
  EXPECT_EQ(s.session.clip(), 0);
  EXPECT_EQ(s.key_times_clip, 0);
  EXPECT_EQ(s.curves_clip, 0);
  std::vector<float> expected;
  session::selected_key_times(s, &expected);
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(s.key_times, expected);
  EXPECT_TRUE(s.session.evaluate(0.1f, true, false));
}

}  // namespace clips

namespace channel_keys {

std::vector<float> as_vector(const session::KeyTimes& k) {
  return k.count ? std::vector<float>(k.times_s, k.times_s + k.count) : std::vector<float>();
}

// Each channel's keys of the selected joint, together, are the joint's key times (the Timeline's
// ticks); a channel without keys, no selection and no clip give none.
TEST(EditorState, ChannelKeyTimesAreTheSelectedJointsKeysPerChannel) {
  const std::string model = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  std::vector<std::string> sources = {"demo:arm"};
  if (std::filesystem::exists(model)) sources.push_back(model);
  for (const std::string& source : sources) {
    SCOPED_TRACE(source);
    session::EditorState s;
    load(&s, source);
    ASSERT_TRUE(s.session.loaded());
    for (int c = 0; c < rig::kChannelCount; ++c) EXPECT_EQ(session::channel_key_times(s, rig::Channel(c)).count, 0);
    bool some_channel_keyed = false;
    for (int j = 0; j < s.session.rig().skeleton.joint_count(); ++j) {
      session::select_joint(&s, j);
      std::vector<float> together;
      for (int c = 0; c < rig::kChannelCount; ++c) {
        const std::vector<float> keys = as_vector(session::channel_key_times(s, rig::Channel(c)));
        EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
        some_channel_keyed |= !keys.empty();
        together.insert(together.end(), keys.begin(), keys.end());
      }
      std::sort(together.begin(), together.end());
      together.erase(std::unique(together.begin(), together.end()), together.end());
      std::vector<float> expected;
      session::selected_key_times(s, &expected);
      EXPECT_EQ(together, expected) << "joint " << j;
    }
    EXPECT_TRUE(some_channel_keyed);
    session::switch_clip(&s, -1);
    for (int c = 0; c < rig::kChannelCount; ++c) EXPECT_EQ(session::channel_key_times(s, rig::Channel(c)).count, 0);
  }
  // The arm's elbow turns: its rotation has keys, its translation and scale rest.
  session::EditorState arm;
  load(&arm, "demo:arm");
  session::select_joint(&arm, 1);
  EXPECT_GT(session::channel_key_times(arm, rig::Channel::kRotation).count, 2);
  EXPECT_EQ(session::channel_key_times(arm, rig::Channel::kTranslation).count, 0);
  EXPECT_EQ(session::channel_key_times(arm, rig::Channel::kScale).count, 0);
}

// A click on a key marker: the time becomes the key's and playback pauses; a key that is not
// there changes nothing.
TEST(EditorState, JumpingToAChannelKeySetsItsTimeAndPauses) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::select_joint(&s, 1);
  const session::KeyTimes keys = session::channel_key_times(s, rig::Channel::kRotation);
  ASSERT_GT(keys.count, 10);
  s.playback.set_playing(true);
  s.playback.update(0.3f, s.session.current_clip()->duration_s);
  session::jump_to_channel_key(&s, rig::Channel::kRotation, 7);
  EXPECT_EQ(s.playback.time_s(), keys.times_s[7]);
  EXPECT_GT(s.playback.time_s(), 0.0f);
  EXPECT_FALSE(s.playback.playing());
  s.playback.set_playing(true);
  for (int bad : {-1, keys.count}) {
    session::jump_to_channel_key(&s, rig::Channel::kRotation, bad);
    EXPECT_EQ(s.playback.time_s(), keys.times_s[7]) << bad;
    EXPECT_TRUE(s.playback.playing()) << bad;
  }
  session::jump_to_channel_key(&s, rig::Channel::kTranslation, 0);  // the elbow's translation rests
  EXPECT_TRUE(s.playback.playing());
  session::select_joint(&s, -1);
  session::jump_to_channel_key(&s, rig::Channel::kRotation, 3);
  EXPECT_EQ(s.playback.time_s(), keys.times_s[7]);
}

}  // namespace channel_keys

namespace worker {

// Issue 13 point 7 in the editor's state: a switch that goes to the worker says so, the frame's
// poll shows the weights and refreshes what derives from them, and cancel keeps what was shown.
bool poll_until(session::EditorState* s, double seconds = 20.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (s->session.computing() && std::chrono::steady_clock::now() < end) {
    session::poll_weights(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return !s->session.computing();
}

TEST(EditorState, AWorkerSwitchSaysItComputesAndThePollShowsTheWeights) {
  session::EditorState s;
  s.session.set_background_vertex_limit(0);
  load(&s, "synthetic:20000x30");
  const std::vector<uint32_t> authored = s.session.weighted_vertex_counts();
  session::switch_scheme(&s, rig::Scheme::kNearest);
  EXPECT_EQ(s.status, "computing nearest weights");
  EXPECT_EQ(s.session.scheme(), rig::Scheme::kAuthored);
  EXPECT_EQ(s.last_computed, rig::Scheme::kNearest);
  ASSERT_TRUE(poll_until(&s));
  EXPECT_EQ(s.session.scheme(), rig::Scheme::kNearest);
  EXPECT_EQ(s.status.rfind("nearest weights computed in ", 0), 0u) << s.status;
  EXPECT_NE(s.session.weighted_vertex_counts(), authored);
  size_t rows = 0;
  for (uint32_t c : s.session.weighted_vertex_counts()) rows += c > 0 ? 1 : 0;
  EXPECT_EQ(s.deforming_rows.joints.size(), rows);  // refreshed from the new counts
}

TEST(EditorState, AWorkerCancelKeepsTheWeightsShownAndSaysSo) {
  session::EditorState s;
  s.session.set_background_vertex_limit(0);
  load(&s, "synthetic:20000x30");
  session::switch_scheme(&s, rig::Scheme::kTwoSegment);
  ASSERT_TRUE(s.session.computing());
  session::cancel_weights(&s);
  EXPECT_EQ(s.status, "cancelled the two-segment weights; showing authored");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  session::poll_weights(&s);
  EXPECT_EQ(s.session.scheme(), rig::Scheme::kAuthored);
  session::cancel_weights(&s);  // nothing pending: nothing happens
  EXPECT_EQ(s.status, "cancelled the two-segment weights; showing authored");
}

}  // namespace worker
