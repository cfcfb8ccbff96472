// Export gives back what it was given (issue 10, point 6): every model that loads (the demo
// rigs, synthetic rigs, ../shared/models and every skinned file of assimp-testmodels) goes out as
// glb, gltf, dae, fbx and assbin and is read back by rigscope's loader, which must give the same
// joints (by name, in the same tree), the same clips with the same durations (1e-6 s) and the
// same posed vertices at five times per clip (1e-4 of the model's bounding-box diagonal); see
// rig_compare.h for how the rigs are matched. One test case per model and format, so that ctest
// runs them in parallel.
//
// What Assimp 5.2.5 does to the files, and how each case allows for it:
// - its glTF writer joins identical vertices (aiProcess_JoinIdenticalVertices is enforced for
//   glb2 and gltf2) and its Collada and FBX readers give every triangle corner its own vertex:
//   vertices are compared through the triangles, which keep their order;
// - its glTF writer holds 4 influences per vertex (one JOINTS_0/WEIGHTS_0 set): the export keeps
//   the 4 largest and glTF cases pose the original with the same cut;
// - its scene binds bones and channels to nodes by name, so joint names that are empty or taken
//   are made unique on export (io::export_names). Only assbin carries the joint's own name back
//   (as node metadata, which its writer and reader keep). Assimp's glTF, Collada and FBX writers
//   drop node metadata, and a file holding a repeated name twice could not be read back bound
//   right anyway: those writers find a bone's node by its name, and their readers name bones and
//   channels after their nodes' names. So there the read-back joint has its exported name, and
//   that is the name it is matched by (with its parent, see rig_compare.h).
// A model file that is absent skips; one that is present but does not load fails.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <gtest/gtest.h>

#include "io/export.h"
#include "io/export_names.h"
#include "io/load.h"
#include "io/rig_compare.h"
#include "rig/demo_rig.h"
#include "rig/synthetic_rig.h"

