#include "app/input_script.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace {

TEST(InputScript, EveryStepParsesAndStepsAreOrderedByFrame) {
  std::vector<app::ScriptStep> steps;
  ASSERT_EQ(app::parse_input_script("# a comment\n"
                                    "3 key shift+right   # with a comment\n"
                                    "\n"
                                    "1 move 10.5 20\n"
                                    "1 click left\n"
                                    "2 press middle\n"
                                    "2 release middle\n"
                                    "4 scroll -2\n"
                                    "5 resize 1280 720\n"
                                    "6 key f1\n"
                                    "6 key a\n",
                                    &steps),
            "");
  ASSERT_EQ(steps.size(), 13u);
  EXPECT_EQ(steps[0].frame, 1);
  EXPECT_EQ(steps[0].event.kind, app::InputEvent::Kind::kCursor);
  EXPECT_EQ(steps[0].event.x, 10.5);
  EXPECT_EQ(steps[1].event.kind, app::InputEvent::Kind::kButton);
  EXPECT_EQ(steps[1].event.action, GLFW_PRESS);
  EXPECT_EQ(steps[2].event.action, GLFW_RELEASE);  // a click is a press and a release
  EXPECT_EQ(steps[3].event.code, GLFW_MOUSE_BUTTON_MIDDLE);
  EXPECT_EQ(steps[5].frame, 3);
  EXPECT_EQ(steps[5].event.code, GLFW_KEY_RIGHT);
  EXPECT_EQ(steps[5].event.mods, GLFW_MOD_SHIFT);
  EXPECT_EQ(steps[7].event.kind, app::InputEvent::Kind::kScroll);
  EXPECT_EQ(steps[7].event.y, -2.0);
  EXPECT_EQ(steps[8].op, app::ScriptStep::Op::kResize);
  EXPECT_EQ(steps[8].width, 1280);
  EXPECT_EQ(steps[9].event.code, GLFW_KEY_F1);
  EXPECT_EQ(steps[11].event.code, GLFW_KEY_A);
}

TEST(InputScript, ABadLineIsNamedAndNothingIsKept) {
  for (const auto& [text, error] : std::vector<std::pair<std::string, std::string>>{
           {"1 move 1 2\nx key a\n", "line 2: expected a frame number"},
           {"0 key a\n", "line 1: the frame must be 1 or more"},
           {"1 key hyper\n", "line 1: unknown key 'hyper'"},
           {"1 key meta+a\n", "line 1: unknown key 'meta+a'"},
           {"1 click thumb\n", "line 1: click needs left, middle or right"},
           {"1 resize 10 10\n", "line 1: resize needs W H, each 64 to 16384"},
           {"1 dance\n", "line 1: unknown step 'dance'"},
           {"1 move 1 2 3\n", "line 1: unexpected '3'"},
           {"7\n", "line 1: expected a step after the frame"}}) {
    std::vector<app::ScriptStep> steps(1);
    EXPECT_EQ(app::parse_input_script(text, &steps), error) << text;
    EXPECT_TRUE(steps.empty());
  }
}

}  // namespace
