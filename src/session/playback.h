#pragma once
// The playback controller shared by the timeline panel and the keyboard shortcuts (ozz's
// PlaybackController): a time in seconds that advances by speed while playing.

namespace session {

class Playback {
 public:
  // Advances the time by dt_s * speed while playing. With loop on, the time wraps into
  // [0, duration); otherwise it stops (and pauses) on reaching the end it moves towards (0 or
  // duration; a step that does not move it keeps playing). A duration of 0 or less
  // keeps the time at 0. Non-finite dt is ignored.
  void update(float dt_s, float duration_s);
  void set_time(float time_s, float duration_s);  // clamped to [0, duration]
  void toggle() { playing_ = !playing_; }
  void set_playing(bool playing) { playing_ = playing; }
  void set_speed(float speed);  // clamped to [-10, 10]; negative plays backwards
  void set_loop(bool loop) { loop_ = loop; }

  float time_s() const { return time_s_; }
  float speed() const { return speed_; }
  bool loop() const { return loop_; }
  bool playing() const { return playing_; }

 private:
  float time_s_ = 0.0f;
  float speed_ = 1.0f;
  bool loop_ = true;
  bool playing_ = false;
};

}  // namespace session
