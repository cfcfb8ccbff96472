// The weights file's text: written straight into a string, it must be the text of the JSON value
// (a nlohmann::json value's dump(1), built here) byte for byte, on ordinary rigs and on the odd ones.

#include "app/rig_json.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "session/rig_source.h"

namespace {

std::vector<rig::VertexWeights> weights_of(const rig::Rig& r, rig::Scheme scheme) {
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  std::vector<rig::VertexWeights> out;
  for (const rig::Mesh& m : r.meshes) out.push_back(rig::compute_weights(scheme, m, candidates));
  return out;
}

// The weights as a nlohmann::json value, built the plain way: the reference for the text.
nlohmann::json reference_json(const rig::Rig& r, rig::Scheme scheme, rig::Candidates candidates,
                              const std::vector<rig::VertexWeights>& weights) {
  nlohmann::json meshes = nlohmann::json::array();
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& mesh = r.meshes[m];
    const rig::VertexWeights& w = weights[m];
    nlohmann::json vertices = nlohmann::json::array();
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      nlohmann::json inf = nlohmann::json::array();
      for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
        inf.push_back({{"joint", r.skeleton.names[i->joint]}, {"weight", i->weight}});
      const glm::vec3& p = mesh.positions[v];
      vertices.push_back({{"position", {p.x, p.y, p.z}}, {"influences", inf}});
    }
    meshes.push_back({{"name", mesh.name}, {"vertices", vertices}});
  }
  return {{"source", r.source},
          {"scheme", rig::to_string(scheme)},
          {"candidates", candidates == rig::Candidates::kBones ? "bones" : "all"},
          {"meshes", meshes}};
}

void expect_same_text(const rig::Rig& r, rig::Scheme scheme, rig::Candidates candidates,
                      const std::vector<rig::VertexWeights>& w) {
  EXPECT_EQ(app::weights_json_text(r, scheme, candidates, w),
            reference_json(r, scheme, candidates, w).dump(1, ' ', false, nlohmann::json::error_handler_t::replace));
}

TEST(WeightsJsonText, IsTheJsonValuesTextForEveryDemoAndScheme) {
  for (const char* source : {"demo:arm", "demo:mannequin", "demo:tentacle", "synthetic:2000x9"}) {
    const io::LoadResult loaded = session::load_source(source);
    ASSERT_TRUE(loaded.ok()) << loaded.error;
    for (rig::Scheme scheme : {rig::Scheme::kAuthored, rig::Scheme::kNearest, rig::Scheme::kTwoBone})
      for (rig::Candidates c : {rig::Candidates::kBones, rig::Candidates::kAllJoints}) {
        SCOPED_TRACE(std::string(source) + " " + rig::to_string(scheme));
        expect_same_text(*loaded.rig, scheme, c, weights_of(*loaded.rig, scheme));
      }
  }
}

// No meshes; a mesh without vertices; vertices without influences; names to escape; weights and
// positions that are not finite (both print null) or need many digits.
TEST(WeightsJsonText, IsTheJsonValuesTextForEmptyAndOddRigs) {
  rig::Rig r;
  r.source = "C:\\models\\\"odd\"\nname\t\x01";
  r.skeleton.names = {"root", "j\"1\"", "\xc3\xa9l\xc3\xa8ve"};
  expect_same_text(r, rig::Scheme::kAuthored, rig::Candidates::kBones, {});

  rig::Mesh empty;
  empty.name = "";
  rig::Mesh odd;
  odd.name = "odd \"mesh\" caf\xe9";  // Latin-1: not UTF-8
  odd.positions = {{0.1f, -0.0f, 1e-30f},
                   {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 3.0f},
                   {1.0f / 3.0f, 123456789.0f, std::numeric_limits<float>::denorm_min()}};
  rig::WeightsBuilder b;
  b.add(0, 1, 0.1f);
  b.add(0, 2, 0.9f);
  b.add(2, 0, std::numeric_limits<float>::quiet_NaN());  // vertex 1 has none
  odd.authored = b.build(odd.positions.size());
  r.meshes = {empty, odd};
  const std::vector<rig::VertexWeights> w = {empty.authored, odd.authored};
  expect_same_text(r, rig::Scheme::kAuthored, rig::Candidates::kAllJoints, w);
  r.meshes = {odd, empty};
  expect_same_text(r, rig::Scheme::kNearest, rig::Candidates::kBones, {odd.authored, empty.authored});
}

// The inspect report as JSON: joints, clips and per-scheme statistics of the demo arm.
TEST(InspectJson, DemoArmHasItsJointsClipAndSchemes) {
  const io::LoadResult loaded = session::load_source("demo:arm");
  ASSERT_TRUE(loaded.ok());
  const nlohmann::json j = app::to_json(session::make_inspect_report(*loaded.rig, rig::Candidates::kBones));
  EXPECT_EQ(j["joints"].size(), 5u);
  EXPECT_EQ(j["clips"][0]["name"], "bend_twist");
  EXPECT_EQ(j["schemes"]["nearest"]["unweighted"], 0);
  EXPECT_FALSE(j["meshes"][0].contains("texture"));
}

// A mesh's texture is named with its size; a mesh without one has no "texture" key.
TEST(InspectJson, ATexturedMeshNamesItsTextureAndSize) {
  io::LoadResult loaded = session::load_source("demo:arm");
  ASSERT_TRUE(loaded.ok());
  rig::Rig& r = *loaded.rig;
  rig::Texture t;
  t.name = "skin.png";
  t.width = 3;
  t.height = 2;
  t.rgba.assign(3 * 2 * 4, 200);
  r.textures.push_back(t);
  r.meshes.at(0).texture = 0;
  r.meshes[0].uvs.assign(r.meshes[0].vertex_count(), glm::vec2(0.5f));
  ASSERT_EQ(rig::validate(r), "");
  const session::InspectReport report = session::make_inspect_report(r, rig::Candidates::kBones);
  const nlohmann::json j = app::to_json(report);
  EXPECT_EQ(j["meshes"][0]["texture"], (nlohmann::json{{"name", "skin.png"}, {"width", 3}, {"height", 2}}));
  EXPECT_NE(session::format_text(report).find(", texture 'skin.png' 3 x 2\n"), std::string::npos);
}

}  // namespace
