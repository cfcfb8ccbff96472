#include "io/gltf_samplers.h"

#include "io/base64_encode.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "io/load.h"
#include "rig/sampler.h"

namespace {

using io::detail::GltfAnimationModes;
using io::detail::GltfChannelMode;
using io::detail::read_gltf_sampler_modes;
using Json = nlohmann::json;
using Bytes = std::vector<uint8_t>;

std::string shared_models() {
  return RIGSCOPE_SHARED_MODELS;
}

std::string assimp_models() {
  return RIGSCOPE_ASSIMP_MODELS;
}

bool exists(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return f.good();
}

#define SKIP_UNLESS_EXISTS(path) \
  if (!exists(path)) GTEST_SKIP() << "model file not found: " << (path)

// A fresh temporary folder path prefix for this test's files.
std::string temp_prefix() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "rigscope_gltf_" + info->test_suite_name() + "_" + info->name() + "_";
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(f.good()) << "cannot write " << path;
}

std::string base64(const Bytes& b) {
  return test_base64::encode(b);
}

void put_u32(Bytes* b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// Builds small glTF files: nodes, accessors over one binary buffer, and animations.
class GltfBuilder {
 public:
  GltfBuilder() {
    doc_["asset"] = {{"version", "2.0"}};
    doc_["nodes"] = Json::array();
    doc_["accessors"] = Json::array();
    doc_["bufferViews"] = Json::array();
    doc_["animations"] = Json::array();
  }

  // Adds a node (a JSON object, possibly with a name) to the default scene; returns its index.
  int node(Json n = Json::object()) {
    doc_["nodes"].push_back(std::move(n));
    scene_nodes_.push_back(static_cast<int>(doc_["nodes"].size()) - 1);
    return scene_nodes_.back();
  }

  // Adds float data as one bufferView and an accessor over it; returns the accessor index.
  // stride > 0 spreads the elements that many bytes apart (padding filled with 0xEE), after the
  // last element too unless `tight`; lead bytes of padding precede the accessor inside the view
  // (its byteOffset).
  int floats(const std::vector<float>& values, const char* type, int components, int stride = 0, int lead = 0,
             bool tight = false) {
    Bytes raw;
    for (float f : values) {
      uint32_t u;
      std::memcpy(&u, &f, 4);
      put_u32(&raw, u);
    }
    return add(raw, 5126, false, type, components, 4, stride, lead, tight);
  }

  // Adds integer components (`bytes_per` bytes each, little endian) as a normalized accessor.
  int ints(const std::vector<int>& values, int component_type, int bytes_per, const char* type, int components) {
    Bytes raw;
    for (int v : values)
      for (int i = 0; i < bytes_per; ++i) raw.push_back(static_cast<uint8_t>(static_cast<unsigned>(v) >> (8 * i)));
    return add(raw, component_type, true, type, components, bytes_per, 0, 0, false);
  }

  // Adds an animation with one sampler per channel: {node, path, input, output, interpolation}.
  struct Channel {
    int node;
    const char* path;
    int input, output;
    const char* interpolation;  // nullptr: left out (LINEAR)
  };
  void animation(const char* name, const std::vector<Channel>& channels) {
    Json a = {{"channels", Json::array()}, {"samplers", Json::array()}};
    if (name) a["name"] = name;
    for (const Channel& c : channels) {
      Json s = {{"input", c.input}, {"output", c.output}};
      if (c.interpolation) s["interpolation"] = c.interpolation;
      a["channels"].push_back({{"sampler", a["samplers"].size()}, {"target", {{"node", c.node}, {"path", c.path}}}});
      a["samplers"].push_back(s);
    }
    doc_["animations"].push_back(a);
  }

  Json& doc() { return doc_; }
  const Bytes& bin() const { return bin_; }

  // The finished JSON with buffer 0 as a data: URI, as an external file name, or (uri empty) for
  // a GLB's BIN chunk.
  std::string json(const std::string& uri) const {
    Json d = doc_;
    d["scene"] = 0;
    d["scenes"] = Json::array({{{"nodes", scene_nodes_}}});
    Json buffer = {{"byteLength", bin_.size()}};
    if (!uri.empty()) buffer["uri"] = uri;
    d["buffers"] = Json::array({buffer});
    return d.dump();
  }
  std::string json_data_uri() const { return json("data:application/octet-stream;base64," + base64(bin_)); }

  std::string glb() const {
    std::string text = json("");
    while (text.size() % 4) text += ' ';
    Bytes bin = bin_;
    while (bin.size() % 4) bin.push_back(0);
    Bytes out;
    put_u32(&out, 0x46546C67u);
    put_u32(&out, 2);
    put_u32(&out, static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    put_u32(&out, static_cast<uint32_t>(text.size()));
    put_u32(&out, 0x4E4F534Au);
    out.insert(out.end(), text.begin(), text.end());
    put_u32(&out, static_cast<uint32_t>(bin.size()));
    put_u32(&out, 0x004E4942u);
    out.insert(out.end(), bin.begin(), bin.end());
    return std::string(out.begin(), out.end());
  }

 private:
  int add(const Bytes& raw, int component_type, bool normalized, const char* type, int components, int bytes_per,
          int stride, int lead, bool tight) {
    while (bin_.size() % 4) bin_.push_back(0);
    const size_t offset = bin_.size();
    const size_t element = static_cast<size_t>(components * bytes_per);
    const size_t count = raw.size() / element;
    bin_.insert(bin_.end(), static_cast<size_t>(lead), 0xEE);
    for (size_t e = 0; e < count; ++e) {
      bin_.insert(bin_.end(), raw.begin() + static_cast<std::ptrdiff_t>(e * element),
                  raw.begin() + static_cast<std::ptrdiff_t>((e + 1) * element));
      if (stride > 0 && (e + 1 < count || !tight)) bin_.insert(bin_.end(), static_cast<size_t>(stride) - element, 0xEE);
    }
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin_.size() - offset}};
    if (stride > 0) view["byteStride"] = stride;
    doc_["bufferViews"].push_back(view);
    Json acc = {{"bufferView", doc_["bufferViews"].size() - 1},
                {"componentType", component_type},
                {"count", count},
                {"type", type}};
    if (lead > 0) acc["byteOffset"] = lead;
    if (normalized) acc["normalized"] = true;
    doc_["accessors"].push_back(acc);
    return static_cast<int>(doc_["accessors"].size()) - 1;
  }

  Json doc_ = Json::object();
  Bytes bin_;
  std::vector<int> scene_nodes_;
};

