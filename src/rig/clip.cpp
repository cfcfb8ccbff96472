#include "rig/clip.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "rig/detail/time_hash.h"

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

template <class V>
std::string check_track(const Clip& c, const Track& t, const std::vector<V>& values, size_t in_tan, size_t out_tan,
                        const char* what) {
  if (t.constant > 1) return std::string(what) + " track has a bad constant flag";
  if (static_cast<size_t>(t.times_first) + t.count > c.key_times_s.size() ||
      static_cast<size_t>(t.values_first) + t.value_count() > values.size())
    return std::string(what) + " track lies outside the key arrays";
  if (in_tan != out_tan || (in_tan != 0 && in_tan != values.size()))
    return std::string(what) + " tangent arrays do not match the values";
  if (t.interpolation == Interpolation::kCubicSpline && t.count > 0 && in_tan == 0)
    return std::string(what) + " cubic-spline track has no tangents";
  const float* times = c.times_s(t);
  for (uint32_t k = 0; k < t.count; ++k) {
    if (!std::isfinite(times[k])) return std::string(what) + " key time is not finite";
    if (k > 0 && times[k] < times[k - 1]) return std::string(what) + " key times are not ascending";
  }
  return {};
}

template <class V>
void grow_tangents(std::vector<V>* in, std::vector<V>* out, size_t values) {
  if (!in->empty()) in->resize(values, V{});
  if (!out->empty()) out->resize(values, V{});
}

// Whether n bytes at a and b are equal; n == 0 is equal whatever the pointers (an empty
// vector's data() may be null, which memcmp must not be given).
bool same_bits(const void* a, const void* b, size_t n) {
  return n == 0 || std::memcmp(a, b, n) == 0;
}

// Moves one channel's tracks into fresh value arrays, each constant track's keys as one value.
template <class V>
void share_values(std::vector<JointChannels>* joints, Channel channel, std::vector<V>* values, std::vector<V>* in,
                  std::vector<V>* out) {
  const bool tangents = !in->empty();
  std::vector<V> nv, ni, no;
  for (JointChannels& jc : *joints) {
    Track& t = jc.track(channel);
    const uint32_t first = static_cast<uint32_t>(nv.size());
    bool constant = t.count >= 2;
    for (uint32_t k = 1; constant && k < t.count; ++k) {
      const uint32_t i = t.value_index(k), i0 = t.value_index(0);
      constant =
          same_bits(&(*values)[i], &(*values)[i0], sizeof(V)) &&
          (!tangents || (same_bits(&(*in)[i], &(*in)[i0], sizeof(V)) && same_bits(&(*out)[i], &(*out)[i0], sizeof(V))));
    }
    const uint32_t stored = constant ? 1u : t.count;
    for (uint32_t k = 0; k < stored; ++k) {
      nv.push_back((*values)[t.value_index(k)]);
      if (tangents) ni.push_back((*in)[t.value_index(k)]), no.push_back((*out)[t.value_index(k)]);
    }
    t.values_first = first;
    t.constant = constant ? 1 : 0;
  }
  *values = std::move(nv);
  *in = std::move(ni);
  *out = std::move(no);
}

}  // namespace

namespace {

// Appends one track's times to the clip's shared array and its values (and room for tangents, when
// the channel has any) to the channel's arrays.
template <class V>
Track append_keys(std::vector<float>* key_times, std::vector<V>* values, std::vector<V>* in, std::vector<V>* out,
                  const float* times, const V* keys, uint32_t count, Interpolation interpolation) {
  Track t;
  t.values_first = static_cast<uint32_t>(values->size());
  t.times_first = static_cast<uint32_t>(key_times->size());
  t.count = count;
  t.interpolation = interpolation;
  key_times->insert(key_times->end(), times, times + count);
  values->insert(values->end(), keys, keys + count);
  grow_tangents(in, out, values->size());
  return t;
}

}  // namespace

Track Clip::append_track(Channel channel, const float* times, const glm::vec3* values, uint32_t count,
                         Interpolation interpolation) {
  if (channel == Channel::kScale)
    return append_keys(&key_times_s, &scale_values, &scale_in_tangents, &scale_out_tangents, times, values, count,
                       interpolation);
  return append_keys(&key_times_s, &translation_values, &translation_in_tangents, &translation_out_tangents, times,
                     values, count, interpolation);
}

Track Clip::append_track(const float* times, const glm::quat* values, uint32_t count, Interpolation interpolation) {
  return append_keys(&key_times_s, &rotation_values, &rotation_in_tangents, &rotation_out_tangents, times, values,
                     count, interpolation);
}

void share_keys(Clip* c) {
  // Times: one range per distinct array, in the order of first use.
  std::vector<float> times;
  std::unordered_map<uint64_t, std::vector<uint32_t>> by_hash;  // hash -> first indices in `times`
  for (JointChannels& jc : c->joints)
    for (Track* t : {&jc.translation, &jc.rotation, &jc.scale}) {
      const float* src = c->times_s(*t);
      std::vector<uint32_t>& same = by_hash[detail::hash_times(src, t->count)];
      uint32_t at = UINT32_MAX;
      for (uint32_t candidate : same)
        if (candidate + t->count <= times.size() &&
            same_bits(times.data() + candidate, src, t->count * sizeof(float))) {
          at = candidate;
          break;
        }
      if (at == UINT32_MAX) {
        at = static_cast<uint32_t>(times.size());
        times.insert(times.end(), src, src + t->count);
        same.push_back(at);
      }
      t->times_first = at;
    }
  c->key_times_s = std::move(times);
  share_values(&c->joints, Channel::kTranslation, &c->translation_values, &c->translation_in_tangents,
               &c->translation_out_tangents);
  share_values(&c->joints, Channel::kRotation, &c->rotation_values, &c->rotation_in_tangents,
               &c->rotation_out_tangents);
  share_values(&c->joints, Channel::kScale, &c->scale_values, &c->scale_in_tangents, &c->scale_out_tangents);
}

std::string validate(const Clip& c, int joint_count) {
  if (static_cast<int>(c.joints.size()) != joint_count)
    return "clip '" + c.name + "' has channels for " + std::to_string(c.joints.size()) + " joints, the skeleton has " +
           std::to_string(joint_count);
  for (const JointChannels& j : c.joints) {
    std::string e = check_track(c, j.translation, c.translation_values, c.translation_in_tangents.size(),
                                c.translation_out_tangents.size(), "translation");
    if (e.empty())
      e = check_track(c, j.rotation, c.rotation_values, c.rotation_in_tangents.size(), c.rotation_out_tangents.size(),
                      "rotation");
    if (e.empty())
      e = check_track(c, j.scale, c.scale_values, c.scale_in_tangents.size(), c.scale_out_tangents.size(), "scale");
    if (!e.empty()) return "clip '" + c.name + "': " + e;
  }
  return {};
}

}  // namespace rig
