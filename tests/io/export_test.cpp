// Exported rigs read back through Assimp and rigscope's loader give the same rig: geometry,
// weights, joints and poses through the clip.

#include "io/export.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/load.h"
#include "rig/demo_rig.h"
#include "rig/pose.h"
#include "rig/skinning.h"

namespace {

// Exports into memory and writes the files as they come (the test owns the folder).
std::string export_to_disk(const rig::Rig& rig, const std::string& path, const std::string& format) {
  std::vector<io::ExportedFile> files;
  const std::string error = io::export_rig(rig, path, format, &files);
  for (const io::ExportedFile& f : files) std::ofstream(f.path, std::ios::binary) << f.bytes;
  return error;
}

// Collada is left out: Assimp 5.2.5 reads back its own Collada export of an animated rig as
// "Unable to resolve library reference 'spine_matrix-input'".
class ExportRoundTrip : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ExportRoundTrip, ReloadedRigPosesLikeTheOriginal) {
  const auto [demo, extension] = GetParam();
  rig::Rig original;
  ASSERT_TRUE(rig::make_demo_rig(demo, &original));
  const std::string path = testing::TempDir() + "/rigscope_export_" + std::to_string(getpid()) + "_" + demo + extension;
  const std::string format = io::export_format_for(path);
  ASSERT_FALSE(format.empty());
  ASSERT_EQ(export_to_disk(original, path, format), "");
  const io::LoadResult loaded = io::load_rig(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& back = *loaded.rig;
  ASSERT_EQ(back.meshes.size(), original.meshes.size());
  ASSERT_EQ(back.clips.size(), original.clips.size());
  EXPECT_NEAR(back.clips[0].duration_s, original.clips[0].duration_s, 1e-4f);
  const rig::Mesh& a = original.meshes[0];
  const rig::Mesh& b = back.meshes[0];
  ASSERT_EQ(b.vertex_count(), a.vertex_count());
  ASSERT_EQ(b.triangle_count(), a.triangle_count());
  for (size_t v = 0; v < a.vertex_count(); ++v) ASSERT_LE(glm::length(a.positions[v] - b.positions[v]), 1e-5f) << v;

  // Skinned through the clip, the reloaded mesh lands where the original does.
  rig::Pose pa, pb;
  pa.reset(original.skeleton, &original.clips[0]);
  pb.reset(back.skeleton, &back.clips[0]);
  std::vector<glm::vec3> sa(a.vertex_count()), sb(b.vertex_count());
  for (float t : {0.0f, 0.37f, 0.8f}) {
    pa.evaluate(original.skeleton, original.clips[0], t, false);
    pb.evaluate(back.skeleton, back.clips[0], t, false);
    rig::skin_linear_blend(pa.skinning().data(), original.skeleton.joint_count(), a.authored, a.positions.data(),
                           nullptr, a.vertex_count(), sa.data(), nullptr);
    rig::skin_linear_blend(pb.skinning().data(), back.skeleton.joint_count(), b.authored, b.positions.data(), nullptr,
                           b.vertex_count(), sb.data(), nullptr);
    float worst = 0.0f;
    for (size_t v = 0; v < sa.size(); ++v) worst = std::max(worst, glm::length(sa[v] - sb[v]));
    EXPECT_LE(worst, 1e-4f) << demo << extension << " at " << t << " s";
  }
}

INSTANTIATE_TEST_SUITE_P(Demos, ExportRoundTrip,
                         ::testing::Values(std::make_pair("arm", ".glb"), std::make_pair("arm", ".assbin"),
                                           std::make_pair("mannequin", ".glb"),
                                           std::make_pair("tentacle", ".glb")),
                         [](const auto& p) {
                           return std::string(p.param.first) + "_" + std::string(p.param.second + 1);
                         });

TEST(Export, UnknownFormatsFail) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  EXPECT_EQ(io::export_format_for("x.unknown"), "");
  std::vector<io::ExportedFile> files;
  EXPECT_NE(io::export_rig(arm, testing::TempDir() + "/x.bin", "no-such-format", &files), "");
  EXPECT_TRUE(files.empty());
}

}  // namespace

namespace {

// A .gltf comes with its buffer: both are handed back, the buffer named beside the main file and
// referenced by that name, and nothing is written to disk by the export itself.
TEST(Export, GltfComesBackAsTwoFilesInMemory) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  const std::string dir = testing::TempDir() + "/rigscope_export_mem_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  std::vector<io::ExportedFile> files;
  ASSERT_EQ(io::export_rig(arm, dir + "/arm.gltf", "gltf2", &files), "");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].path, dir + "/arm.gltf");
  EXPECT_EQ(files[1].path, dir + "/arm.bin");
  EXPECT_NE(files[0].bytes.find("\"arm.bin\""), std::string::npos);
  EXPECT_FALSE(files[1].bytes.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
