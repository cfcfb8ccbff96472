// `rigscope export --scheme` (issue 14 point 2): the model written with a computed scheme's
// weights in place of the file's, round-tripped: importing the export gives those weights (cut to
// the format's 4 per vertex, renormalised) within 1e-5, and the same posed vertices at five times
// per clip within 1e-4 of the model's size.

#include <unistd.h>

#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "app/run_cli.h"
#include "io/load.h"
#include "io/rig_compare.h"
#include "io/test_models.h"
#include "rig/schemes.h"
#include "session/rig_source.h"

namespace {

// Per joint name, the weights of vertex v (joints listed twice summed).
std::map<std::string, float> by_name(const rig::Rig& r, const rig::VertexWeights& w, size_t v) {
  std::map<std::string, float> out;
  for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) out[r.skeleton.names[i->joint]] += i->weight;
  return out;
}

// Exports `source` with `scheme`'s weights as `extension` and reads it back. glTF holds 4
// influences (the scheme's default cap too); Collada and FBX hold every one; joints are matched
// by the names the export gives them (io::export_names: unchanged for the demo rigs' and
// CesiumMan's names in every format here).
void round_trip(const std::string& source, rig::Scheme scheme, const std::string& extension = "glb") {
  SCOPED_TRACE(extension);
  const std::string dir = testing::TempDir() + "/rigscope_export_scheme_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/model." + extension;
  const cli::Outcome r =
      cli::rigscope("export " + cli::quote(source) + " --scheme " + rig::to_string(scheme) + " -o " + cli::quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::LoadResult original = session::load_source(source);
  ASSERT_TRUE(original.ok()) << original.error;
  const io::LoadResult back = io::load_rig(out);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(back.ok()) << back.error;

  // The original as the export should hold it: the scheme's weights, cut to 4.
  rig::Rig expected = *original.rig;
  const rig::CandidateSet candidates = rig::make_candidates(expected.skeleton, rig::Candidates::kBones);
  for (rig::Mesh& m : expected.meshes)
    m.authored = rig::keep_largest_influences(rig::compute_weights(scheme, m, candidates), 4);
  ASSERT_EQ(back.rig->meshes.size(), expected.meshes.size());
  for (size_t m = 0; m < expected.meshes.size(); ++m) {
    const rig::Mesh &a = expected.meshes[m], &b = back.rig->meshes[m];
    ASSERT_EQ(a.indices.size(), b.indices.size()) << m;
    // Corner k of one triangle list is corner k of the other (glTF's writer merges vertices).
    for (size_t k = 0; k < a.indices.size(); ++k) {
      const auto wa = by_name(expected, a.authored, a.indices[k]);
      const auto wb = by_name(*back.rig, b.authored, b.indices[k]);
      ASSERT_EQ(wa.size(), wb.size()) << "corner " << k;
      for (const auto& [joint, weight] : wa) {
        ASSERT_EQ(wb.count(joint), 1u) << joint;
        ASSERT_NEAR(wb.at(joint), weight, 1e-5f) << "corner " << k << " joint " << joint;
      }
    }
  }
  rig_compare::Expectations expect;
  expect.joint_names = expected.skeleton.names;
  expect.max_influences = 4;
  const rig_compare::Result compared = rig_compare::compare(expected, *back.rig, expect);
  EXPECT_EQ(compared.problem, "") << source;
  EXPECT_GT(compared.poses_compared, 0);
}

TEST(ExportScheme, TheMannequinWithHeatWeightsComesBackWithThem) {
  round_trip("demo:mannequin", rig::Scheme::kHeat);
}

// Issue 14 point 2 names four formats: the same round trip through each of the others.
TEST(ExportScheme, TheArmWithTwoSegmentWeightsComesBackFromGltfColladaAndFbx) {
  for (const char* extension : {"gltf", "dae", "fbx"}) round_trip("demo:arm", rig::Scheme::kTwoSegment, extension);
}

TEST(ExportScheme, CesiumManWithSegmentWeightsComesBackWithThem) {
  const std::string path = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  if (!test_models::available(path)) GTEST_SKIP() << path << " is absent";
  round_trip(path, rig::Scheme::kTwoSegment);
}

}  // namespace

namespace {

// Heat with up to 6 influences, written to glTF's 4: the export says how many vertices lost some
// (after the write, as notes on stderr), and exits 0.
TEST(ExportScheme, TheCountOfVerticesThatLostAnInfluenceIsPrinted) {
  const std::string out = testing::TempDir() + "/rigscope_export_cut_" + std::to_string(getpid()) + ".glb";
  const cli::Outcome r = cli::rigscope("export demo:mannequin --scheme heat --max-influences 6 -o " + cli::quote(out));
  std::filesystem::remove(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("vertices have more than 4 influences, the most 'glb2' holds"), std::string::npos) << r.err;
}

}  // namespace
