#include "session/missing_parts.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "session/rig_source.h"

namespace {

std::vector<std::string> missing_of(const std::string& source) {
  const io::LoadResult r = session::load_source(source);
  EXPECT_TRUE(r.ok()) << source << ": " << r.error;
  if (!r.ok()) return {};
  const char* parts[session::kMaxMissingParts];
  const int n = session::missing_parts(*r.rig, parts);
  return std::vector<std::string>(parts, parts + n);
}

bool starts(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(MissingParts, ARiggedAnimatedModelLacksNothing) {
  EXPECT_TRUE(missing_of("demo:arm").empty());
}

TEST(MissingParts, AStaticMeshHasNoSkinAndNoAnimation) {
  const auto m = missing_of(std::string(RIGSCOPE_ASSIMP_MODELS) + "/OBJ/box.obj");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE(starts(m[0], "No skin"));
  EXPECT_TRUE(starts(m[1], "No animation"));
}

TEST(MissingParts, ASkeletonWithoutMesh) {
  const auto m = missing_of(std::string(RIGSCOPE_TEST_ASSETS) + "/skeleton_only.gltf");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(starts(m[0], "No mesh"));
}

TEST(MissingParts, ASceneWithoutNodesHasNothing) {
  const auto m = missing_of(std::string(RIGSCOPE_ASSIMP_MODELS) + "/glTF2/TestNoRootNode/SceneWithoutNodes.gltf");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(starts(m[0], "No mesh"));
  EXPECT_TRUE(starts(m[1], "No skeleton"));
  EXPECT_TRUE(starts(m[2], "No animation"));
}

}  // namespace