// What Assimp reports for one clip: its name, and per channel the node name with its key counts.
struct AssimpClip {
  std::string name;
  std::multiset<std::string> nodes;
  std::map<std::string, std::map<char, unsigned>> keys;  // node -> path -> key count
};

bool assimp_clips(const std::string& path, std::vector<AssimpClip>* clips, std::string* error) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene) {
    *error = importer.GetErrorString();
    return false;
  }
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation* anim = scene->mAnimations[a];
    AssimpClip clip;
    clip.name = std::string(anim->mName.data, anim->mName.length);
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      const std::string node(ch->mNodeName.data, ch->mNodeName.length);
      clip.nodes.insert(node);
      clip.keys[node] = {{'t', ch->mNumPositionKeys}, {'r', ch->mNumRotationKeys}, {'s', ch->mNumScalingKeys}};
    }
    clips->push_back(clip);
  }
  return true;
}

// Checks that the reader and Assimp agree on clip order, names and channel node names, and that
// every animated path has as many keys in Assimp as the reader's key_count.
void expect_matches_assimp(const std::string& path, const std::vector<GltfAnimationModes>& modes) {
  std::vector<AssimpClip> clips;
  std::string error;
  ASSERT_TRUE(assimp_clips(path, &clips, &error)) << error;
  ASSERT_EQ(clips.size(), modes.size());
  for (size_t a = 0; a < modes.size(); ++a) {
    SCOPED_TRACE("animation " + std::to_string(a) + " '" + modes[a].name + "'");
    EXPECT_EQ(clips[a].name, modes[a].name);
    // Assimp has one channel per target node; the reader one per node and path.
    std::map<uint32_t, std::string> by_node;
    for (const GltfChannelMode& c : modes[a].channels) by_node[c.node_index] = c.node_name;
    std::multiset<std::string> names;
    for (const auto& entry : by_node) names.insert(entry.second);
    EXPECT_EQ(clips[a].nodes, names);
    for (const GltfChannelMode& c : modes[a].channels) {
      const auto it = clips[a].keys.find(c.node_name);
      ASSERT_NE(it, clips[a].keys.end()) << c.node_name;
      EXPECT_EQ(it->second.at(c.path), c.key_count) << c.node_name << " " << c.path;
    }
  }
}

const char* mode_name(rig::Interpolation i) {
  switch (i) {
    case rig::Interpolation::kLinear:
      return "LINEAR";
    case rig::Interpolation::kStep:
      return "STEP";
    case rig::Interpolation::kCubicSpline:
      return "CUBICSPLINE";
  }
  return "?";
}

