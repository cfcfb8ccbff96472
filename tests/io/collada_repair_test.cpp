// separate_collada_clip_ids: the second and later clips get ids of their own; nothing else moves.

#include "io/collada_repair.h"

#include <gtest/gtest.h>

namespace {

// Two clips animating one node, laid out as Assimp's Collada writer does.
std::string clip(const std::string& name) {
  return "<animation id=\"" + name + "\" name=\"" + name +
         "\">\n"
         "<source id=\"hip_matrix-input\"><float_array id=\"hip_matrix-input-array\" count=\"1\">0</float_array>"
         "<accessor source=\"#hip_matrix-input-array\" count=\"1\" stride=\"1\"/></source>\n"
         "<sampler id=\"hip_matrix-sampler\"><input semantic=\"INPUT\" source=\"#hip_matrix-input\"/></sampler>\n"
         "<channel source=\"#hip_matrix-sampler\" target=\"hip/matrix\"/>\n"
         "</animation>\n";
}

TEST(ColladaRepair, LaterClipsGetIdsOfTheirOwn) {
  const std::string before = "<node id=\"hip\" sid=\"hip\"/>\n<library_animations>\n";
  const std::string xml = before + clip("walk") + clip("run") + "</library_animations>";
  const std::string out = io::detail::separate_collada_clip_ids(xml);
  const std::string run = out.substr(out.find("<animation id=\"run\""));
  EXPECT_EQ(out.substr(0, before.size() + clip("walk").size()), before + clip("walk"));
  EXPECT_NE(run.find("<source id=\"hip_matrix-input-clip1\">"), std::string::npos) << run;
  EXPECT_NE(run.find("<float_array id=\"hip_matrix-input-array-clip1\""), std::string::npos) << run;
  EXPECT_NE(run.find("source=\"#hip_matrix-input-array-clip1\""), std::string::npos) << run;
  EXPECT_NE(run.find("<sampler id=\"hip_matrix-sampler-clip1\">"), std::string::npos) << run;
  EXPECT_NE(run.find("<channel source=\"#hip_matrix-sampler-clip1\" target=\"hip/matrix\"/>"), std::string::npos)
      << run;
  EXPECT_NE(run.find("<animation id=\"run\" name=\"run\">"), std::string::npos) << run;
  EXPECT_EQ(io::detail::separate_collada_clip_ids(before + clip("walk")), before + clip("walk"));
}

}  // namespace
