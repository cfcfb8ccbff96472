// The binary FBX record tree (fbx_records.h) and the repairs of Assimp 5.2.5's FBX
// (fbx_repair.h), checked on hand-made records and on what Assimp's writer really produces.

#include "io/fbx_repair.h"

#include <cmath>
#include <cstring>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "io/fbx_records.h"
#include "io/import_settings.h"

namespace {

using io::detail::FbxFile;
using io::detail::FbxProperty;
using io::detail::FbxRecord;

std::string u64(uint64_t v) {
  return std::string(reinterpret_cast<const char*>(&v), 8);
}
std::string u32(uint32_t v) {
  return std::string(reinterpret_cast<const char*>(&v), 4);
}

// A 7500 record as Assimp 5.2.5 writes it: no null record after the nested ones.
std::string record(size_t at, const std::string& name, const std::string& props, uint64_t count,
                   const std::vector<std::string>& nested = {}) {
  const std::string body = std::string(1, static_cast<char>(name.size())) + name + props;
  std::string kids;
  for (const std::string& k : nested) kids += k;
  return u64(at + 24 + body.size() + kids.size()) + u64(count) + u64(props.size()) + body + kids;
}

std::string header() {
  std::string h = "Kaydara FBX Binary  ";
  h += '\0';
  h += '\x1a';
  h += '\0';
  return h + u32(7500);
}

std::string string_prop(const std::string& s) {
  return "S" + u32(static_cast<uint32_t>(s.size())) + s;
}

TEST(FbxRecords, NestedListsGainTheirNullRecordAndReadBackTheSame) {
  // Top: "Outer" (one string) holding "Inner" (one int64); then "Empty" (no properties).
  const std::string inner_props = "L" + u64(42);
  const std::string outer_props = string_prop("x");
  const size_t outer_at = 27;
  const size_t inner_at = outer_at + 24 + 1 + 5 + outer_props.size();
  const std::string inner = record(inner_at, "Inner", inner_props, 1);
  const std::string outer = record(outer_at, "Outer", outer_props, 1, {inner});
  const std::string empty = record(outer_at + outer.size(), "Empty", "", 0);
  const std::string footer = std::string("\xfa\xbc\xab\x09\xd0\xc8\xd4\x66", 8) + std::string(20, '\0');
  const std::string raw = header() + outer + empty + footer;

  FbxFile file;
  ASSERT_EQ(io::detail::read_fbx(raw, &file), "");
  EXPECT_EQ(file.version, 7500u);
  ASSERT_EQ(file.records.size(), 2u);
  ASSERT_EQ(file.records[0].children.size(), 1u);
  EXPECT_EQ(file.records[0].children[0].name, "Inner");
  EXPECT_EQ(file.records[0].children[0].properties, inner_props);
  EXPECT_EQ(file.footer, footer);

  const std::string written = io::detail::write_fbx(file);
  // One null record closing Outer's list, one for Empty, one for the top level: 3 x 25 bytes.
  EXPECT_EQ(written.size(), raw.size() + 75);
  FbxFile again;
  ASSERT_EQ(io::detail::read_fbx(written, &again), "");
  ASSERT_EQ(again.records.size(), 2u);
  EXPECT_EQ(again.records[0].children[0].properties, inner_props);
  EXPECT_EQ(again.footer, footer);
  EXPECT_EQ(io::detail::write_fbx(again), written);  // a file with its null records is kept as it is

  std::vector<FbxProperty> props;
  ASSERT_TRUE(io::detail::split_properties(outer_props + inner_props, &props));
  ASSERT_EQ(props.size(), 2u);
  EXPECT_EQ(props[0].type, 'S');
  EXPECT_EQ(props[0].size, 1u);
  EXPECT_EQ(props[1].type, 'L');
  EXPECT_FALSE(io::detail::split_properties("S" + u32(99), &props));

  EXPECT_NE(io::detail::read_fbx("not fbx", &again), "");
  std::string broken = written;
  broken[27 + 24 + 1 + 5 + outer_props.size() + 3] = '\x7f';  // Inner ends far past Outer now
  EXPECT_NE(io::detail::read_fbx(broken, &again), "");
}

// A two-bone scene whose mesh is bound where the bones do not rest, with a clip of 1.25 s that
// turns the second bone across 180 degrees and scales it.
aiScene* bound_away_from_rest() {
  auto* scene = new aiScene();
  scene->mRootNode = new aiNode("root");
  aiNode* a = new aiNode("a");
  aiNode* b = new aiNode("b");
  aiNode* holder = new aiNode("holder");
  b->mTransformation = aiMatrix4x4(aiVector3D(1.0f), aiQuaternion(), aiVector3D(1, 0, 0));
  a->addChildren(1, &b);
  aiNode* top[2] = {a, holder};
  scene->mRootNode->addChildren(2, top);
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  auto* mesh = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { mesh };
  holder->mNumMeshes = 1;
  holder->mMeshes = new unsigned[1]{0};
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = 3;
  mesh->mVertices = new aiVector3D[3]{{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  mesh->mNumFaces = 1;
  mesh->mFaces = new aiFace[1];
  mesh->mFaces[0].mNumIndices = 3;
  mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
  mesh->mNumBones = 2;
  mesh->mBones = new aiBone*[2];
  for (unsigned k = 0; k < 2; ++k) {
    auto* bone = new aiBone();
    bone->mName = k == 0 ? "a" : "b";
    // Bound 3 units up from where the bones rest.
    bone->mOffsetMatrix = aiMatrix4x4(aiVector3D(1.0f), aiQuaternion(), aiVector3D(-static_cast<float>(k), -3, 0));
    bone->mNumWeights = 1;
    bone->mWeights = new aiVertexWeight[1]{aiVertexWeight(k, 1.0f)};
    mesh->mBones[k] = bone;
  }
  auto* anim = new aiAnimation();
  anim->mName = "turn";
  anim->mTicksPerSecond = 1.0;
  anim->mDuration = 1.25;
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation* [1] { anim };
  auto* ch = new aiNodeAnim();
  ch->mNodeName = "b";
  anim->mNumChannels = 1;
  anim->mChannels = new aiNodeAnim* [1] { ch };
  const double times[3] = {0.0, 0.5, 1.25};
  const float angles[3] = {0.0f, 2.8f, 3.5f};  // the second step crosses 180 degrees
  ch->mNumPositionKeys = ch->mNumRotationKeys = ch->mNumScalingKeys = 3;
  ch->mPositionKeys = new aiVectorKey[3];
  ch->mRotationKeys = new aiQuatKey[3];
  ch->mScalingKeys = new aiVectorKey[3];
  for (int k = 0; k < 3; ++k) {
    ch->mPositionKeys[k] = aiVectorKey(times[k], aiVector3D(1, 0, 0));
    ch->mRotationKeys[k] = aiQuatKey(times[k], aiQuaternion(aiVector3D(0, 0, 1), angles[k]));
    ch->mScalingKeys[k] = aiVectorKey(times[k], aiVector3D(1.0f + static_cast<float>(k)));
  }
  return scene;
}

const aiScene* read(Assimp::Importer* importer, const std::string& bytes) {
  io::detail::apply_import_settings(importer, false);  // as io::load_rig
  return importer->ReadFileFromMemory(bytes.data(), bytes.size(), 0, "fbx");
}

TEST(FbxRepair, AssimpReadsBackItsOwnFbxOnlyOnceRepaired) {
  std::unique_ptr<aiScene> scene(bound_away_from_rest());
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "fbx");
  ASSERT_NE(blob, nullptr) << exporter.GetErrorString();
  std::string bytes(static_cast<const char*>(blob->data), blob->size);
  {
    Assimp::Importer importer;
    EXPECT_EQ(read(&importer, bytes), nullptr) << "Assimp 5.2.5 reads its own FBX now: fbx_repair.h is out of date";
  }
  io::detail::FbxRepairs repairs;
  repairs.stack_durations_s = {1.25};
  for (int k = 0; k < 2; ++k) {
    const glm::mat4 link = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(k), 3.0f, 0.0f));
    repairs.binds.push_back({k == 0 ? "a" : "b", link, glm::inverse(link)});
  }
  ASSERT_EQ(io::detail::repair_assimp_fbx(&bytes, repairs), "");
  Assimp::Importer importer;
  const aiScene* back = read(&importer, bytes);
  ASSERT_NE(back, nullptr) << importer.GetErrorString();

