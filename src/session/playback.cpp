#include "session/playback.h"

#include <algorithm>
#include <cmath>

namespace session {

void Playback::update(float dt_s, float duration_s) {
  if (!(duration_s > 0.0f) || !std::isfinite(duration_s)) {
    time_s_ = 0.0f;
    return;
  }
  if (!playing_ || !std::isfinite(dt_s)) return;
  float t = time_s_ + dt_s * speed_;
  if (loop_) {
    t = std::fmod(t, duration_s);
    if (t < 0.0f) t += duration_s;
  } else if ((dt_s * speed_ > 0.0f && t >= duration_s) || (dt_s * speed_ < 0.0f && t <= 0.0f)) {
    // Stops only at the end it is moving towards: a frame that does not move (dt or speed 0)
    // leaves it playing, even at the start.
    t = std::clamp(t, 0.0f, duration_s);
    playing_ = false;
  }
  time_s_ = t;
}

void Playback::set_time(float time_s, float duration_s) {
  if (!std::isfinite(time_s)) return;
  time_s_ = std::clamp(time_s, 0.0f, std::max(duration_s, 0.0f));
}

void Playback::set_speed(float speed) {
  if (std::isfinite(speed)) speed_ = std::clamp(speed, -10.0f, 10.0f);
}

}  // namespace session
