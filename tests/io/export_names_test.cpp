// export_names: only names that are empty or taken change, the same way every time, and never
// into a name that another node keeps.

#include "io/export_names.h"

#include <gtest/gtest.h>

namespace {

rig::Rig rig_with(const std::vector<std::string>& joints, const std::vector<std::string>& clips = {},
                  const std::vector<std::string>& meshes = {}) {
  rig::Rig r;
  for (size_t j = 0; j < joints.size(); ++j) {
    r.skeleton.names.push_back(joints[j]);
    r.skeleton.parents.push_back(static_cast<int>(j) - 1);
  }
  for (const std::string& c : clips) {
    r.clips.emplace_back();
    r.clips.back().name = c;
  }
  for (const std::string& m : meshes) {
    r.meshes.emplace_back();
    r.meshes.back().name = m;
  }
  return r;
}

using Names = std::vector<std::string>;

TEST(ExportNames, UniqueNamesAreKept) {
  const rig::Rig r = rig_with({"hip", "knee", "foot"}, {"walk", "run"}, {"body"});
  for (io::IdRules rules : {io::IdRules::kPlain, io::IdRules::kGltf, io::IdRules::kCollada}) {
    const io::ExportNames n = io::export_names(r, rules);
    EXPECT_EQ(n.joints, r.skeleton.names);
    EXPECT_EQ(n.clips, Names({"walk", "run"}));
    EXPECT_EQ(n.root, "rigscope_root");
    EXPECT_EQ(n.mesh_nodes, Names({"mesh_0"}));
    EXPECT_EQ(n.joint_renamed, std::vector<bool>(3, false));
  }
}

TEST(ExportNames, TakenAndEmptyJointNamesChangeAndNoKeptNameIsTakenOver) {
  const rig::Rig r = rig_with({"a", "", "a", "a_1", "a", ""});
  const io::ExportNames n = io::export_names(r, io::IdRules::kPlain);
  EXPECT_EQ(n.joints, Names({"a", "joint_1", "a_2", "a_1", "a_3", "joint_5"}));
  EXPECT_EQ(n.joint_renamed, std::vector<bool>({false, true, true, false, true, true}));
  const io::ExportNames again = io::export_names(r, io::IdRules::kPlain);
  EXPECT_EQ(again.joints, n.joints);
}

TEST(ExportNames, SceneNodesGiveWayToJoints) {
  const rig::Rig r = rig_with({"rigscope_root", "mesh_0", "mesh_1_1"}, {}, {"x", "y"});
  const io::ExportNames n = io::export_names(r, io::IdRules::kPlain);
  EXPECT_EQ(n.joints, r.skeleton.names);
  EXPECT_EQ(n.root, "rigscope_root_1");
  EXPECT_EQ(n.mesh_nodes, Names({"mesh_0_1", "mesh_1"}));
}

TEST(ExportNames, GltfReservesMaterialIdsAndMakesClipIdsUnique) {
  const rig::Rig r =
      rig_with({"material_0", "arm"}, {"", "walk", "walk", "walk_1", "arm", "body_accessor", "", "run"}, {"body"});
  const io::ExportNames n = io::export_names(r, io::IdRules::kGltf);
  EXPECT_EQ(n.joints, Names({"material_0_1", "arm"}));
  // walk_1 would be the id of channel 1 of "walk"; body_accessor one of the mesh's accessors.
  EXPECT_EQ(n.clips, Names({"clip_0", "walk", "walk-1", "walk_1-1", "arm-1", "body_accessor-1", "clip_6", "run"}));
  // One material per mesh: with two meshes "material_1" is an id too.
  EXPECT_EQ(io::export_names(rig_with({"material_1"}, {}, {"body"}), io::IdRules::kGltf).joints, Names({"material_1"}));
  EXPECT_EQ(io::export_names(rig_with({"material_1"}, {}, {"a", "b"}), io::IdRules::kGltf).joints,
            Names({"material_1_1"}));
  // Other formats keep clip names, and do not reserve the material's id.
  const io::ExportNames plain = io::export_names(r, io::IdRules::kPlain);
  EXPECT_EQ(plain.joints, r.skeleton.names);
  EXPECT_EQ(plain.clips[2], "walk");
}

TEST(ExportNames, ColladaComparesTheIdsNamesBecome) {
  EXPECT_EQ(io::collada_id("hip"), "hip");
  EXPECT_EQ(io::collada_id("1st"), "_1st");
  EXPECT_EQ(io::collada_id("a b"), "aWb");  // ' ' is 32: the table's 33rd character
  EXPECT_EQ(io::collada_id("nodes[0]"), "nodesP0R");
  EXPECT_EQ(io::collada_id("\xc3\xa9t\xc3\xa9"), "_\x01\x01t\x01\x01");
  const rig::Rig r = rig_with({"aWb", "a b", "a.b"});
  EXPECT_EQ(io::export_names(r, io::IdRules::kCollada).joints, Names({"aWb", "a b_1", "a.b"}));
  EXPECT_EQ(io::export_names(r, io::IdRules::kPlain).joints, r.skeleton.names);
}

}  // namespace
