// The rigscope executable run as a user would: exit codes, messages, and counts that agree with
// Assimp's own command-line tool.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "app/address_sanitizer.h"
#include "app/run_cli.h"
#include "io/test_models.h"
#include "render/view_modes.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"

namespace {

using namespace cli;

// Reads "Meshes: N" and "Animations: N" from `assimp info FILE -r`.
bool assimp_info_counts(const std::string& path, int* meshes, int* animations) {
  const Outcome r = run("assimp info " + quote(path) + " -r");
  if (r.exit_code != 0) return false;
  std::smatch m;
  if (!std::regex_search(r.out, m, std::regex(R"(\nMeshes:\s+(\d+))"))) return false;
  *meshes = std::stoi(m[1]);
  if (!std::regex_search(r.out, m, std::regex(R"(\nAnimations:\s+(\d+))"))) return false;
  *animations = std::stoi(m[1]);
  return true;
}

// The first place in `text` where a count of 1 takes a plural noun ("1 clips", "1 vertices lie"),
// or "" when there is none.
std::string one_with_a_plural(const std::string& text) {
  static const std::regex one_of_many(
      R"((^|[^0-9.])1 (meshes|vertices|triangles|joints|bones|clips|channels|tracks|keys|nodes|faces|pairs|primitives|references|instances|matrices|weights)\b)");
  std::smatch m;
  return std::regex_search(text, m, one_of_many) ? m.str() : std::string();
}

class InspectReal : public ::testing::TestWithParam<test_models::Model> {};

TEST_P(InspectReal, CountsAgreeWithAssimpInfo) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is not installed";
  int meshes = -1, animations = -1;
  ASSERT_TRUE(assimp_info_counts(model.path, &meshes, &animations)) << "assimp info failed on " << model.path;
  const Outcome r = rigscope("inspect --json " + quote(model.path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(static_cast<int>(j["meshes"].size()), meshes);
  EXPECT_EQ(static_cast<int>(j["clips"].size()), animations);
  EXPECT_EQ(j["source"], model.path);
  // One entry per row of the scheme table, with the row's description.
  ASSERT_EQ(j["schemes"].size(), rig::kSchemeCount);
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    ASSERT_TRUE(j["schemes"].contains(scheme.name)) << scheme.name;
    EXPECT_EQ(j["schemes"][scheme.name]["label"], scheme.label);
    EXPECT_EQ(j["schemes"][scheme.name]["work"], rig::to_string(scheme.work));
    EXPECT_EQ(j["schemes"][scheme.name]["slow"], scheme.slow);
  }
  // The text form too.
  const Outcome text = rigscope("inspect " + quote(model.path));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("meshes: " + std::to_string(meshes)), std::string::npos);
  EXPECT_NE(text.out.find("clips: " + std::to_string(animations)), std::string::npos);
  EXPECT_EQ(one_with_a_plural(text.out), "") << text.out;
}

