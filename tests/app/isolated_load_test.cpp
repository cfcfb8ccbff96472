#include "app/isolated_load.h"

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "io/test_models.h"

namespace {

const std::string kModels = RIGSCOPE_ASSIMP_MODELS;

TEST(IsolatedLoad, GivesTheSameRigAsLoadingInProcess) {
  for (const test_models::Model& m : test_models::skinned_models()) {
    if (!test_models::available(m)) continue;
    const io::LoadResult here = io::load_rig(m.path);
    const io::LoadResult there = app::load_isolated(m.path, {}, {});
    ASSERT_TRUE(here.ok()) << here.error;
    ASSERT_TRUE(there.ok()) << m.label << ": " << there.error;
    EXPECT_EQ(here.rig->skeleton.names, there.rig->skeleton.names) << m.label;
    EXPECT_EQ(here.rig->skeleton.inverse_bind, there.rig->skeleton.inverse_bind) << m.label;
    ASSERT_EQ(here.rig->meshes.size(), there.rig->meshes.size()) << m.label;
    for (size_t i = 0; i < here.rig->meshes.size(); ++i)
      EXPECT_EQ(here.rig->meshes[i].positions, there.rig->meshes[i].positions) << m.label;
    EXPECT_EQ(here.rig->clips.size(), there.rig->clips.size()) << m.label;
    EXPECT_EQ(here.rig->warnings.size(), there.rig->warnings.size()) << m.label;
  }
}

TEST(IsolatedLoad, PassesTheImportersReasonOn) {
  const io::LoadResult here = io::load_rig("/nonexistent/model.fbx");
  const io::LoadResult there = app::load_isolated("/nonexistent/model.fbx", {}, {});
  EXPECT_FALSE(there.ok());
  EXPECT_EQ(there.error, here.error);
}

// Copies the first `fraction` of a file into the test's temporary directory.
std::string truncated_copy(const std::string& path, double fraction, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string out = ::testing::TempDir() + name;
  std::ofstream(out, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * fraction));
  return out;
}

// Assimp 5.2.5 dereferences past the end of a truncated MD5 mesh: in process this kills the
// caller (docs/ROBUSTNESS.md); isolated it is a sentence.
TEST(IsolatedLoad, AnImporterCrashBecomesAReason) {
  const std::string path = truncated_copy(kModels + "/MD5/SimpleCube.md5mesh", 0.5, "truncated.md5mesh");
  const io::LoadResult r = app::load_isolated(path, {}, {});
  EXPECT_FALSE(r.ok());
  // Under AddressSanitizer the fault is reported and the child aborts (signal 6) instead.
  EXPECT_NE(r.error.find("the importer crashed (signal"), std::string::npos) << r.error;
}

TEST(IsolatedLoad, ARunawayImportIsStoppedAtTheTimeLimit) {
  app::ImportLimits limits;
  limits.timeout_s = 0.0;
  const io::LoadResult r = app::load_isolated(kModels + "/X/Testwuson.X", {}, limits);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("was stopped"), std::string::npos) << r.error;
}

TEST(IsolatedLoad, TheMemoryLimitHolds) {
  app::ImportLimits limits;
  limits.memory_mib = 1;
  const io::LoadResult r = app::load_isolated(kModels + "/X/Testwuson.X", {}, limits);
  EXPECT_FALSE(r.ok());
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's allocator aborts the child when the limit refuses it memory.
  EXPECT_NE(r.error.find("the importer crashed (signal 6"), std::string::npos) << r.error;
#else
  EXPECT_NE(r.error.find("more memory than the import may take (1 MiB)"), std::string::npos) << r.error;
#endif
}

}  // namespace