void expect_tangent_counts(const GltfChannelMode& c) {
  const bool cubic = c.interpolation == rig::Interpolation::kCubicSpline;
  const size_t vec = cubic && c.path != 'r' ? c.key_count : 0;
  const size_t rot = cubic && c.path == 'r' ? c.key_count : 0;
  EXPECT_EQ(c.in_tangents.size(), vec);
  EXPECT_EQ(c.out_tangents.size(), vec);
  EXPECT_EQ(c.rotation_in_tangents.size(), rot);
  EXPECT_EQ(c.rotation_out_tangents.size(), rot);
}

// ---- InterpolationTest (Khronos sample) ----

std::string interpolation_test() {
  return shared_models() + "/interpolation_test.gltf";
}

TEST(GltfSamplersInterpolationTest, ModesNodesAndTangentCounts) {
  const std::string path = interpolation_test();
  SKIP_UNLESS_EXISTS(path);
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  EXPECT_EQ(error, "");
  using I = rig::Interpolation;
  struct Expected {
    const char* name;
    const char* node;
    char path;
    I mode;
  };
  // From the file's JSON. "Linear Scale" really has a CUBICSPLINE sampler in this sample file.
  const Expected expected[] = {
      {"Step Scale", "Cube", 's', I::kStep},
      {"Linear Scale", "Cube.001", 's', I::kCubicSpline},
      {"CubicSpline Scale", "Cube.002", 's', I::kCubicSpline},
      {"Step Rotation", "Cube.003", 'r', I::kStep},
      {"CubicSpline Rotation", "Cube.004", 'r', I::kCubicSpline},
      {"Linear Rotation", "Cube.005", 'r', I::kLinear},
      {"Step Translation", "Cube.006", 't', I::kStep},
      {"CubicSpline Translation", "Cube.008", 't', I::kCubicSpline},
      {"Linear Translation", "Cube.009", 't', I::kLinear},
  };
  ASSERT_EQ(modes.size(), 9u);
  for (size_t a = 0; a < 9; ++a) {
    SCOPED_TRACE(expected[a].name);
    EXPECT_EQ(modes[a].name, expected[a].name);
    ASSERT_EQ(modes[a].channels.size(), 1u);
    const GltfChannelMode& c = modes[a].channels[0];
    EXPECT_EQ(c.node_name, expected[a].node);
    EXPECT_EQ(c.path, expected[a].path);
    EXPECT_STREQ(mode_name(c.interpolation), mode_name(expected[a].mode));
    EXPECT_EQ(c.key_count, 5u);
    expect_tangent_counts(c);
  }
}

TEST(GltfSamplersInterpolationTest, NodeNamesOrderAndKeyCountsMatchAssimp) {
  const std::string path = interpolation_test();
  SKIP_UNLESS_EXISTS(path);
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  expect_matches_assimp(path, modes);
}

// Assimp keeps one key per input time and, for CUBICSPLINE, the middle (value) element: the
// translation and scale tangents in this file are all zero, Assimp's keys are not.
TEST(GltfSamplersInterpolationTest, AssimpKeepsOnlyTheValuesOfCubicSplineKeys) {
  const std::string path = interpolation_test();
  SKIP_UNLESS_EXISTS(path);
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.size(), 9u);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 9u);

  const GltfChannelMode& translation = modes[7].channels.at(0);  // CubicSpline Translation
  ASSERT_EQ(translation.in_tangents.size(), 5u);
  const aiNodeAnim* t = scene->mAnimations[7]->mChannels[0];
  ASSERT_EQ(t->mNumPositionKeys, 5u);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(translation.in_tangents[k], glm::vec3(0.0f));
    EXPECT_EQ(translation.out_tangents[k], glm::vec3(0.0f));
    EXPECT_GT(t->mPositionKeys[k].mValue.y, 5.0f);  // the value element: y goes 6.6, 10, 6, 10, 6
  }
  EXPECT_NEAR(t->mPositionKeys[1].mValue.y, 10.0f, 1e-5f);

  const GltfChannelMode& scale = modes[2].channels.at(0);  // CubicSpline Scale
  const aiNodeAnim* s = scene->mAnimations[2]->mChannels[0];
  ASSERT_EQ(s->mNumScalingKeys, 5u);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(scale.in_tangents.at(k), glm::vec3(0.0f));
    EXPECT_GE(s->mScalingKeys[k].mValue.x, 0.5f);
  }

  // Rotation tangents come as glm::quat(w, x, y, z) from glTF's (x, y, z, w); key 1's in-tangent
  // is stored as (0, 0, -0.0478909, 0.9988527), its value (Assimp's key) as (0, 0, -0.3826835, 0.9238796).
  const GltfChannelMode& rotation = modes[4].channels.at(0);  // CubicSpline Rotation
  ASSERT_EQ(rotation.rotation_in_tangents.size(), 5u);
  EXPECT_NEAR(rotation.rotation_in_tangents[1].w, 0.9988527f, 1e-6f);
  EXPECT_NEAR(rotation.rotation_in_tangents[1].z, -0.0478909f, 1e-6f);
  EXPECT_EQ(rotation.rotation_in_tangents[1].x, 0.0f);
  EXPECT_NEAR(rotation.rotation_out_tangents[1].w, 0.9988527f, 1e-6f);
  const aiNodeAnim* r = scene->mAnimations[4]->mChannels[0];
  ASSERT_EQ(r->mNumRotationKeys, 5u);
  EXPECT_NEAR(r->mRotationKeys[1].mValue.w, 0.9238796f, 1e-6f);
  EXPECT_NEAR(r->mRotationKeys[1].mValue.z, -0.3826835f, 1e-6f);
}

