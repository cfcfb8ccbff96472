#include "session/playback.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

TEST(Playback, AdvancesOnlyWhilePlaying) {
  session::Playback p;
  p.update(0.5f, 2.0f);
  EXPECT_EQ(p.time_s(), 0.0f);
  p.toggle();
  p.update(0.5f, 2.0f);
  EXPECT_FLOAT_EQ(p.time_s(), 0.5f);
}

TEST(Playback, LoopsForwardAndBackward) {
  session::Playback p;
  p.set_playing(true);
  p.update(2.5f, 2.0f);
  EXPECT_FLOAT_EQ(p.time_s(), 0.5f);
  p.set_speed(-1.0f);
  p.update(1.0f, 2.0f);
  EXPECT_FLOAT_EQ(p.time_s(), 1.5f);
}

TEST(Playback, WithoutLoopStopsAtTheEnds) {
  session::Playback p;
  p.set_loop(false);
  p.set_playing(true);
  p.update(5.0f, 2.0f);
  EXPECT_FLOAT_EQ(p.time_s(), 2.0f);
  EXPECT_FALSE(p.playing());
  p.set_speed(-2.0f);
  p.set_playing(true);
  p.update(5.0f, 2.0f);
  EXPECT_FLOAT_EQ(p.time_s(), 0.0f);
  EXPECT_FALSE(p.playing());
}

TEST(Playback, RejectsBadInput) {
  session::Playback p;
  p.set_playing(true);
  p.update(std::nanf(""), 2.0f);
  EXPECT_EQ(p.time_s(), 0.0f);
  p.update(1.0f, 0.0f);  // zero-length clip
  EXPECT_EQ(p.time_s(), 0.0f);
  p.set_speed(std::nanf(""));
  EXPECT_EQ(p.speed(), 1.0f);
  p.set_speed(50.0f);
  EXPECT_EQ(p.speed(), 10.0f);
  p.set_time(9.0f, 2.0f);
  EXPECT_EQ(p.time_s(), 2.0f);
  p.set_time(-1.0f, 2.0f);
  EXPECT_EQ(p.time_s(), 0.0f);
}

}  // namespace

namespace standing {

// Without loop, playback stops only at the end it moves towards: a frame that does not move it
// (a zero time step, or speed 0) leaves it playing at the start.
TEST(Playback, AFrameThatDoesNotMoveLeavesItPlayingAtTheStart) {
  session::Playback p;
  p.set_loop(false);
  p.set_playing(true);
  p.update(0.0f, 2.0f);
  EXPECT_TRUE(p.playing());
  p.set_speed(0.0f);
  p.update(0.1f, 2.0f);
  EXPECT_TRUE(p.playing());
  EXPECT_EQ(p.time_s(), 0.0f);
  p.set_speed(1.0f);
  p.update(0.5f, 2.0f);
  EXPECT_TRUE(p.playing());
  EXPECT_FLOAT_EQ(p.time_s(), 0.5f);
  p.set_speed(-1.0f);
  p.update(1.0f, 2.0f);
  EXPECT_FALSE(p.playing());
  EXPECT_EQ(p.time_s(), 0.0f);
}

}  // namespace standing
