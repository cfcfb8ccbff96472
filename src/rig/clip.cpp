#include "rig/clip.h"

#include <cmath>

namespace rig {

int Clip::channel_count() const {
  int n = 0;
  for (const JointChannels& j : joints) n += j.animated() ? 1 : 0;
  return n;
}

int Clip::track_count(Interpolation mode) const {
  int n = 0;
  for (const JointChannels& j : joints)
    for (const Track* t : {&j.translation, &j.rotation, &j.scale})
      n += (t->count > 0 && t->interpolation == mode) ? 1 : 0;
  return n;
}

const char* to_string(Interpolation mode) {
  switch (mode) {
    case Interpolation::kLinear:
      return "linear";
    case Interpolation::kStep:
      return "step";
    case Interpolation::kCubicSpline:
      return "cubic spline";
  }
  return "?";
}

const char* to_string(Channel channel) {
  switch (channel) {
    case Channel::kTranslation:
      return "translation";
    case Channel::kRotation:
      return "rotation";
    case Channel::kScale:
      return "scale";
  }
  return "?";
}

double effective_ticks_per_second(double raw) {
  return (std::isfinite(raw) && raw > 0.0) ? raw : 25.0;
}

namespace {

std::string check_track(const Track& t, const std::vector<float>& times, size_t values, size_t in_tan, size_t out_tan,
                        const char* what) {
  if (static_cast<size_t>(t.first) + t.count > times.size() || times.size() != values)
    return std::string(what) + " track lies outside the key arrays";
  if (t.interpolation == Interpolation::kCubicSpline && (in_tan != values || out_tan != values))
    return std::string(what) + " cubic-spline track has no tangents";
  for (uint32_t k = 0; k < t.count; ++k) {
    const float time = times[t.first + k];
    if (!std::isfinite(time)) return std::string(what) + " key time is not finite";
    if (k > 0 && time < times[t.first + k - 1]) return std::string(what) + " key times are not ascending";
  }
  return {};
}

}  // namespace

std::string validate(const Clip& c, int joint_count) {
  if (static_cast<int>(c.joints.size()) != joint_count)
    return "clip '" + c.name + "' has channels for " + std::to_string(c.joints.size()) + " joints, the skeleton has " +
           std::to_string(joint_count);
  for (const JointChannels& j : c.joints) {
    std::string e = check_track(j.translation, c.translation_times_s, c.translation_values.size(),
                                c.translation_in_tangents.size(), c.translation_out_tangents.size(), "translation");
    if (e.empty())
      e = check_track(j.rotation, c.rotation_times_s, c.rotation_values.size(), c.rotation_in_tangents.size(),
                      c.rotation_out_tangents.size(), "rotation");
    if (e.empty())
      e = check_track(j.scale, c.scale_times_s, c.scale_values.size(), c.scale_in_tangents.size(),
                      c.scale_out_tangents.size(), "scale");
    if (!e.empty()) return "clip '" + c.name + "': " + e;
  }
  return {};
}

}  // namespace rig