// ---- simple_skin (assimp-testmodels): data: URI buffers, unnamed nodes ----

TEST(GltfSamplersSimpleSkin, DataUriBuffersAndUnnamedNode) {
  const std::string path = assimp_models() + "/glTF2/simple_skin/simple_skin.gltf";
  SKIP_UNLESS_EXISTS(path);
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].name, "");
  ASSERT_EQ(modes[0].channels.size(), 1u);
  const GltfChannelMode& c = modes[0].channels[0];
  EXPECT_EQ(c.node_name, "nodes[2]");
  EXPECT_EQ(c.node_index, 2u);
  EXPECT_EQ(c.path, 'r');
  EXPECT_EQ(c.interpolation, rig::Interpolation::kLinear);
  EXPECT_EQ(c.key_count, 12u);
  expect_tangent_counts(c);
  expect_matches_assimp(path, modes);
}

// ---- hand-made files ----

// Nodes without names, with empty and non-string names, and with duplicate names; a channel of
// several nodes and paths; an animation without name or channels.
GltfBuilder naming_file() {
  GltfBuilder b;
  const int parent = b.node({{"name", "A"}, {"children", {1}}});
  b.doc()["nodes"].push_back({{"name", "A"}});  // child of node 0, same name
  const int unnamed = b.node();
  const int empty = b.node({{"name", ""}});
  const int number = b.node({{"name", 7}});
  const int generated_looking = b.node({{"name", "nodes_0"}});
  const int times = b.floats({0.0f, 0.5f, 1.0f}, "SCALAR", 1);
  const int moves = b.floats({0, 0, 0, 1, 2, 3, 4, 5, 6}, "VEC3", 3);
  const int turns = b.floats({0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC4", 4);
  b.animation("zeta", {{1, "translation", times, moves, "STEP"}, {parent, "translation", times, moves, nullptr}});
  b.animation(nullptr, {{unnamed, "rotation", times, turns, "LINEAR"},
                        {empty, "translation", times, moves, "STEP"},
                        {unnamed, "scale", times, moves, nullptr}});
  b.animation("alpha", {});
  b.animation("named",
              {{number, "translation", times, moves, nullptr}, {generated_looking, "scale", times, moves, "STEP"}});
  return b;
}

TEST(GltfSamplersNaming, UnnamedDuplicateAndOddNamesMatchAssimp) {
  const std::string path = temp_prefix() + "naming.gltf";
  write_file(path, naming_file().json_data_uri());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_EQ(modes[0].name, "zeta");
  ASSERT_EQ(modes[0].channels.size(), 2u);
  EXPECT_EQ(modes[0].channels[0].node_name, "A");
  EXPECT_EQ(modes[0].channels[0].node_index, 1u);
  EXPECT_EQ(modes[0].channels[0].interpolation, rig::Interpolation::kStep);
  EXPECT_EQ(modes[0].channels[1].node_name, "A");
  EXPECT_EQ(modes[0].channels[1].interpolation, rig::Interpolation::kLinear);
  EXPECT_EQ(modes[1].name, "");
  ASSERT_EQ(modes[1].channels.size(), 3u);
  EXPECT_EQ(modes[1].channels[0].node_name, "nodes[2]");
  EXPECT_EQ(modes[1].channels[1].node_name, "nodes[3]");
  EXPECT_EQ(modes[1].channels[2].node_name, "nodes[2]");
  EXPECT_EQ(modes[1].channels[2].path, 's');
  EXPECT_EQ(modes[2].name, "alpha");
  EXPECT_TRUE(modes[2].channels.empty());
  ASSERT_EQ(modes[3].channels.size(), 2u);
  EXPECT_EQ(modes[3].channels[0].node_name, "nodes[4]");
  EXPECT_EQ(modes[3].channels[1].node_name, "nodes_0");
  expect_matches_assimp(path, modes);
}

// Assimp's aiString holds 1023 bytes: a longer name is cut to that in the node tree (and, in
// Assimp 5.2.5, left empty in the channel, so such a channel cannot be matched by name).
TEST(GltfSamplersNaming, LongNamesAreCutLikeAssimpsNodeTree) {
  GltfBuilder b;
  const std::string long_name(1500, 'L');
  const int n = b.node({{"name", long_name}});
  const int times = b.floats({0.0f, 1.0f}, "SCALAR", 1);
  const int moves = b.floats({0, 0, 0, 1, 2, 3}, "VEC3", 3);
  b.animation("long", {{n, "translation", times, moves, nullptr}});
  const std::string path = temp_prefix() + "long.gltf";
  write_file(path, b.json_data_uri());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.at(0).channels.size(), 1u);
  EXPECT_EQ(modes[0].channels[0].node_name, long_name.substr(0, 1023));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const aiString& tree_name = scene->mRootNode->mName;  // the only node becomes the root
  EXPECT_EQ(std::string(tree_name.data, tree_name.length), modes[0].channels[0].node_name);
}

// A .glb with its BIN chunk, strided and offset accessors, and cubic-spline tangents to check.
// `tight` ends the strided view right after its last element, as the glTF spec allows (Assimp
// 5.2.5 refuses that: it wants count * byteStride bytes).
GltfBuilder cubic_file(bool tight = false) {
  GltfBuilder b;
  const int mover = b.node({{"name", "mover"}});
  const int turner = b.node({{"name", "turner"}});
  const int times = b.floats({0.0f, 1.0f}, "SCALAR", 1, 0, 8);
  // in, value, out per key, 20 bytes apart
  const int moves = b.floats({-1, -2, -3, 0, 0, 0, 1, 2, 3, 4, 5, 6, 1, 1, 1, 7, 8, 9}, "VEC3", 3, 20, 4, tight);
  // x, y, z, w per element
  const int turns = b.floats({0.1f,  0.2f,  0.3f,  0.4f,  0, 0, 0, 1, 0.5f,  0.6f,  0.7f,  0.8f,
                              -0.1f, -0.2f, -0.3f, -0.4f, 0, 0, 1, 0, -0.5f, -0.6f, -0.7f, -0.8f},
                             "VEC4", 4);
  const int grows = b.floats({0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 2, 2, 2, 0.5f, 0.5f, 0.5f}, "VEC3", 3);
  b.animation("cubic", {{mover, "translation", times, moves, "CUBICSPLINE"},
                        {turner, "rotation", times, turns, "CUBICSPLINE"},
                        {turner, "scale", times, grows, "CUBICSPLINE"}});
  return b;
}

void expect_cubic_file_tangents(const std::vector<GltfAnimationModes>& modes) {
  ASSERT_EQ(modes.size(), 1u);
  ASSERT_EQ(modes[0].channels.size(), 3u);
  const GltfChannelMode& t = modes[0].channels[0];
  EXPECT_EQ(t.node_name, "mover");
  ASSERT_EQ(t.key_count, 2u);
  expect_tangent_counts(t);
  ASSERT_EQ(t.in_tangents.size(), 2u);
  EXPECT_EQ(t.in_tangents[0], glm::vec3(-1, -2, -3));
  EXPECT_EQ(t.out_tangents[0], glm::vec3(1, 2, 3));
  EXPECT_EQ(t.in_tangents[1], glm::vec3(4, 5, 6));
  EXPECT_EQ(t.out_tangents[1], glm::vec3(7, 8, 9));
  const GltfChannelMode& r = modes[0].channels[1];
  EXPECT_EQ(r.path, 'r');
  ASSERT_EQ(r.rotation_in_tangents.size(), 2u);
  expect_tangent_counts(r);
  EXPECT_EQ(r.rotation_in_tangents[0], glm::quat(0.4f, 0.1f, 0.2f, 0.3f));
  EXPECT_EQ(r.rotation_out_tangents[0], glm::quat(0.8f, 0.5f, 0.6f, 0.7f));
  EXPECT_EQ(r.rotation_in_tangents[1], glm::quat(-0.4f, -0.1f, -0.2f, -0.3f));
  EXPECT_EQ(r.rotation_out_tangents[1], glm::quat(-0.8f, -0.5f, -0.6f, -0.7f));
  const GltfChannelMode& s = modes[0].channels[2];
  ASSERT_EQ(s.in_tangents.size(), 2u);
  EXPECT_EQ(s.out_tangents[1], glm::vec3(0.5f));
}

TEST(GltfSamplersFormats, GlbBinChunkStrideAndOffsets) {
  const std::string path = temp_prefix() + "cubic.glb";
  write_file(path, cubic_file().glb());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  expect_cubic_file_tangents(modes);
  expect_matches_assimp(path, modes);
}

// A cubic-spline track whose values are equal at every key but whose tangents are not: Assimp
// hands over the values only, so rig::share_keys first stores the track as one value; restoring
// its tangents must give it one value per key back, and it must play the curve.
TEST(GltfSamplersFormats, CubicTrackOfEqualValuesKeepsItsTangents) {
  GltfBuilder b;
  const int mover = b.node({{"name", "mover"}});
  const int times = b.floats({0.0f, 1.0f}, "SCALAR", 1);
  const int moves = b.floats({-1, -2, -3, 0, 0, 0, 1, 2, 3, 4, 5, 6, 0, 0, 0, 7, 8, 9}, "VEC3", 3);
  b.animation("flat", {{mover, "translation", times, moves, "CUBICSPLINE"}});
  const std::string path = temp_prefix() + "flat_cubic.glb";
  write_file(path, b.glb());
  const io::LoadResult r = io::load_rig(path);
  ASSERT_TRUE(r.ok()) << r.error;
  const int j = rig::find_joint(r.rig->skeleton, "mover");
  ASSERT_GE(j, 0);
  const rig::Clip& c = r.rig->clips.at(0);
  const rig::Track& t = c.joints[static_cast<size_t>(j)].translation;
  ASSERT_EQ(t.count, 2u);
  EXPECT_EQ(t.interpolation, rig::Interpolation::kCubicSpline);
  EXPECT_FALSE(t.constant);
  EXPECT_EQ(c.translation_in_tangents.at(t.value_index(0)), glm::vec3(-1, -2, -3));
  EXPECT_EQ(c.translation_out_tangents.at(t.value_index(1)), glm::vec3(7, 8, 9));
  // Hermite at s = 0.5 between equal values: 0.125 * out0 - 0.125 * in1 (dt = 1 s).
  const rig::JointProbe p = rig::probe_joint(c, r.rig->skeleton, j, 0.5f);
  EXPECT_NEAR(p.translation.result.x, 0.125f * 1 - 0.125f * 4, 1e-6f);
  EXPECT_NEAR(p.translation.result.z, 0.125f * 3 - 0.125f * 6, 1e-6f);
}

// The spec needs byteOffset + (count - 1) * byteStride + element size bytes; Assimp 5.2.5 wants
// count * byteStride and fails to load such a file. The reader follows the spec.
TEST(GltfSamplersFormats, StridedViewEndingAtItsLastElement) {
  const std::string path = temp_prefix() + "tight.glb";
  write_file(path, cubic_file(true).glb());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  expect_cubic_file_tangents(modes);
  Assimp::Importer importer;
  if (importer.ReadFile(path, 0) == nullptr)
    std::printf("(as expected of Assimp 5.2.5, it refuses this file: %s)\n", importer.GetErrorString());
}

TEST(GltfSamplersFormats, ExternalBinRelativeToTheGltf) {
  const GltfBuilder b = cubic_file();
  const std::string prefix = temp_prefix();
  const std::string bin_name = prefix.substr(prefix.find_last_of('/') + 1) + "my data.bin";
  write_file(::testing::TempDir() + bin_name, std::string(b.bin().begin(), b.bin().end()));
  const std::string path = prefix + "external.gltf";
  std::string escaped = bin_name;
  escaped.replace(escaped.find(' '), 1, "%20");
  write_file(path, b.json(escaped));
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  expect_cubic_file_tangents(modes);
}

TEST(GltfSamplersFormats, NormalizedIntegerRotationTangents) {
  GltfBuilder b;
  const int n = b.node({{"name", "n"}});
  const int times = b.floats({0.0f, 1.0f}, "SCALAR", 1);
  // SHORT: in (32767, -32768, 0, 16384), value, out; second key all zero but the value.
  const int shorts = b.ints({32767, -32768, 0, 16384, 0, 0, 0, 32767, -32767, 0, 0, 0,  //
                             0,     0,      0, 0,     0, 0, 0, 32767, 0,      0, 0, 0},
                            5122, 2, "VEC4", 4);
  const int ubytes =
      b.ints({255, 0, 51, 0, 0, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255, 0, 0, 0, 0}, 5121, 1, "VEC4", 4);
  b.animation("short", {{n, "rotation", times, shorts, "CUBICSPLINE"}});
  b.animation("ubyte", {{n, "rotation", times, ubytes, "CUBICSPLINE"}});
  const std::string path = temp_prefix() + "normalized.gltf";
  write_file(path, b.json_data_uri());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.size(), 2u);
  const glm::quat in0 = modes[0].channels.at(0).rotation_in_tangents.at(0);
  EXPECT_FLOAT_EQ(in0.x, 1.0f);
  EXPECT_FLOAT_EQ(in0.y, -1.0f);  // -32768 clamps to -1
  EXPECT_FLOAT_EQ(in0.z, 0.0f);
  EXPECT_NEAR(in0.w, 0.5f, 1e-4f);
  EXPECT_FLOAT_EQ(modes[0].channels[0].rotation_out_tangents.at(0).x, -1.0f);
  const glm::quat u0 = modes[1].channels.at(0).rotation_in_tangents.at(0);
  EXPECT_FLOAT_EQ(u0.x, 1.0f);
  EXPECT_FLOAT_EQ(u0.z, 0.2f);
}

