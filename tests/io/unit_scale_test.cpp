// A file's unit and the transforms of nodes above its skeleton move the bind mesh and every posed
// frame alike (issue 10, point 7). Metamorphic tests: a file rewritten with another Collada
// `<unit meter>` or FBX UnitScaleFactor, or a glTF given a new transformed root node above its
// skin, loads to the original rig mapped by that transform, in the bind pose and at several times
// of every clip.

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "io/load.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "test_math.h"

namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A folder of its own under the test temp dir, removed with the object.
struct TempFolder {
  explicit TempFolder(const std::string& tag)
      : path(testing::TempDir() + "/rigscope_units_" + std::to_string(getpid()) + "_" + tag) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string path;
};

// Every vertex of every mesh of `r`, meshes one after another, in the bind pose.
std::vector<glm::vec3> bind_points(const rig::Rig& r) {
  std::vector<glm::vec3> out;
  for (const rig::Mesh& m : r.meshes) out.insert(out.end(), m.positions.begin(), m.positions.end());
  return out;
}

// Every vertex of every mesh posed by `pose` (already evaluated) with the file's own weights.
std::vector<glm::vec3> posed_points(const rig::Rig& r, const rig::Pose& pose) {
  std::vector<glm::vec3> out(r.vertex_count());
  size_t at = 0;
  for (const rig::Mesh& m : r.meshes) {
    rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), m.authored, m.positions.data(), nullptr,
                           m.vertex_count(), out.data() + at, nullptr);
    at += m.vertex_count();
  }
  return out;
}

