#include "app/shortcuts.h"

#include <algorithm>
#include <set>
#include <string>

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "rig/skinning_methods.h"
#include "session/rig_source.h"

namespace {

void load(session::EditorState* s, const std::string& source) {
  session::apply_load_result(s, session::load_source(source), source);
}

TEST(Shortcuts, EveryRowHasKeysAWordAndAnActionAndNoKeyIsBoundTwice) {
  std::set<std::pair<int, int>> bound;
  for (const app::Shortcut& row : app::shortcuts()) {
    EXPECT_GT(std::string(row.keys).size(), 0u);
    EXPECT_GT(std::string(row.what).size(), 0u);
    EXPECT_NE(row.run, nullptr);
    EXPECT_TRUE(bound.insert({row.key, row.mods}).second) << row.keys;
  }
}

// Right steps a frame and pauses; Shift+Right is the next key, not a frame; a held key repeats
// only where the table says so.
TEST(Shortcuts, ArrowsStepFramesAndKeysAndShiftTakesPrecedence) {
  session::EditorState s;
  load(&s, "demo:arm");
  session::select_joint(&s, 2);
  s.playback.set_playing(true);
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_RIGHT, 0, false, &s));
  EXPECT_FALSE(s.playback.playing());
  const double fps = session::clip_fps(*s.session.current_clip());
  EXPECT_FLOAT_EQ(s.playback.time_s(), static_cast<float>(1.0 / fps));
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_RIGHT, 0, true, &s));  // repeats
  EXPECT_FLOAT_EQ(s.playback.time_s(), static_cast<float>(2.0 / fps));
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_LEFT, 0, false, &s));
  EXPECT_FLOAT_EQ(s.playback.time_s(), static_cast<float>(1.0 / fps));
  session::refresh_key_times(&s);
  ASSERT_GE(s.key_times.size(), 2u);
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_RIGHT, GLFW_MOD_SHIFT, false, &s));
  const float next = *std::upper_bound(s.key_times.begin(), s.key_times.end(), static_cast<float>(1.0 / fps));
  EXPECT_FLOAT_EQ(s.playback.time_s(), next);
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_F1, 0, false, &s));
  EXPECT_TRUE(s.show_help);
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_F1, 0, true, &s));  // a held F1 does not flip it back
  EXPECT_TRUE(s.show_help);
  ASSERT_TRUE(app::run_shortcut(GLFW_KEY_ESCAPE, 0, false, &s));
  EXPECT_EQ(s.selected_joint(), -1);
  // Q cycles the skinning methods and comes back round.
  for (size_t i = 1; i <= rig::kSkinningMethodCount; ++i) {
    ASSERT_TRUE(app::run_shortcut(GLFW_KEY_Q, 0, false, &s));
    EXPECT_EQ(s.session.skinning_method(), rig::skinning_methods()[i % rig::kSkinningMethodCount].id);
  }
  EXPECT_FALSE(app::run_shortcut(GLFW_KEY_W, 0, false, &s));
}

}  // namespace
