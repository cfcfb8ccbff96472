#include "session/isolated_load.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "app/address_sanitizer.h"
#include "io/test_models.h"

namespace {

const std::string kModels = RIGSCOPE_ASSIMP_MODELS;

TEST(IsolatedLoad, GivesTheSameRigAsLoadingInProcess) {
  for (const test_models::Model& m : test_models::skinned_models()) {
    if (!test_models::available(m)) continue;
    const io::LoadResult here = io::load_rig(m.path);
    const io::LoadResult there = session::load_isolated(m.path, {}, {});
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

// The child is the rigscope-import helper this build made (a fresh process, not a fork of a
// threaded one); a helper that gives no answer is a clear failure, not a hang.
TEST(IsolatedLoad, ReadsInTheImportHelper) {
  const std::string helper = session::import_helper_path();
  EXPECT_NE(helper.find("rigscope-import"), std::string::npos) << helper;
  ::setenv("RIGSCOPE_IMPORT_HELPER", "/bin/true", 1);
  const io::LoadResult r = session::load_isolated(kModels + "/X/anim_test.x", {}, {});
  ::unsetenv("RIGSCOPE_IMPORT_HELPER");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("without a complete answer"), std::string::npos) << r.error;
}

TEST(IsolatedLoad, PassesTheImportersReasonOn) {
  const io::LoadResult here = io::load_rig("/nonexistent/model.fbx");
  const io::LoadResult there = session::load_isolated("/nonexistent/model.fbx", {}, {});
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
  const io::LoadResult r = session::load_isolated(path, {}, {});
  EXPECT_FALSE(r.ok());
  // Under AddressSanitizer the fault is reported and the child aborts (signal 6) instead.
  EXPECT_NE(r.error.find("the importer crashed (signal"), std::string::npos) << r.error;
}

// A glTF that fuzz_import made from ../shared/models/rigged_simple.gltf: Assimp's glTF2 importer
// reads through a null pointer on it (tests/assets/fuzz/rigged_simple_gltf2_null_read.txt holds
// the changed bytes, so the model itself stays in ../shared).
TEST(IsolatedLoad, TheGltfCrashTheFuzzerFoundBecomesAReason) {
  const std::string original = std::string(RIGSCOPE_SHARED_MODELS) + "/rigged_simple.gltf";
  if (!test_models::available(original)) GTEST_SKIP() << "no " << original;
  std::ifstream in(original, std::ios::binary);
  ASSERT_TRUE(in) << original << " is there but cannot be read";
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ifstream patch(std::string(RIGSCOPE_TEST_ASSETS) + "/fuzz/rigged_simple_gltf2_null_read.txt");
  ASSERT_TRUE(patch);
  std::string line;
  int changed = 0;
  while (std::getline(patch, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t offset = std::stoul(line.substr(0, line.find(' ')));
    ASSERT_LT(offset, bytes.size());
    bytes[offset] = static_cast<char>(std::stoul(line.substr(line.find(' ') + 1), nullptr, 16));
    ++changed;
  }
  EXPECT_EQ(changed, 35);
  const std::string path = ::testing::TempDir() + "fuzzed_rigged_simple.gltf";
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const io::LoadResult r = session::load_isolated(path, {}, {});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the importer crashed (signal"), std::string::npos) << r.error;
}

TEST(IsolatedLoad, ARunawayImportIsStoppedAtTheTimeLimit) {
  session::ImportLimits limits;
  limits.timeout_s = 0.0;
  const io::LoadResult r = session::load_isolated(kModels + "/X/Testwuson.X", {}, limits);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("was stopped"), std::string::npos) << r.error;
}

// invalid/OutOfMemory.off asks for about 16 GB (Assimp runs for a minute in process); under the
// limit the allocation fails at once. (The child may also reuse heap its parent freed, so a
// small budget on an ordinary file proves nothing.)
TEST(IsolatedLoad, TheMemoryLimitHolds) {
  session::ImportLimits limits;
  limits.memory_mib = 64;
  const io::LoadResult r = session::load_isolated(kModels + "/invalid/OutOfMemory.off", {}, limits);
  EXPECT_FALSE(r.ok());
#if RIGSCOPE_ADDRESS_SANITIZER
  // AddressSanitizer's operator new cannot throw: when the limit refuses it memory it reports
  // and aborts the child (allocator_may_return_null covers only malloc and nothrow new).
  EXPECT_NE(r.error.find("the importer crashed (signal 6"), std::string::npos) << r.error;
#else
  EXPECT_NE(r.error.find("more memory than the import may take (64 MiB)"), std::string::npos) << r.error;
#endif
}

}  // namespace