// Diagonal of the points' bounding box.
float extent(const std::vector<glm::vec3>& points) {
  if (points.empty()) return 0.0f;
  glm::vec3 lo = points[0], hi = points[0];
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

// Success when every point of `moved` is `transform` applied to the same point of `base`, within
// `relative` of the moved model's size.
::testing::AssertionResult mapped_by(const std::vector<glm::vec3>& base, const std::vector<glm::vec3>& moved,
                                     const glm::mat4& transform, float relative) {
  if (base.size() != moved.size())
    return ::testing::AssertionFailure() << base.size() << " points against " << moved.size();
  const float tolerance = relative * extent(moved);
  float worst = 0.0f;
  size_t worst_at = 0;
  for (size_t v = 0; v < base.size(); ++v) {
    const float d = glm::length(moved[v] - glm::vec3(transform * glm::vec4(base[v], 1.0f)));
    if (d > worst) {
      worst = d;
      worst_at = v;
    }
  }
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "vertex " << worst_at << " is " << worst << " from "
                                       << testing_math::str(glm::vec3(transform * glm::vec4(base[worst_at], 1.0f)))
                                       << " (tolerance " << tolerance << ", model size " << extent(moved) << ")";
}

const float kFractions[] = {0.0f, 0.13f, 0.37f, 0.5f, 0.77f, 1.0f};
constexpr float kRelative = 1e-5f;

// `moved` is `base` with `transform` above everything: same meshes and clips, bind mesh and every
// posed frame (kFractions of each clip) mapped by `transform`.
void expect_mapped_rig(const rig::Rig& base, const rig::Rig& moved, const glm::mat4& transform) {
  ASSERT_EQ(moved.meshes.size(), base.meshes.size());
  ASSERT_EQ(moved.vertex_count(), base.vertex_count());
  ASSERT_EQ(moved.clips.size(), base.clips.size());
  EXPECT_GE(moved.skeleton.joint_count(), base.skeleton.joint_count());
  EXPECT_TRUE(mapped_by(bind_points(base), bind_points(moved), transform, kRelative)) << "bind mesh";

  rig::Pose pb, pm;
  for (size_t c = 0; c < base.clips.size(); ++c) {
    const rig::Clip& cb = base.clips[c];
    const rig::Clip& cm = moved.clips[c];
    EXPECT_NEAR(cm.duration_s, cb.duration_s, 1e-6f * (1.0f + cb.duration_s));
    pb.reset(base.skeleton, &cb);
    pm.reset(moved.skeleton, &cm);
    for (float fraction : kFractions) {
      const float t = fraction * cb.duration_s;
      pb.evaluate(base.skeleton, cb, t, false);
      pm.evaluate(moved.skeleton, cm, t, false);
      EXPECT_TRUE(mapped_by(posed_points(base, pb), posed_points(moved, pm), transform, kRelative))
          << "clip " << c << " '" << cb.name << "' at " << t << " s";
    }
  }
}

// The posed mesh at the first key of every clip is the bind mesh (for files whose clips start
// at the bind pose).
void expect_clips_start_at_bind(const rig::Rig& r) {
  rig::Pose pose;
  for (const rig::Clip& clip : r.clips) {
    pose.reset(r.skeleton, &clip);
    pose.evaluate(r.skeleton, clip, 0.0f, false);
    EXPECT_TRUE(mapped_by(bind_points(r), posed_points(r, pose), glm::mat4(1.0f), kRelative))
        << "clip '" << clip.name << "' at 0 s";
  }
}

// ---- Collada: <unit meter> --------------------------------------------------------------------

const std::string kSkinnedBar = std::string(RIGSCOPE_TEST_ASSETS) + "/skinned_bar.dae";

// `text` with the meter attribute of its <unit> element set to `meter`; empty if there is none.
std::string with_unit(const std::string& text, const std::string& meter) {
  const size_t unit = text.find("<unit ");
  if (unit == std::string::npos) return "";
  const size_t end = text.find('>', unit);
  const std::string key = "meter=\"";
  const size_t value = text.find(key, unit);
  if (value == std::string::npos || value > end) return "";
  const size_t close = text.find('"', value + key.size());
  if (close == std::string::npos) return "";
  return text.substr(0, value + key.size()) + meter + text.substr(close);
}

// The hand-written asset is what the tests below assume: two clips on three bones that really
// move the bar (so that "posed equals scaled" is not vacuous), starting from the bind pose.
TEST(UnitScaleColladaAsset, IsASkinnedAnimatedBarInMetres) {
  if (!fs::is_regular_file(kSkinnedBar)) GTEST_SKIP() << kSkinnedBar << " is not there";
  const io::LoadResult loaded = io::load_rig(kSkinnedBar);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  ASSERT_EQ(r.meshes.size(), 1u);
  EXPECT_EQ(r.meshes[0].vertex_count(), 104u);  // 26 quads, a vertex per corner (no joining)
  ASSERT_EQ(r.clips.size(), 2u);
  int bones = 0;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) bones += r.skeleton.is_bone(j) ? 1 : 0;
  EXPECT_EQ(bones, 3);
  EXPECT_NEAR(extent(bind_points(r)), std::sqrt(0.2f * 0.2f * 2.0f + 9.0f), 1e-5f);
  expect_clips_start_at_bind(r);
  rig::Pose pose;
  for (const rig::Clip& clip : r.clips) {
    pose.reset(r.skeleton, &clip);
    pose.evaluate(r.skeleton, clip, clip.duration_s, false);
    const std::vector<glm::vec3> bind = bind_points(r), posed = posed_points(r, pose);
    float moved = 0.0f;
    for (size_t v = 0; v < bind.size(); ++v) moved = std::fmax(moved, glm::length(posed[v] - bind[v]));
    EXPECT_GT(moved, 0.5f) << "clip '" << clip.name << "' hardly moves the bar";
  }
}

class UnitScaleCollada : public ::testing::TestWithParam<const char*> {};

// Centimetres as the FBX COLLADA exporter writes them (<unit meter="0.01"/>), inches, kilometres:
// Assimp puts the unit on the root node, above the skeleton and the skinned mesh's node alike.
TEST_P(UnitScaleCollada, BindAndPosedMeshesScaleByTheUnit) {
  if (!fs::is_regular_file(kSkinnedBar)) GTEST_SKIP() << kSkinnedBar << " is not there";
  const std::string meter = GetParam();
  const std::string text = with_unit(read_text(kSkinnedBar), meter);
  ASSERT_FALSE(text.empty()) << "no <unit meter=...> in " << kSkinnedBar;
  TempFolder dir("dae");
  const std::string path = dir.path + "/skinned_bar.dae";
  write_text(path, text);

  const io::LoadResult base = io::load_rig(kSkinnedBar);
  const io::LoadResult scaled = io::load_rig(path);
  ASSERT_TRUE(base.ok()) << base.error;
  ASSERT_TRUE(scaled.ok()) << scaled.error;
  const float factor = std::stof(meter);
  expect_mapped_rig(*base.rig, *scaled.rig, glm::scale(glm::mat4(1.0f), glm::vec3(factor)));
  expect_clips_start_at_bind(*scaled.rig);
}

