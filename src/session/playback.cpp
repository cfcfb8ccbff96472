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
  } else if (t >= duration_s || t <= 0.0f) {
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
