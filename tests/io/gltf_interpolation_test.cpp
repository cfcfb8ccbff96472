// glTF STEP and CUBICSPLINE samplers survive the load: the modes and tangents Assimp drops are
// restored from the file, and sampling follows them.

#include "io/gltf_interpolation.h"

#include <gtest/gtest.h>

#include "io/gltf_samplers.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/sampler.h"

namespace {

const std::string kInterpolationTest = std::string(RIGSCOPE_SHARED_MODELS) + "/interpolation_test.gltf";

struct Loaded {
  rig::Rig rig;
  std::vector<io::detail::GltfAnimationModes> modes;
};

// Loads `path` and reads its sampler modes; returns an empty string, or why either failed.
std::string load(const std::string& path, Loaded* out) {
  io::LoadResult r = io::load_rig(path);
  if (!r.ok()) return "does not load: " + r.error;
  std::string error;
  if (!io::detail::read_gltf_sampler_modes(path, &out->modes, &error)) return "sampler modes unread: " + error;
  out->rig = std::move(*r.rig);
  return {};
}

const rig::Track& track_of(const rig::Clip& clip, int joint, char path) {
  const rig::JointChannels& j = clip.joints[static_cast<size_t>(joint)];
  return path == 't' ? j.translation : path == 'r' ? j.rotation : j.scale;
}

TEST(GltfInterpolation, EveryChannelCarriesTheFilesMode) {
  if (!test_models::available(kInterpolationTest)) GTEST_SKIP() << kInterpolationTest << " is not available";
  Loaded l;
  ASSERT_EQ(load(kInterpolationTest, &l), "") << kInterpolationTest;
  ASSERT_EQ(l.modes.size(), l.rig.clips.size());
  int step = 0, cubic = 0;
  for (size_t c = 0; c < l.modes.size(); ++c) {
    for (const auto& m : l.modes[c].channels) {
      const int j = rig::find_joint(l.rig.skeleton, m.node_name);
      ASSERT_GE(j, 0) << m.node_name;
      EXPECT_EQ(track_of(l.rig.clips[c], j, m.path).interpolation, m.interpolation)
          << "clip '" << l.rig.clips[c].name << "' node " << m.node_name << " path " << m.path;
      step += m.interpolation == rig::Interpolation::kStep;
      cubic += m.interpolation == rig::Interpolation::kCubicSpline;
    }
  }
  EXPECT_GT(step, 0);
  EXPECT_GT(cubic, 0);
  EXPECT_EQ(rig::count_code(l.rig.warnings, "clip.interpolation"), 1);
  EXPECT_EQ(rig::count_code(l.rig.warnings, "gltf.modes"), 0);
}

// Hermite basis of the glTF 2.0 spec, Appendix C, written again here.
float hermite(float p0, float m0, float p1, float m1, float s) {
  return (2 * s * s * s - 3 * s * s + 1) * p0 + (s * s * s - 2 * s * s + s) * m0 + (-2 * s * s * s + 3 * s * s) * p1 +
         (s * s * s - s * s) * m1;
}

TEST(GltfInterpolation, SamplingFollowsStepAndCubicSpline) {
  if (!test_models::available(kInterpolationTest)) GTEST_SKIP() << kInterpolationTest << " is not available";
  Loaded l;
  ASSERT_EQ(load(kInterpolationTest, &l), "") << kInterpolationTest;
  int checked_step = 0, checked_cubic = 0;
  for (size_t c = 0; c < l.modes.size(); ++c) {
    const rig::Clip& clip = l.rig.clips[c];
    for (const auto& m : l.modes[c].channels) {
      if (m.path != 't' || m.interpolation == rig::Interpolation::kLinear) continue;
      const int j = rig::find_joint(l.rig.skeleton, m.node_name);
      const rig::Track& t = track_of(clip, j, 't');
      ASSERT_GE(t.count, 2u);
      const float t0 = clip.times_s(t)[0], t1 = clip.times_s(t)[1];
      const glm::vec3 p0 = clip.translation_values[t.value_index(0)], p1 = clip.translation_values[t.value_index(1)];
      const float at = t0 + 0.25f * (t1 - t0);
      const rig::ChannelProbe probe = rig::probe_joint(clip, l.rig.skeleton, j, at).translation;
      if (m.interpolation == rig::Interpolation::kStep) {
        EXPECT_EQ(probe.method, rig::SampleMethod::kStep);
        EXPECT_EQ(glm::vec3(probe.result), p0);
        ++checked_step;
      } else {
        EXPECT_EQ(probe.method, rig::SampleMethod::kCubicSpline);
        const float dt = t1 - t0;
        for (int k = 0; k < 3; ++k) {
          const float expected = hermite(p0[k], m.out_tangents[0][k] * dt, p1[k], m.in_tangents[1][k] * dt, 0.25f);
          EXPECT_NEAR(probe.result[k], expected, 1e-5f) << "component " << k;
        }
        // With the file's tangents this is not the straight line linear sampling would draw.
        if (p0 != p1) {
          EXPECT_GT(glm::length(glm::vec3(probe.result) - (p0 + 0.25f * (p1 - p0))), 1e-3f);
        }
        ++checked_cubic;
      }
    }
  }
  EXPECT_EQ(checked_step, 1);
  EXPECT_EQ(checked_cubic, 1);
}

TEST(GltfInterpolation, LinearFilesStayLinearWithoutANote) {
  const std::string path = std::string(RIGSCOPE_ASSIMP_MODELS) + "/glTF2/simple_skin/simple_skin.gltf";
  if (!test_models::available(path)) GTEST_SKIP() << path << " is not available";
  const io::LoadResult r = io::load_rig(path);
  ASSERT_TRUE(r.ok()) << path << ": " << r.error;
  EXPECT_EQ(rig::count_code(r.rig->warnings, "clip.interpolation"), 0);
  EXPECT_EQ(rig::count_code(r.rig->warnings, "gltf.modes"), 0);
  for (const rig::JointChannels& j : r.rig->clips[0].joints)
    EXPECT_EQ(j.rotation.interpolation, rig::Interpolation::kLinear);
}

TEST(GltfInterpolation, RecognisesGltfFiles) {
  EXPECT_TRUE(io::detail::looks_like_gltf("a/b/Model.GLTF"));
  EXPECT_TRUE(io::detail::looks_like_gltf("x.glb"));
  EXPECT_FALSE(io::detail::looks_like_gltf("/nonexistent/file.fbx"));
}

}  // namespace
