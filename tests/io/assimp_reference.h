#pragma once
// An independent reference written for the tests: a plain recursive evaluation over Assimp's own
// node tree, looking channels up by name and keys by linear scan, with Assimp's own math. It
// shares no code with src/ so that agreement means something.

#include <map>
#include <memory>
#include <string>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <gtest/gtest.h>

#include "io/load.h"
#include "io/test_models.h"

namespace reference {

// Imports `path` with the settings rigscope uses (no post-processing, Collada names, FBX pivots
// folded unless `preserve_fbx_pivots`, no invented skeleton mesh). Returns null when Assimp
// refuses it.
const aiScene* import(Assimp::Importer* importer, const std::string& path, bool preserve_fbx_pivots = false);

// Global transform of every node at `time_s` of animation `anim` (null: the rest pose), keyed by
// node name; the first node of a name in depth-first order wins, as in rigscope.
std::map<std::string, aiMatrix4x4> globals_at(const aiScene& scene, const aiAnimation* anim, double time_s);

// The global transform of the first node (depth-first) that holds mesh `mesh`, or identity.
aiMatrix4x4 mesh_node_global(const aiScene& scene, unsigned mesh);

// Diagonal of the bounding box of every mesh's vertices in model space.
float model_size(const aiScene& scene);

// A real model read twice: by Assimp directly (the reference) and by rigscope.
struct ModelPair {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  io::LoadResult loaded;
  float size = 1.0f;  // model_size(*scene)
};

// Reads `path` both ways into `pair`; returns an empty string, or why either read failed.
std::string open_pair(const std::string& path, ModelPair* pair);

// A test over every real model: SetUp skips when the file is absent and fails when either
// reader refuses it; the test body reads pair_.
class RealModelTest : public ::testing::TestWithParam<test_models::Model> {
 protected:
  void SetUp() override {
    if (!test_models::available(GetParam())) GTEST_SKIP() << GetParam().path << " is not installed";
    ASSERT_EQ(open_pair(GetParam().path, &pair_), "");
  }
  ModelPair pair_;
};

}  // namespace reference