INSTANTIATE_TEST_SUITE_P(Units, UnitScaleCollada, ::testing::Values("0.01", "0.0254", "1000"), [](const auto& p) {
  std::string name = std::string("meter_") + p.param;
  for (char& ch : name)
    if (ch == '.') ch = '_';
  return name;
});

const std::string kSkeletonBar = std::string(RIGSCOPE_TEST_ASSETS) + "/skeleton_bar.dae";

// Joint frames of every clip of `moved` at kFractions are those of `base` under `transform`
// (model = transform * base model), within kRelative of `size`.
void expect_mapped_joints(const rig::Rig& base, const rig::Rig& moved, const glm::mat4& transform, float size) {
  ASSERT_EQ(moved.skeleton.joint_count(), base.skeleton.joint_count());
  ASSERT_EQ(moved.clips.size(), base.clips.size());
  const glm::mat4 back = glm::inverse(transform);
  rig::Pose pb, pm;
  for (size_t c = 0; c < base.clips.size(); ++c) {
    pb.reset(base.skeleton, &base.clips[c]);
    pm.reset(moved.skeleton, &moved.clips[c]);
    for (float fraction : kFractions) {
      const float t = fraction * base.clips[c].duration_s;
      pb.evaluate(base.skeleton, base.clips[c], t, false);
      pm.evaluate(moved.skeleton, moved.clips[c], t, false);
      for (int j = 0; j < base.skeleton.joint_count(); ++j)
        EXPECT_TRUE(testing_math::near_mat4(back * pm.model()[j], pb.model()[j], kRelative * size))
            << "joint '" << base.skeleton.names[j] << "' in clip " << c << " at " << t << " s";
    }
  }
}

// An animation-only Collada file: a skeleton and clips, no skin. Left to itself Assimp invents a
// mesh of pyramids for it (SkeletonMeshBuilder) whose vertices already carry the root's unit
// scale although the mesh hangs under the root, and whose offsets multiply the node transforms in
// reverse order, so that in centimetres its bind and posed meshes disagree in size (the reported
// "100 times"). The loader asks Assimp for no such mesh; what is left, the skeleton, scales with
// the unit.
TEST_P(UnitScaleCollada, SkeletonWithoutMeshScalesByTheUnitAndGetsNoInventedMesh) {
  if (!fs::is_regular_file(kSkeletonBar)) GTEST_SKIP() << kSkeletonBar << " is not there";
  const std::string meter = GetParam();
  const std::string text = with_unit(read_text(kSkeletonBar), meter);
  ASSERT_FALSE(text.empty()) << "no <unit meter=...> in " << kSkeletonBar;
  TempFolder dir("skeleton_dae");
  const std::string path = dir.path + "/skeleton_bar.dae";
  write_text(path, text);

  const io::LoadResult base = io::load_rig(kSkeletonBar);
  const io::LoadResult scaled = io::load_rig(path);
  ASSERT_TRUE(base.ok()) << base.error;
  ASSERT_TRUE(scaled.ok()) << scaled.error;
  EXPECT_TRUE(base.rig->meshes.empty()) << "a mesh Assimp made up was taken as the file's";
  EXPECT_TRUE(scaled.rig->meshes.empty()) << "a mesh Assimp made up was taken as the file's";
  expect_clips_start_at_bind(*scaled.rig);  // vacuous without a mesh; the invented one failed it
  ASSERT_EQ(base.rig->clips.size(), 2u);
  expect_mapped_joints(*base.rig, *scaled.rig, glm::scale(glm::mat4(1.0f), glm::vec3(std::stof(meter))), 3.0f);
}