TEST_P(InspectReal, WeightsJsonCoversEveryVertexWithNormalisedComputedWeights) {
  const test_models::Model& model = GetParam();
  if (!test_models::available(model)) GTEST_SKIP() << model.path << " is not installed";
  const std::string out = testing::TempDir() + "/rigscope_weights_" + std::to_string(getpid()) + ".json";
  for (const rig::SchemeInfo& row : rig::schemes()) {
    const std::string scheme = row.name;
    std::filesystem::remove(out);
    const Outcome r = rigscope("weights " + quote(model.path) + " --scheme " + scheme + " --output " + quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["scheme"], scheme);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(model.path, 0);
    ASSERT_NE(scene, nullptr);
    ASSERT_EQ(j["meshes"].size(), scene->mNumMeshes);
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const nlohmann::json& vertices = j["meshes"][m]["vertices"];
      ASSERT_EQ(vertices.size(), scene->mMeshes[m]->mNumVertices);
      if (row.work == rig::SchemeWork::kFile) continue;
      for (const nlohmann::json& v : vertices) {
        ASSERT_EQ(v["position"].size(), 3u);
        double sum = 0.0;
        for (const nlohmann::json& i : v["influences"]) sum += i["weight"].get<double>();
        ASSERT_NEAR(sum, 1.0, 1e-5);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RealModels, InspectReal, ::testing::ValuesIn(test_models::named_models()),
                         [](const auto& p) { return test_models::label_of(p.param); });

TEST(InspectInvalid, EveryFileAssimpRefusesExitsTwoWithOneLine) {
  const std::filesystem::path dir = std::filesystem::path(RIGSCOPE_ASSIMP_MODELS) / "invalid";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is not installed";
  int refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // OutOfMemory.off costs Assimp about 80 s and 16 GB: the robustness issue isolates it.
    if (name == "OutOfMemory.off" || name == "readme.txt") continue;
    const std::string path = entry.path().string();
    Assimp::Importer importer;
    const bool assimp_loads = importer.ReadFile(path, 0) != nullptr;
    const Outcome r = rigscope("inspect " + quote(path));
    if (assimp_loads) {
      EXPECT_EQ(r.exit_code, 0) << name << ": Assimp loads it, so rigscope should: " << r.err;
      continue;
    }
    ++refused;
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_EQ(count_lines(r.err), 1) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("rigscope: cannot load '" + path + "': ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << name;
  }
  EXPECT_GT(refused, 10);
}

// Issue 12's labels: inspect's text says "1 channel", "1 joint sits at its parent's...", never
// "1 channels", for the demos and the test assets as for the real models above.
TEST(Cli, InspectCountsAgreeWithTheirNouns) {
  for (const std::string& source :
       {std::string("demo:arm"), std::string("demo:mannequin"), std::string("demo:tentacle"),
        std::string(RIGSCOPE_TEST_ASSETS) + "/skeleton_only.gltf",
        std::string(RIGSCOPE_TEST_ASSETS) + "/skinned_bar.dae"}) {
    const Outcome r = rigscope("inspect " + quote(source));
    ASSERT_EQ(r.exit_code, 0) << source << ": " << r.err;
    EXPECT_EQ(one_with_a_plural(r.out), "") << r.out;
  }
  // The skeleton-only asset: one clip animating one joint, no bone.
  const Outcome one = rigscope("inspect " + quote(std::string(RIGSCOPE_TEST_ASSETS) + "/skeleton_only.gltf"));
  EXPECT_NE(one.out.find(", 1 channel\n"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("(0 bones)"), std::string::npos) << one.out;
  // A glTF with one zero-length bone and one vertex on a joint: singular sentences.
  const std::string simple_skin = std::string(RIGSCOPE_ASSIMP_MODELS) + "/glTF2/simple_skin/simple_skin.gltf";
  if (!test_models::available(simple_skin)) GTEST_SKIP() << simple_skin << " is not installed";
  const Outcome skin = rigscope("inspect " + quote(simple_skin));
  EXPECT_NE(skin.out.find("] 1 joint sits at its parent's bind position (a zero-length bone), 'nodes[2]': it has"),
            std::string::npos)
      << skin.out;
  EXPECT_NE(skin.out.find("] 1 vertex lies on a joint's bind position, on 'nodes[0]': distance weighting binds it"),
            std::string::npos)
      << skin.out;
  EXPECT_EQ(one_with_a_plural(skin.out), "") << skin.out;
}

// `compare`: every computed scheme against the authored weights, as JSON with the documented
// fields (docs/WEIGHTS.md); the authored scheme against itself is 0 apart and fully agreeing; a
// file without authored weights says so and keeps each scheme's own statistics; a bad scheme is
// one line and exit 2.
TEST(Cli, CompareMeasuresEverySchemeAgainstTheAuthoredWeights) {
  const Outcome r = rigscope("compare demo:mannequin --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["authored"].get<bool>());
  EXPECT_GT(j["positions"].get<size_t>(), 0u);
  EXPECT_GT(j["frames"].get<size_t>(), 1u);
  size_t computed = 0;
  for (const rig::SchemeInfo& row : rig::schemes()) computed += row.work == rig::SchemeWork::kFile ? 0 : 1;
  ASSERT_EQ(j["schemes"].size(), computed);
  for (const nlohmann::json& s : j["schemes"]) {
    for (const char* key : {"scheme", "label", "ms", "weights", "mean_l1", "dominant_agreement", "share_l1_above_half",
                            "joints", "deformation"})
      EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_GT(s["mean_l1"].get<double>(), 0.0);
    EXPECT_LE(s["mean_l1"].get<double>(), 2.0);
    EXPECT_GE(s["deformation"]["max_percent"].get<double>(), s["deformation"]["mean_percent"].get<double>());
    // Issue 14: the deformation under every skinning method; "deformation" is linear blend's.
    ASSERT_EQ(s["deformation_by_skinning"].size(), rig::kSkinningMethodCount);
    EXPECT_EQ(s["deformation_by_skinning"]["lbs"], s["deformation"]);
    EXPECT_GT(s["deformation_by_skinning"]["dqs"]["max_percent"].get<double>(), 0.0);
  }
  EXPECT_TRUE(j["four_influences"].contains("deformation"));
  const nlohmann::json self = nlohmann::json::parse(rigscope("compare demo:mannequin --scheme authored --json").out);
  ASSERT_EQ(self["schemes"].size(), 1u);
  EXPECT_EQ(self["schemes"][0]["mean_l1"].get<double>(), 0.0);
  EXPECT_EQ(self["schemes"][0]["dominant_agreement"].get<double>(), 1.0);
  EXPECT_EQ(self["schemes"][0]["deformation"]["max_percent"].get<double>(), 0.0);
  EXPECT_EQ(self["schemes"][0]["deformation_by_skinning"]["dqs"]["max_percent"].get<double>(), 0.0);
  const std::string box = std::string(RIGSCOPE_ASSIMP_MODELS) + "/OBJ/box.obj";
  if (test_models::available(box)) {
    const Outcome none = rigscope("compare " + quote(box));
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_NE(none.out.find("no authored weights (no mesh is skinned to a bone): nothing to compare against"),
              std::string::npos)
        << none.out;
    const nlohmann::json nj = nlohmann::json::parse(rigscope("compare " + quote(box) + " --json").out);
    EXPECT_FALSE(nj["authored"].get<bool>());
    EXPECT_FALSE(nj["schemes"][0].contains("mean_l1"));
    EXPECT_TRUE(nj["schemes"][0]["weights"].contains("max_influences"));
  }
  const Outcome bad = rigscope("compare demo:arm --scheme linear");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(count_lines(bad.err), 1) << bad.err;
  // The solving schemes' settings change their weights: at most two influences, or smoothed.
  for (const char* scheme : {"heat", "voxel"}) {
    const nlohmann::json two = nlohmann::json::parse(
        rigscope(std::string("compare demo:mannequin --json --max-influences 2 --scheme ") + scheme).out);
    EXPECT_LE(two["schemes"][0]["weights"]["max_influences"].get<int>(), 2) << scheme;
    EXPECT_TRUE(two["schemes"][0]["notes"].is_string()) << scheme;
  }
  const nlohmann::json plain = nlohmann::json::parse(rigscope("compare demo:mannequin --json --scheme voxel").out);
  const nlohmann::json smooth =
      nlohmann::json::parse(rigscope("compare demo:mannequin --json --scheme voxel --voxel-smoothing 4").out);
  EXPECT_NE(plain["schemes"][0]["mean_l1"].get<double>(), smooth["schemes"][0]["mean_l1"].get<double>());
}

TEST(Cli, HelpListsTheSubcommands) {
  for (const char* args : {"--help", "inspect --help", "weights --help"}) {
    const Outcome r = rigscope(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("--"), std::string::npos) << args;
  }
  const Outcome top = rigscope("--help");
  EXPECT_NE(top.out.find("inspect"), std::string::npos);
  EXPECT_NE(top.out.find("weights"), std::string::npos);
}

TEST(Cli, BadArgumentsExitTwoWithOneLine) {
  for (const char* args :
       {"--no-such-flag", "weights demo:arm --scheme linear --output /tmp/x.json", "weights demo:arm",
        "inspect demo:arm --candidates some", "compare demo:arm --scheme heat --max-influences 9",
        "weights demo:arm --scheme voxel --voxel-resolution 5000 --output /tmp/x.json",
        "compare demo:arm --prune -1"}) {
    const Outcome r = rigscope(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("rigscope: ", 0), 0u) << r.err;
  }
}

// Named options list their names, in --help and when given another word, and take any case.
TEST(Cli, NamedOptionsListTheirNamesAndIgnoreCase) {
  // Every row of the scheme table, in alphabetical order.
  std::vector<std::string> names;
  for (const rig::SchemeInfo& row : rig::schemes()) names.push_back(row.name);
  std::sort(names.begin(), names.end());
  std::string listed;
  for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
  const Outcome help = rigscope("render --help");
  EXPECT_NE(help.out.find("--scheme ENUM:{" + listed + "}=authored"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("{difference, dominant, four-influences, heatmap, influences, lbs-dqs, shaded, weight-sum}"),
            std::string::npos)
      << help.out;
  EXPECT_NE(help.out.find("{front, side, three-quarter, top}"), std::string::npos) << help.out;
  const Outcome bad = rigscope("weights demo:arm --scheme linear --output /tmp/x.json");
  EXPECT_EQ(bad.err, "rigscope: --scheme: 'linear' is not one of {" + listed + "} (see --help)\n");
  const std::string lower = testing::TempDir() + "/rigscope_lower.json",
                    upper = testing::TempDir() + "/rigscope_upper.json";
  ASSERT_EQ(rigscope("weights demo:arm --scheme two-bone --output " + lower).exit_code, 0);
  ASSERT_EQ(rigscope("weights demo:arm --scheme Two-Bone --output " + upper).exit_code, 0);
  EXPECT_EQ(slurp(lower), slurp(upper));
  EXPECT_NE(slurp(lower).find("\"scheme\": \"two-bone\""), std::string::npos);
}

// --help names every row of the scheme, view and skinning tables with its description, and the
// commands take each row's name.
TEST(Cli, HelpAndOptionsFollowTheTables) {
  const Outcome help = rigscope("render --help");
  ASSERT_EQ(help.exit_code, 0);
  const Outcome editor_help = rigscope("--help");
  for (const rig::SchemeInfo& row : rig::schemes()) {
    EXPECT_NE(help.out.find(std::string(row.name) + " (" + row.summary), std::string::npos) << row.name;
    EXPECT_NE(editor_help.out.find(std::string(row.name) + " (" + row.summary), std::string::npos) << row.name;
  }
  for (const render::ViewModeInfo& row : render::view_modes())
    EXPECT_NE(help.out.find(std::string(row.name) + " (" + row.label), std::string::npos) << row.name;
  for (const rig::SkinningMethodInfo& row : rig::skinning_methods())
    EXPECT_NE(help.out.find(std::string(row.name) + " (" + row.summary), std::string::npos) << row.name;
  const Outcome bad = rigscope("render demo:arm --output /tmp/never.png --skinning nope");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--skinning: 'nope' is not one of {"), std::string::npos) << bad.err;
}

// The out-of-range clip message counts in words that agree ("has 1 clip", not "1 clips").
TEST(Cli, AnOutOfRangeClipIsCountedInTheSingular) {
  const Outcome r = rigscope("render demo:arm --output /tmp/rigscope_never.png --animation-index 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'demo:arm' has 1 clip\n"), std::string::npos) << r.err;
}

TEST(Cli, RenderRefusesBadArgumentsAndAMissingDisplayWithOneLine) {
  const std::string out = testing::TempDir() + "/rigscope_never.png";
  for (const std::string& args :
       {"render demo:arm --output " + out + " --joint nope", "render demo:arm --output " + out + " --animation-index 3",
        "render demo:arm --output " + out + " --resolution 0,10", "render demo:arm --output " + out + " --view x"}) {
    const Outcome r = rigscope(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
  }
  const Outcome r =
      run("env -u DISPLAY -u WAYLAND_DISPLAY " + quote(RIGSCOPE_EXE) + " render demo:arm --output " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A size over a documented limit is refused before any work: exit 2 and one line that names the
// limits, at once (the same commands ran for minutes, or until memory ran out, before the limits).
TEST(Cli, SizesOverTheLimitsAreRefusedAtOnceWithOneLine) {
  const std::string out = testing::TempDir() + "/rigscope_refused_" + std::to_string(getpid());
  const std::string load = "rigscope: cannot load 'synthetic:";
  const std::pair<std::string, std::string> cases[] = {
      {"inspect synthetic:20000000x100000", load + "20000000x100000': 20000000 vertices is over"},
      {"weights synthetic:20000000x2 --output=" + out, load + "20000000x2': 20000000 vertices"},
      {"export synthetic:1000000x2 --output=" + out + ".glb",
       load + "1000000x2': 1000000 vertices on 1 bone is over the limit of 16384 per bone"},
      {"render synthetic:1000x100000 --output=" + out, load + "1000x100000': 100000 joints"},
      {"render demo:arm --resolution=16384,16384 --output=" + out, "rigscope: --resolution takes W,H with each side"},
      {"demo:arm --frames=1 --window-size=16384,16384 --screenshot=" + out, "rigscope: --window-size takes W,H"},
  };
  for (const auto& [args, start] : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome r = rigscope(args);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind(start, 0), 0u) << args << ": " << r.err;
    const bool names_limits =
        r.err.find("1..1000000 vertices, 2..4096 joints and at most 16384 vertices per bone") != std::string::npos ||
        r.err.find("1..16384 pixels and W x H at most 67108864 pixels") != std::string::npos;
    EXPECT_TRUE(names_limits) << r.err;
    EXPECT_LT(s, 5.0) << args;  // nothing was built: a refused size costs a process start
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_FALSE(std::filesystem::exists(out + ".glb")) << args;
  }
}

// Running out of memory inside a command is exit 2 and one line, never an abort: rigs within
// the limits, under an address space (ulimit -v, in KiB) too small for what the command builds
// (the weights of 1,000,000 vertices take about 700 MB, inspecting 4096 joints about 180 MB)
// but large enough for the executable to start and inspect a small rig.
TEST(Cli, RunningOutOfMemoryIsExitTwoWithOneLine) {
  if (RIGSCOPE_ADDRESS_SANITIZER) GTEST_SKIP() << "AddressSanitizer's shadow memory needs more address space";
  const std::string limit = "ulimit -v 120000 && ";
  const Outcome small = run(limit + quote(RIGSCOPE_EXE) + " inspect demo:mannequin --json");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  const std::string out = testing::TempDir() + "/rigscope_no_memory_" + std::to_string(getpid()) + ".json";
  for (const std::string& args : {"weights synthetic:1000000x65 --scheme=authored --output=" + quote(out),
                                  std::string("inspect synthetic:1000000x4096 --json")}) {
    const Outcome r = run(limit + quote(RIGSCOPE_EXE) + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, "rigscope: needs more memory than is available\n") << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

TEST(Cli, MissingFileAndUnknownDemo) {
  Outcome r = rigscope("inspect /nonexistent/rig.fbx");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rigscope: cannot load '/nonexistent/rig.fbx': no such file\n");
  r = rigscope("inspect demo:dragon");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1);
}

TEST(Cli, DefaultsToTheDemoArm) {
  const Outcome r = rigscope("inspect");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("source: demo:arm"), std::string::npos);
  const Outcome json = rigscope("inspect demo:mannequin --json --candidates all");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["candidates"], "all");
}

TEST(Cli, WeightsOutputIsReplacedWholeAndUnwritablePathsFail) {
  const std::string out = testing::TempDir() + "/rigscope_replace_" + std::to_string(getpid()) + ".json";
  { std::ofstream(out) << "old"; }
  Outcome r = rigscope("weights demo:arm --scheme nearest --output " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out))["scheme"], "nearest");
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  r = rigscope("weights demo:arm --output /nonexistent/dir/w.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1);
}

// A name that is not UTF-8 (an OBJ written with Latin-1) is printed with U+FFFD in its place:
// the JSON of inspect and weights stays valid, and nothing aborts.
TEST(Cli, NamesThatAreNotUtf8PrintAsReplacementCharacters) {
  const std::string obj = testing::TempDir() + "/rigscope_latin1_" + std::to_string(getpid()) + ".obj";
  { std::ofstream(obj) << "o caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
  const Outcome inspect = rigscope("inspect --json " + quote(obj));
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_NE(inspect.out.find("caf\xef\xbf\xbd"), std::string::npos) << inspect.out;
  EXPECT_TRUE(nlohmann::json::accept(inspect.out));
  const Outcome weights = rigscope("weights --scheme authored --output=- " + quote(obj));
  ASSERT_EQ(weights.exit_code, 0) << weights.err;
  EXPECT_NE(weights.out.find("caf\xef\xbf\xbd"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::accept(weights.out));
  std::filesystem::remove(obj);
}

}  // namespace

namespace {

// Issue 13 point 7: a slow scheme shows a progress line on stderr when it is a terminal (here a
// pseudo-terminal from util-linux's `script`), redrawn in place and ended once; when stderr is a
// file there is none.
TEST(Cli, ASlowSchemeShowsAProgressLineOnlyOnATerminal) {
  const std::string json = testing::TempDir() + "/rigscope_progress_" + std::to_string(getpid()) + ".json";
  const std::string command =
      cli::quote(RIGSCOPE_EXE) + " weights synthetic:20000x65 --scheme heat -o " + cli::quote(json);
  const cli::Outcome piped = cli::run(command);
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
  if (cli::run("command -v script").exit_code != 0) GTEST_SKIP() << "no `script` to make a terminal";
  const cli::Outcome tty = cli::run("script -qec " + cli::quote(command) + " /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  EXPECT_NE(tty.out.find("\rcomputing heat weights"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("100%"), std::string::npos) << tty.out;
  EXPECT_EQ(cli::count_lines(tty.out), 1) << tty.out;  // redrawn with carriage returns, one newline
}

}  // namespace

namespace {

// inspect computes the file's and the per-vertex schemes; the solving ones (seconds on a large
// mesh) only with --solve, their rows saying so otherwise.
TEST(Cli, InspectSolvesHeatAndVoxelOnlyWhenAsked) {
  const nlohmann::json plain = nlohmann::json::parse(rigscope("inspect demo:mannequin --json").out);
  const nlohmann::json solved = nlohmann::json::parse(rigscope("inspect demo:mannequin --json --solve").out);
  for (const rig::SchemeInfo& row : rig::schemes()) {
    const bool solve = row.work == rig::SchemeWork::kGlobalSolve;
    EXPECT_EQ(plain["schemes"][row.name]["computed"], !solve) << row.name;
    EXPECT_EQ(solved["schemes"][row.name]["computed"], true) << row.name;
    if (row.work != rig::SchemeWork::kFile) {
      EXPECT_TRUE(solved["schemes"][row.name]["vs_authored"].is_object()) << row.name;
    }
  }
  EXPECT_NE(rigscope("inspect demo:mannequin").out.find("heat: not computed (a solve: inspect --solve"),
            std::string::npos);
}

}  // namespace
