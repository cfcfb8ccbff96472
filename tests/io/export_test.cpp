// What export_rig hands back: formats it does not know, and the files of a .gltf. Every model
// read back in every format is export_round_trip_test.cpp.

#include "io/export.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "io/export_names.h"
#include "io/load.h"
#include "io/rig_compare.h"
#include "rig/demo_rig.h"

namespace {

// One animation channel of a .dae as Assimp's Collada writer lays it out: a <source> of key
// times (TIME, in seconds by the Collada spec) and one of 4x4 matrices (16 floats per key).
struct DaeChannel {
  std::string node;
  std::vector<double> times;
  size_t output_floats = 0;
};

// The text of attribute `name` of the tag starting at `at`, or "".
std::string attribute(const std::string& xml, size_t at, const std::string& name) {
  const size_t close = xml.find('>', at);
  const size_t found = xml.find(" " + name + "=\"", at);
  if (found == std::string::npos || found > close) return {};
  const size_t begin = found + name.size() + 3;
  return xml.substr(begin, xml.find('"', begin) - begin);
}

// Every <float_array> whose id ends in "_matrix-input-array" or "_matrix-output-array", paired
// by node: a minimal reading of the XML, enough for the writer's own layout.
std::vector<DaeChannel> dae_channels(const std::string& xml) {
  std::vector<DaeChannel> out;
  const std::string input = "_matrix-input-array", output = "_matrix-output-array";
  for (size_t at = xml.find("<float_array"); at != std::string::npos; at = xml.find("<float_array", at + 1)) {
    const std::string id = attribute(xml, at, "id");
    const size_t text = xml.find('>', at) + 1;
    std::istringstream values(xml.substr(text, xml.find("</float_array>", text) - text));
    std::vector<double> numbers;
    for (double v; values >> v;) numbers.push_back(v);
    const bool is_input = id.size() > input.size() && id.compare(id.size() - input.size(), input.size(), input) == 0;
    const bool is_output =
        id.size() > output.size() && id.compare(id.size() - output.size(), output.size(), output) == 0;
    if (!is_input && !is_output) continue;
    const std::string node = id.substr(0, id.size() - (is_input ? input.size() : output.size()));
    if (is_input) out.push_back({node, numbers, 0});
    if (is_output && !out.empty() && out.back().node == node) out.back().output_floats = numbers.size();
    EXPECT_EQ(attribute(xml, at, "count"), std::to_string(numbers.size())) << id;
  }
  return out;
}

// Collada key times are seconds, every channel has as many matrices as times, and every
// sampler's INPUT names a source that the file has. Assimp 5.2.5's writer wrote the aiNodeAnim
// tick values unconverted (CesiumMan's 2 s clip read back as 2000 s) and left out the sources of
// a channel whose translation, rotation and scale key counts differ while still writing its
// sampler, so its own reader refused the file ("Unable to resolve library reference
// 'spine_matrix-input'"); export_rig bakes every clip to shared key times in seconds.
TEST(Export, ColladaKeyTimesAreSecondsWithOneMatrixEach) {
  std::vector<rig::Rig> rigs(2);
  ASSERT_TRUE(rig::make_demo_rig("arm", &rigs[0]));
  ASSERT_TRUE(rig::make_demo_rig("mannequin", &rigs[1]));
  const io::LoadResult cesium = io::load_rig(std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf");
  if (cesium.ok()) rigs.push_back(*cesium.rig);
  for (const rig::Rig& r : rigs) {
    std::vector<io::ExportedFile> files;
    ASSERT_EQ(io::export_rig(r, testing::TempDir() + "/rig.dae", "collada", &files), "") << r.source;
    ASSERT_EQ(files.size(), 1u);
    const std::string& xml = files[0].bytes;
    const std::vector<DaeChannel> channels = dae_channels(xml);
    ASSERT_EQ(r.clips.size(), 1u) << r.source;
    EXPECT_GE(channels.size(), static_cast<size_t>(std::max(2, r.clips[0].channel_count()))) << r.source;
    for (const DaeChannel& c : channels) {
      ASSERT_FALSE(c.times.empty()) << r.source << " " << c.node;
      EXPECT_NEAR(c.times.front(), 0.0, 1e-6) << r.source << " " << c.node;
      EXPECT_NEAR(c.times.back(), r.clips[0].duration_s, 1e-6) << r.source << " " << c.node;
      EXPECT_TRUE(std::is_sorted(c.times.begin(), c.times.end())) << r.source << " " << c.node;
      EXPECT_EQ(c.output_floats, 16 * c.times.size()) << r.source << " " << c.node;
    }
    for (size_t at = xml.find("semantic=\"INPUT\""); at != std::string::npos;
         at = xml.find("semantic=\"INPUT\"", at + 1)) {
      const std::string source = attribute(xml, xml.rfind('<', at), "source");
      ASSERT_FALSE(source.empty());
      EXPECT_NE(xml.find("<source id=\"" + source.substr(1) + "\""), std::string::npos) << source;
    }
  }
}

// Joint names that are empty, repeated or meet the scene's own node and material names, and a
// clip named like the mesh (which broke the glTF writer: "two objects with the same ID exist"),
// go out under unique names. assbin gives the joints their own names back; the other formats
// give the unique ones (see export_round_trip_test.cpp), and the rig is the same otherwise.
TEST(Export, CollidingNamesGoOutUniqueAndComeBackWhereTheFormatKeepsThem) {
  rig::Rig arm;
  ASSERT_TRUE(rig::make_demo_rig("arm", &arm));
  arm.skeleton.names = {"mesh_0", "", "twin", "twin", "material_0"};
  arm.clips[0].name = arm.meshes[0].name;
  const std::string dir = testing::TempDir() + "/rigscope_export_names_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::pair<const char*, io::IdRules> formats[] = {{"glb", io::IdRules::kGltf},
                                                         {"gltf", io::IdRules::kGltf},
                                                         {"dae", io::IdRules::kCollada},
                                                         {"fbx", io::IdRules::kPlain},
                                                         {"assbin", io::IdRules::kPlain}};
  for (const auto& [extension, rules] : formats) {
    const std::string path = dir + "/arm." + extension;
    std::vector<io::ExportedFile> files;
    std::vector<std::string> notes;
    ASSERT_EQ(io::export_rig(arm, path, io::export_format_for(path), &files, &notes), "") << extension;
    ASSERT_FALSE(notes.empty()) << extension;
    EXPECT_NE(notes[0].find("joint names are empty or taken and made unique ('' -> 'joint_1', 'twin' -> 'twin_1'"),
              std::string::npos)
        << notes[0];
    for (const io::ExportedFile& f : files) std::ofstream(f.path, std::ios::binary) << f.bytes;
    const io::LoadResult back = io::load_rig(path);
    ASSERT_TRUE(back.ok()) << extension << ": " << back.error;
    const io::ExportNames names = io::export_names(arm, rules);
    rig_compare::Expectations expect;
    expect.joint_names = std::string(extension) == "assbin" ? arm.skeleton.names : names.joints;
    EXPECT_EQ(rig_compare::compare(arm, *back.rig, expect).problem, "") << extension;
  }
  std::filesystem::remove_all(dir);
}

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