// ---- glTF: a transformed node above the skin's root -------------------------------------------

struct GltfCase {
  const char* label;
  std::string path;
};
inline void PrintTo(const GltfCase& c, std::ostream* os) {
  *os << c.label;
}

// Writes a copy of the glTF at `src` into `dir` with one new root node of transform `trs` (glTF
// TRS, JSON) holding the default scene's old roots; buffers and images that live in files are
// copied beside it. Returns the copy's path, or an empty string when the file is not a glTF
// that this can rewrite.
std::string write_with_new_root(const std::string& src, const std::string& dir, const nlohmann::json& trs) {
  nlohmann::json doc = nlohmann::json::parse(read_text(src), nullptr, false);
  if (doc.is_discarded() || !doc.contains("nodes") || !doc.contains("scenes")) return "";
  const size_t scene = doc.value("scene", 0);
  nlohmann::json root = trs;
  root["name"] = "rigscope_new_root";
  root["children"] = doc["scenes"][scene]["nodes"];
  doc["nodes"].push_back(root);
  doc["scenes"][scene]["nodes"] = nlohmann::json::array({doc["nodes"].size() - 1});
  for (const char* list : {"buffers", "images"}) {
    if (!doc.contains(list)) continue;
    for (const nlohmann::json& item : doc[list]) {
      const std::string uri = item.value("uri", "");
      if (uri.empty() || uri.rfind("data:", 0) == 0) continue;
      const fs::path from = fs::path(src).parent_path() / uri;
      fs::create_directories((fs::path(dir) / uri).parent_path());
      fs::copy_file(from, fs::path(dir) / uri, fs::copy_options::overwrite_existing);
    }
  }
  const std::string out = dir + "/" + fs::path(src).filename().string();
  write_text(out, doc.dump());
  return out;
}

struct RootTransform {
  const char* label;
  glm::vec3 translation;
  glm::quat rotation;  // w, x, y, z
  glm::vec3 scale;
};
inline void PrintTo(const RootTransform& r, std::ostream* os) {
  *os << r.label;
}

class UnitScaleGltf : public ::testing::TestWithParam<std::tuple<GltfCase, RootTransform>> {};

TEST_P(UnitScaleGltf, BindAndPosedMeshesFollowANewRootAboveTheSkin) {
  const auto& [model, root] = GetParam();
  if (!fs::is_regular_file(model.path)) GTEST_SKIP() << model.path << " is not installed";
  const glm::quat& q = root.rotation;
  const nlohmann::json trs = {{"translation", {root.translation.x, root.translation.y, root.translation.z}},
                              {"rotation", {q.x, q.y, q.z, q.w}},
                              {"scale", {root.scale.x, root.scale.y, root.scale.z}}};
  TempFolder dir(std::string("gltf_") + model.label + "_" + root.label);
  const std::string path = write_with_new_root(model.path, dir.path, trs);
  ASSERT_FALSE(path.empty()) << model.path << " could not be rewritten";

  const io::LoadResult base = io::load_rig(model.path);
  const io::LoadResult moved = io::load_rig(path);
  ASSERT_TRUE(base.ok()) << base.error;
  ASSERT_TRUE(moved.ok()) << moved.error;
  const glm::mat4 transform =
      glm::translate(glm::mat4(1.0f), root.translation) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), root.scale);
  expect_mapped_rig(*base.rig, *moved.rig, transform);
}

std::vector<GltfCase> gltf_models() {
  const std::string a = RIGSCOPE_ASSIMP_MODELS;
  const std::string s = RIGSCOPE_SHARED_MODELS;
  return {{"cesium_man", s + "/cesium_man.gltf"},
          {"rigged_simple", s + "/rigged_simple.gltf"},
          {"simple_skin", a + "/glTF2/simple_skin/simple_skin.gltf"}};
}

const RootTransform kRoots[] = {
    {"uniform_2", glm::vec3(0.0f), glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(2.0f)},
    {"non_uniform", glm::vec3(0.0f), glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(0.5f, 3.0f, 1.5f)},
    {"turned_moved_half", glm::vec3(1.0f, -2.0f, 0.5f), glm::normalize(glm::quat(0.8f, 0.2f, -0.5f, 0.3f)),
     glm::vec3(0.5f)},
};

