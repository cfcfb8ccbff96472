#include "app/inspect_report.h"

#include <gtest/gtest.h>

#include "app/rig_json.h"
#include "app/rig_source.h"

namespace {

TEST(InspectReport, DemoArmReportsEveryScheme) {
  const io::LoadResult loaded = app::load_source("demo:arm");
  ASSERT_TRUE(loaded.ok());
  const app::InspectReport report = app::make_inspect_report(*loaded.rig, rig::Candidates::kBones);
  ASSERT_EQ(report.schemes.size(), 3u);
  EXPECT_EQ(report.schemes[1].stats.max_influences, 1u);  // nearest
  EXPECT_EQ(report.schemes[2].stats.max_influences, 2u);  // two-bone
  const nlohmann::json j = app::to_json(report);
  EXPECT_EQ(j["joints"].size(), 5u);
  EXPECT_EQ(j["clips"][0]["name"], "bend_twist");
  EXPECT_EQ(j["schemes"]["nearest"]["unweighted"], 0);
  const std::string text = app::format_text(report);
  EXPECT_NE(text.find("bend_twist"), std::string::npos);
  EXPECT_NE(text.find("two-bone"), std::string::npos);
}

TEST(RigSource, UnknownDemoFailsWithTheKnownNames) {
  const io::LoadResult r = app::load_source("demo:dragon");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("demo:arm"), std::string::npos);
}

}  // namespace