  // The clip keeps its length and its keys (none added by a turn the long way round), and its
  // scale keys.
  ASSERT_EQ(back->mNumAnimations, 1u);
  const aiAnimation* anim = back->mAnimations[0];
  EXPECT_NEAR(anim->mDuration / anim->mTicksPerSecond, 1.25, 1e-9);
  const aiNodeAnim* ch = nullptr;
  for (unsigned c = 0; c < anim->mNumChannels; ++c)
    if (std::strcmp(anim->mChannels[c]->mNodeName.C_Str(), "b") == 0) ch = anim->mChannels[c];
  ASSERT_NE(ch, nullptr);
  ASSERT_EQ(ch->mNumRotationKeys, 3u);
  EXPECT_NEAR(ch->mRotationKeys[2].mTime / anim->mTicksPerSecond, 1.25, 1e-6);
  const aiQuaternion want(aiVector3D(0, 0, 1), 3.5f);
  const aiQuaternion& got = ch->mRotationKeys[2].mValue;
  EXPECT_NEAR(std::fabs(want.w * got.w + want.x * got.x + want.y * got.y + want.z * got.z), 1.0, 1e-5);
  ASSERT_EQ(ch->mNumScalingKeys, 3u);
  EXPECT_NEAR(ch->mScalingKeys[2].mValue.x, 3.0f, 1e-5f);

  // The bones are bound where the offset matrices say, not where they rest.
  ASSERT_EQ(back->mNumMeshes, 1u);
  for (unsigned k = 0; k < back->mMeshes[0]->mNumBones; ++k) {
    const aiBone* bone = back->mMeshes[0]->mBones[k];
    const float x = std::strcmp(bone->mName.C_Str(), "a") == 0 ? 0.0f : 1.0f;
    EXPECT_NEAR(bone->mOffsetMatrix.a4, -x, 1e-5f) << bone->mName.C_Str();
    EXPECT_NEAR(bone->mOffsetMatrix.b4, -3.0f, 1e-5f) << bone->mName.C_Str();
  }
}

TEST(FbxRepair, RefusesWhatItCannotFollow) {
  std::string not_fbx = "; FBX 7.5.0 project file (ASCII)";
  EXPECT_NE(io::detail::repair_assimp_fbx(&not_fbx, {}), "");
  EXPECT_EQ(not_fbx, "; FBX 7.5.0 project file (ASCII)");
}

}  // namespace