INSTANTIATE_TEST_SUITE_P(Models, UnitScaleGltf,
                         ::testing::Combine(::testing::ValuesIn(gltf_models()), ::testing::ValuesIn(kRoots)),
                         [](const auto& p) {
                           return std::string(std::get<0>(p.param).label) + "_" + std::get<1>(p.param).label;
                         });

// ---- FBX: GlobalSettings UnitScaleFactor ------------------------------------------------------

// Where the 8-byte double of the "UnitScaleFactor" property starts in a binary FBX file, or npos.
// The property is a P record of strings ('S', a little-endian 32-bit length, the bytes):
// "UnitScaleFactor", "double", "Number", "", then 'D' and the value.
size_t unit_scale_value_at(const std::string& bytes) {
  const std::string name = "UnitScaleFactor";
  auto length_at = [&](size_t p) {
    uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<uint8_t>(bytes[p + static_cast<size_t>(k)]);
    return n;
  };
  for (size_t at = bytes.find(name); at != std::string::npos; at = bytes.find(name, at + 1)) {
    if (at < 5 || bytes[at - 5] != 'S' || length_at(at - 4) != name.size()) continue;  // e.g. Original...
    size_t p = at + name.size();
    for (int k = 0; k < 3 && p != std::string::npos; ++k)
      p = (p + 5 <= bytes.size() && bytes[p] == 'S') ? p + 5 + length_at(p + 1) : std::string::npos;
    if (p != std::string::npos && p + 9 <= bytes.size() && bytes[p] == 'D') return p + 1;
  }
  return std::string::npos;
}

class UnitScaleFbx : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

// Assimp 5.2.5 reads UnitScaleFactor (centimetres per file unit) into the scene's metadata and
// applies it nowhere, with or without AI_CONFIG_FBX_CONVERT_TO_M: nodes, vertices, offsets and keys
// are the same for any value. rigscope's model units are then the file's own units, and bind and
// posed meshes stay together. If an Assimp update starts applying the unit, this test says so;
// the expected transform then becomes the unit's ratio, for bind and poses alike.
TEST_P(UnitScaleFbx, AssimpIgnoresTheUnitForBindAndPosesAlike) {
  const auto [file, unit_cm] = GetParam();
  const std::string src = std::string(RIGSCOPE_ASSIMP_MODELS) + "/FBX/" + file;
  if (!fs::is_regular_file(src)) GTEST_SKIP() << src << " is not installed";
  std::string bytes = read_text(src);
  const size_t at = unit_scale_value_at(bytes);
  ASSERT_NE(at, std::string::npos) << "no binary UnitScaleFactor property in " << src;
  double old_unit = 0.0;
  std::memcpy(&old_unit, bytes.data() + at, sizeof old_unit);  // FBX and this machine: little-endian
  ASSERT_EQ(old_unit, 1.0) << src;
  std::memcpy(&bytes[at], &unit_cm, sizeof unit_cm);
  TempFolder dir("fbx");
  const std::string path = dir.path + "/" + file;
  write_text(path, bytes);

  const io::LoadResult base = io::load_rig(src);
  const io::LoadResult moved = io::load_rig(path);
  ASSERT_TRUE(base.ok()) << base.error;
  ASSERT_TRUE(moved.ok()) << moved.error;
  expect_mapped_rig(*base.rig, *moved.rig, glm::mat4(1.0f));
}

INSTANTIATE_TEST_SUITE_P(Files, UnitScaleFbx,
                         ::testing::Combine(::testing::Values("huesitos.fbx", "animation_with_skeleton.fbx"),
                                            ::testing::Values(100.0, 2.54)),
                         [](const auto& p) {
                           std::ostringstream name;
                           name << fs::path(std::get<0>(p.param)).stem().string() << "_unit_" << std::get<1>(p.param)
                                << "cm";
                           std::string s = name.str();
                           for (char& ch : s)
                             if (ch == '.') ch = '_';
                           return s;
                         });

}  // namespace
