#include "session/inspect_report.h"

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "session/rig_source.h"

namespace {

TEST(InspectReport, DemoArmReportsEveryScheme) {
  const io::LoadResult loaded = session::load_source("demo:arm");
  ASSERT_TRUE(loaded.ok());
  const session::InspectReport report = session::make_inspect_report(*loaded.rig, rig::Candidates::kBones);
  ASSERT_EQ(report.schemes.size(), rig::kSchemeCount);
  EXPECT_EQ(report.schemes[1].stats.max_influences, 1u);  // nearest
  EXPECT_EQ(report.schemes[2].stats.max_influences, 2u);  // two-bone
  EXPECT_EQ(report.schemes[static_cast<size_t>(rig::Scheme::kSegment)].stats.max_influences, 1u);
  EXPECT_EQ(report.schemes[static_cast<size_t>(rig::Scheme::kTwoSegment)].stats.max_influences, 2u);
  const std::string text = session::format_text(report);
  EXPECT_NE(text.find("bend_twist"), std::string::npos);
  EXPECT_NE(text.find("two-bone"), std::string::npos);
}

// The joints block of an inspect text as (name, parent name) pairs, each parent read from the
// indentation alone: the nearest line above that is one level (two spaces) shallower.
std::vector<std::pair<std::string, std::string>> printed_tree(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> path;  // names of the open ancestors, by depth
  std::istringstream in(text.substr(text.find("\njoints: ") + 1));
  std::string line;
  std::getline(in, line);  // "joints: N (M bones)"
  while (std::getline(in, line) && line.rfind("  ", 0) == 0) {
    const size_t indent = line.find_first_not_of(' ');
    const size_t depth = (indent - 2) / 2;
    const std::string name = line.substr(indent, line.find("  ", indent) - indent);
    path.resize(depth);
    out.emplace_back(name, depth == 0 ? "" : path.back());
    path.push_back(name);
  }
  return out;
}

TEST(InspectReport, MannequinTextShowsEveryJointUnderItsParent) {
  const io::LoadResult loaded = session::load_source("demo:mannequin");
  ASSERT_TRUE(loaded.ok());
  const session::InspectReport report = session::make_inspect_report(*loaded.rig, rig::Candidates::kBones);
  const std::string text = session::format_text(report);
  const std::vector<std::pair<std::string, std::string>> tree = printed_tree(text);
  const std::vector<std::pair<std::string, std::string>> expected = {{"hips", ""},
                                                                     {"spine", "hips"},
                                                                     {"chest", "spine"},
                                                                     {"head", "chest"},
                                                                     {"upper_arm_l", "chest"},
                                                                     {"forearm_l", "upper_arm_l"},
                                                                     {"hand_l", "forearm_l"},
                                                                     {"upper_arm_r", "chest"},
                                                                     {"forearm_r", "upper_arm_r"},
                                                                     {"hand_r", "forearm_r"},
                                                                     {"thigh_l", "hips"},
                                                                     {"shin_l", "thigh_l"},
                                                                     {"foot_l", "shin_l"},
                                                                     {"thigh_r", "hips"},
                                                                     {"shin_r", "thigh_r"},
                                                                     {"foot_r", "shin_r"}};
  EXPECT_EQ(tree, expected) << text;
}

// Every rig rigscope builds prints each joint under its own parent.
TEST(InspectReport, GeneratedRigsPrintEveryJointUnderItsParent) {
  for (const char* source : {"demo:arm", "demo:mannequin", "demo:tentacle", "synthetic:2000x65"}) {
    const io::LoadResult loaded = session::load_source(source);
    ASSERT_TRUE(loaded.ok()) << source << ": " << loaded.error;
    const rig::Skeleton& s = loaded.rig->skeleton;
    const std::vector<std::pair<std::string, std::string>> tree =
        printed_tree(session::format_text(session::make_inspect_report(*loaded.rig, rig::Candidates::kBones)));
    ASSERT_EQ(tree.size(), static_cast<size_t>(s.joint_count())) << source;
    for (int j = 0; j < s.joint_count(); ++j) {
      const int p = s.parents[static_cast<size_t>(j)];
      EXPECT_EQ(tree[static_cast<size_t>(j)].first, s.names[static_cast<size_t>(j)]) << source;
      EXPECT_EQ(tree[static_cast<size_t>(j)].second, p < 0 ? "" : s.names[static_cast<size_t>(p)])
          << source << ": joint " << j;
    }
  }
}

TEST(RigSource, UnknownDemoFailsWithTheKnownNames) {
  const io::LoadResult r = session::load_source("demo:dragon");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("demo:arm"), std::string::npos);
}

}  // namespace