// ---- bad input: false with a reason, never a crash ----

// Reads `path`, expects failure, and returns the reason.
std::string expect_failure(const std::string& path) {
  std::vector<GltfAnimationModes> modes(1);
  std::string error;
  EXPECT_FALSE(read_gltf_sampler_modes(path, &modes, &error)) << path;
  EXPECT_TRUE(modes.empty());
  EXPECT_NE(error, "");
  return error;
}

std::string expect_failure_of_json(const std::string& text, const char* name = "bad.gltf") {
  const std::string path = temp_prefix() + name;
  write_file(path, text);
  return expect_failure(path);
}

TEST(GltfSamplersBadInput, MissingFile) {
  const std::string error = expect_failure(temp_prefix() + "does_not_exist.gltf");
  EXPECT_NE(error.find("cannot read"), std::string::npos) << error;
  expect_failure(::testing::TempDir());  // a folder
}

TEST(GltfSamplersBadInput, InvalidJson) {
  EXPECT_NE(expect_failure_of_json("{\"asset\": {\"version\": \"2.0\"}, ").find("not valid JSON"), std::string::npos);
  expect_failure_of_json("");
  expect_failure_of_json("[1, 2, 3]");
  expect_failure_of_json("{\"asset\": {\"version\": \"1.0\"}, \"animations\": {}}");
  expect_failure_of_json("{\"animations\": []}");
  expect_failure_of_json("\xff\xfe{}");
}