namespace {

struct Model {
  std::string label;   // test-name-safe
  std::string source;  // a path, "demo:NAME" or "synthetic:VERTICESxJOINTS"
};

void PrintTo(const Model& m, std::ostream* os) {
  *os << m.label;
}

std::vector<Model> models() {
  const std::string a = std::string(RIGSCOPE_ASSIMP_MODELS) + "/";
  const std::string s = std::string(RIGSCOPE_SHARED_MODELS) + "/";
  const std::string hl1 = a + "MDL/MDL (HL1)/";
  return {
      {"demo_arm", "demo:arm"},
      {"demo_mannequin", "demo:mannequin"},
      {"demo_tentacle", "demo:tentacle"},
      {"synthetic_2000x20", "synthetic:2000x20"},
      {"synthetic_1000x65", "synthetic:1000x65"},
      {"shared_cesium_man", s + "cesium_man.gltf"},
      {"shared_rigged_simple", s + "rigged_simple.gltf"},
      {"shared_interpolation_test", s + "interpolation_test.gltf"},  // no bones: meshes bound rigidly
      // Every assimp-testmodels file that loads with bones: a sweep of `rigscope inspect --json`
      // over /usr/share/assimp/models (tests/robustness/file_sweep.py walks it the same way),
      // keeping files whose meshes have any. Those marked "skeleton mesh" have no mesh of their
      // own: Assimp invents one of pyramids, one bone per node (docs: FACTS.md).
      {"ASE_ThreeCubesGreen_UTF16BE", a + "ASE/ThreeCubesGreen_UTF16BE.ASE"},  // skeleton mesh
      {"ASE_ThreeCubesGreen_UTF16LE", a + "ASE/ThreeCubesGreen_UTF16LE.ASE"},  // skeleton mesh
      {"BVH_01_01", a + "BVH/01_01.bvh"},                                      // skeleton mesh
      {"BVH_01_03", a + "BVH/01_03.bvh"},                                      // skeleton mesh
      {"BVH_Boxing_Toes", a + "BVH/Boxing_Toes.bvh"},                          // skeleton mesh
      {"CSM_ThomasFechten", a + "CSM/ThomasFechten.csm"},                      // skeleton mesh
      {"Collada_box_nested_animation", a + "Collada/box_nested_animation.dae"},
      {"Collada_cameras", a + "Collada/cameras.dae"},  // skeleton mesh
      {"Collada_lights", a + "Collada/lights.dae"},    // skeleton mesh
      {"FBX_animation_with_skeleton", a + "FBX/animation_with_skeleton.fbx"},
      {"FBX_huesitos", a + "FBX/huesitos.fbx"},
      {"MD5_SimpleCube", a + "MD5/SimpleCube.md5mesh"},
      {"MDL_HL1_alpha_test", hl1 + "alpha_test.mdl"},
      {"MDL_HL1_blend_additive", hl1 + "blend_additive.mdl"},
      {"MDL_HL1_chrome_sphere", hl1 + "chrome_sphere.mdl"},
      {"MDL_HL1_duplicate_bodyparts", hl1 + "duplicate_bodyparts.mdl"},
      {"MDL_HL1_duplicate_sequence_groups", hl1 + "duplicate_sequence_groups/duplicate_sequence_groups.mdl"},
      {"MDL_HL1_duplicate_sequences", hl1 + "duplicate_sequences.mdl"},
      {"MDL_HL1_duplicate_submodels", hl1 + "duplicate_submodels.mdl"},
      {"MDL_HL1_man", hl1 + "man.mdl"},
      {"MDL_HL1_sequence_transitions", hl1 + "sequence_transitions.mdl"},
      {"MDL_HL1_unnamed_bodyparts", hl1 + "unnamed_bodyparts.mdl"},
      {"MDL_HL1_unnamed_bones", hl1 + "unnamed_bones.mdl"},
      {"MDL_HL1_unnamed_sequence_groups", hl1 + "unnamed_sequence_groups/unnamed_sequence_groups.mdl"},
      {"MDL_HL1_unnamed_sequences", hl1 + "unnamed_sequences.mdl"},
      {"SMD_WusonSMD", a + "SMD/WusonSMD.smd"},
      {"SMD_holy_grailref", a + "SMD/holy_grailref.smd"},
      {"SMD_triangle", a + "SMD/triangle.smd"},
      {"X_BCN_Epileptic", a + "X/BCN_Epileptic.X"},
      {"X_Testwuson", a + "X/Testwuson.X"},
      {"X_anim_test", a + "X/anim_test.x"},
      {"X_test_cube_binary", a + "X/test_cube_binary.x"},
      {"X_test_cube_compressed", a + "X/test_cube_compressed.x"},
      {"X_test_cube_text", a + "X/test_cube_text.x"},
      {"glTF2_simple_skin", a + "glTF2/simple_skin/simple_skin.gltf"},
  };
}

// What a format keeps, as the header of this file explains.
struct Format {
  const char* extension;
  io::IdRules rules;
  bool own_names_come_back;
  int max_influences;  // 0: all
};

const Format kFormats[] = {
    {"glb", io::IdRules::kGltf, false, 4},    {"gltf", io::IdRules::kGltf, false, 4},
    {"dae", io::IdRules::kCollada, false, 0}, {"fbx", io::IdRules::kPlain, false, 0},
    {"assbin", io::IdRules::kPlain, true, 0},
};

void PrintTo(const Format& f, std::ostream* os) {
  *os << f.extension;
}

// Builds or loads the model. Returns false (and says why in `*why`) when it is absent.
bool load_model(const Model& m, rig::Rig* out, std::string* why, bool* absent) {
  *absent = false;
  if (m.source.rfind("demo:", 0) == 0) {
    if (rig::make_demo_rig(m.source.substr(5), out)) return true;
    *why = "no demo rig " + m.source;
    return false;
  }
  if (m.source.rfind("synthetic:", 0) == 0) {
    rig::SyntheticRigSpec spec;
    const std::string size = m.source.substr(10);
    spec.vertices = std::stoul(size.substr(0, size.find('x')));
    spec.joints = std::stoi(size.substr(size.find('x') + 1));
    *out = rig::make_synthetic_rig(spec);
    return true;
  }
  if (!std::filesystem::is_regular_file(m.source)) {
    *absent = true;
    *why = m.source + " is not available";
    return false;
  }
  io::LoadResult loaded = io::load_rig(m.source);
  if (!loaded.ok()) {
    *why = m.source + " does not load: " + loaded.error;
    return false;
  }
  *out = std::move(*loaded.rig);
  return true;
}

class ExportRoundTrip : public ::testing::TestWithParam<std::tuple<Model, Format>> {};

TEST_P(ExportRoundTrip, ReadBackRigMatches) {
  const auto& [model, format] = GetParam();
  rig::Rig original;
  std::string why;
  bool absent = false;
  if (!load_model(model, &original, &why, &absent)) {
    if (absent) GTEST_SKIP() << why;
    FAIL() << why;
  }
  const std::string dir = testing::TempDir() + "/rigscope_round_trip_" + std::to_string(getpid()) + "_" + model.label +
                          "_" + format.extension;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/model." + format.extension;
  std::vector<io::ExportedFile> files;
  ASSERT_EQ(io::export_rig(original, path, io::export_format_for(path), &files), "");
  for (const io::ExportedFile& f : files) std::ofstream(f.path, std::ios::binary) << f.bytes;
  const io::LoadResult loaded = io::load_rig(path);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.error;

  rig_compare::Expectations expect;
  const io::ExportNames names = io::export_names(original, format.rules);
  expect.joint_names = format.own_names_come_back ? original.skeleton.names : names.joints;
  expect.max_influences = format.max_influences;
  const rig_compare::Result r = rig_compare::compare(original, *loaded.rig, expect);
  EXPECT_EQ(r.problem, "");
  // The margins, for the XML report (--gtest_output=xml).
  std::ostringstream vertex, duration;
  vertex << std::setprecision(3) << r.worst_vertex;
  duration << std::setprecision(3) << r.worst_duration_s;
  RecordProperty("worst_vertex_share_of_diagonal", vertex.str());
  RecordProperty("worst_duration_s", duration.str());
}

INSTANTIATE_TEST_SUITE_P(Models, ExportRoundTrip,
                         ::testing::Combine(::testing::ValuesIn(models()), ::testing::ValuesIn(kFormats)),
                         [](const auto& p) {
                           return std::get<0>(p.param).label + "_" + std::get<1>(p.param).extension;
                         });

}  // namespace