TEST(GltfSamplersBadInput, AccessorPastItsBuffer) {
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][1]["count"] = 7;  // 6 elements are there
    EXPECT_NE(expect_failure_of_json(b.json_data_uri(), "count.gltf").find("needs"), std::string::npos);
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][2]["byteOffset"] = 4;
    expect_failure_of_json(b.json_data_uri(), "offset.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["bufferViews"][3]["byteLength"] = 100000;
    EXPECT_NE(expect_failure_of_json(b.json_data_uri(), "view.gltf").find("runs past"), std::string::npos);
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["bufferViews"][1]["byteOffset"] = uint64_t{1} << 62;  // above 2^53
    expect_failure_of_json(b.json_data_uri(), "huge.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][1]["count"] = uint64_t{1} << 52;  // count * stride would overflow 32 bits
    expect_failure_of_json(b.json_data_uri(), "count_huge.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["bufferViews"][1]["byteStride"] = 8;  // less than a VEC3 float
    expect_failure_of_json(b.json_data_uri(), "stride.gltf");
  }
  {  // the buffer declares more bytes than its data: URI holds
    GltfBuilder b = cubic_file();
    Json d = Json::parse(b.json_data_uri());
    d["buffers"][0]["byteLength"] = b.bin().size() + 4;
    EXPECT_NE(expect_failure_of_json(d.dump(), "short_uri.gltf").find("holds only"), std::string::npos);
  }
  {  // an external .bin shorter than byteLength
    GltfBuilder b = cubic_file();
    const std::string bin = temp_prefix() + "short.bin";
    write_file(bin, std::string(b.bin().begin(), b.bin().begin() + 40));
    expect_failure_of_json(b.json(bin.substr(bin.find_last_of('/') + 1)), "short_bin.gltf");
  }
}

TEST(GltfSamplersBadInput, MissingBufferFile) {
  const std::string error = expect_failure_of_json(cubic_file().json("no_such_file.bin"));
  EXPECT_NE(error.find("no_such_file.bin"), std::string::npos) << error;
  expect_failure_of_json(cubic_file().json("http://example.com/a.bin"), "http.gltf");
  expect_failure_of_json(cubic_file().json(""), "no_uri.gltf");           // no uri outside a .glb
  expect_failure_of_json(cubic_file().json("/dev/zero"), "device.gltf");  // never read: no regular file
  expect_failure_of_json(cubic_file().json("."), "folder.gltf");
}

TEST(GltfSamplersBadInput, TruncatedGlb) {
  const std::string glb = cubic_file().glb();
  const std::string error = expect_failure_of_json(glb.substr(0, glb.size() - 5), "cut.glb");
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  // Writing files is slow on some disks: every size up to 64, then a sample.
  for (size_t size = 0; size < glb.size(); size += size < 64 ? 1 : 29) {
    SCOPED_TRACE(size);
    expect_failure_of_json(glb.substr(0, size), "cut_n.glb");
  }
  std::string lying = glb;  // a JSON chunk length past the end
  lying[12] = '\xff';
  lying[13] = '\xff';
  expect_failure_of_json(lying, "lying.glb");
}

TEST(GltfSamplersBadInput, MalformedAnimations) {
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][1]["componentType"] = 5122;  // SHORT translation: needs KHR_mesh_quantization
    EXPECT_NE(expect_failure_of_json(b.json_data_uri(), "short_t.gltf").find("componentType"), std::string::npos);
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][2]["componentType"] = 5125;  // UNSIGNED_INT rotation
    expect_failure_of_json(b.json_data_uri(), "uint_r.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][2]["componentType"] = 5122;  // SHORT rotation, not normalized
    b.doc()["accessors"][2]["count"] = 6;
    EXPECT_NE(expect_failure_of_json(b.json_data_uri(), "short_r.gltf").find("normalized"), std::string::npos);
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["samplers"][0]["interpolation"] = "LINEAR";  // 6 outputs for 2 keys
    expect_failure_of_json(b.json_data_uri(), "count_mismatch.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["samplers"][0]["interpolation"] = "BEZIER";
    expect_failure_of_json(b.json_data_uri(), "bezier.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["channels"][0]["sampler"] = 9;
    expect_failure_of_json(b.json_data_uri(), "sampler.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["channels"][0]["target"]["node"] = -1;
    expect_failure_of_json(b.json_data_uri(), "node_negative.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["channels"][0]["target"]["node"] = 2;
    expect_failure_of_json(b.json_data_uri(), "node_missing.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["animations"][0]["samplers"][1]["output"] = 0;  // SCALAR times as rotations
    expect_failure_of_json(b.json_data_uri(), "output_type.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    b.doc()["accessors"][0]["type"] = "VEC5";
    expect_failure_of_json(b.json_data_uri(), "type.gltf");
  }
  {
    GltfBuilder b = cubic_file();
    Json d = Json::parse(b.json_data_uri());
    std::string uri = d["buffers"][0]["uri"];
    uri[uri.size() / 2] = '!';
    d["buffers"][0]["uri"] = uri;
    EXPECT_NE(expect_failure_of_json(d.dump(), "base64.gltf").find("base64"), std::string::npos);
  }
}

TEST(GltfSamplersBadInput, WeightsAndExtensionChannelsAreSkipped) {
  GltfBuilder b = cubic_file();
  b.doc()["animations"][0]["channels"][1]["target"]["path"] = "weights";
  b.doc()["animations"][0]["channels"][2]["target"].erase("node");
  const std::string path = temp_prefix() + "skip.gltf";
  write_file(path, b.json_data_uri());
  std::vector<GltfAnimationModes> modes;
  std::string error;
  ASSERT_TRUE(read_gltf_sampler_modes(path, &modes, &error)) << error;
  ASSERT_EQ(modes.size(), 1u);
  ASSERT_EQ(modes[0].channels.size(), 1u);
  EXPECT_EQ(modes[0].channels[0].node_name, "mover");
}

// Random byte changes to a .gltf and a .glb: each read either succeeds or fails with a reason.
TEST(GltfSamplersBadInput, MutatedFilesNeverCrash) {
  const GltfBuilder b = cubic_file();
  const std::string originals[] = {b.json_data_uri(), b.glb()};
  std::mt19937 rng(12345);
  const std::string path = temp_prefix() + "mutated.bin";
  for (const std::string& original : originals) {
    for (int round = 0; round < 150; ++round) {
      std::string bytes = original;
      const int changes = 1 + static_cast<int>(rng() % 4);
      for (int c = 0; c < changes; ++c) bytes[rng() % bytes.size()] = static_cast<char>(rng() & 0xFF);
      write_file(path, bytes);
      std::vector<GltfAnimationModes> modes;
      std::string error;
      const bool ok = read_gltf_sampler_modes(path, &modes, &error);
      EXPECT_EQ(ok, error.empty()) << error;
    }
  }
}

}  // namespace
