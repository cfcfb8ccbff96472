#pragma once
// Small hand-made skeletons and clips for the sampling and pose tests.

#include <vector>

#include "rig/clip.h"
#include "rig/skeleton.h"

namespace fixture {

// A chain of `n` joints, each 1 unit along +X from its parent, all bones bound at rest.
inline rig::Skeleton chain(int n) {
  rig::Skeleton s;
  for (int i = 0; i < n; ++i) {
    rig::Transform t;
    t.translation = glm::vec3(i == 0 ? 0.0f : 1.0f, 0.0f, 0.0f);
    s.names.push_back("j" + std::to_string(i));
    s.parents.push_back(i - 1);
    s.rest_trs.push_back(t);
    s.rest_local.push_back(rig::to_matrix(t));
    s.inverse_bind.push_back(glm::mat4(1.0f));
    s.flags.push_back(rig::kJointIsBone | rig::kJointBindFromFile);
  }
  std::vector<glm::mat4> model;
  rig::rest_model_matrices(s, &model);
  for (int i = 0; i < n; ++i) s.inverse_bind[i] = glm::inverse(model[i]);
  return s;
}

inline rig::Clip empty_clip(int joints, float duration_s) {
  rig::Clip c;
  c.name = "test";
  c.ticks_per_second_raw = c.ticks_per_second = 1.0;
  c.duration_ticks = duration_s;
  c.duration_s = duration_s;
  c.joints.resize(static_cast<size_t>(joints));
  return c;
}

// Keys one track of `joint`, appended with its own times and values (nothing shared, as a
// loader builds a clip before rig::share_keys).
inline void key_translation(rig::Clip* c, int joint, const std::vector<float>& times,
                            const std::vector<glm::vec3>& values,
                            rig::Interpolation mode = rig::Interpolation::kLinear) {
  c->joints[joint].translation = c->append_track(rig::Channel::kTranslation, times.data(), values.data(),
                                                 static_cast<uint32_t>(times.size()), mode);
}

inline void key_rotation(rig::Clip* c, int joint, const std::vector<float>& times,
                         const std::vector<glm::quat>& values) {
  c->joints[joint].rotation = c->append_track(times.data(), values.data(), static_cast<uint32_t>(times.size()));
}

inline void key_scale(rig::Clip* c, int joint, const std::vector<float>& times, const std::vector<glm::vec3>& values) {
  c->joints[joint].scale =
      c->append_track(rig::Channel::kScale, times.data(), values.data(), static_cast<uint32_t>(times.size()));
}

// A copy of `clip` laid out as before key sharing: every track its own key times and, one per
// key, its own values and tangents, read through the tracks' accessors. Sampling it must give
// the bits sampling `clip` gives.
inline rig::Clip unshared(const rig::Clip& clip) {
  rig::Clip c = clip;
  c.key_times_s.clear();
  c.translation_values.clear(), c.rotation_values.clear(), c.scale_values.clear();
  for (auto* v : {&c.translation_in_tangents, &c.translation_out_tangents, &c.scale_in_tangents, &c.scale_out_tangents})
    v->clear();
  c.rotation_in_tangents.clear(), c.rotation_out_tangents.clear();
  auto copy = [](const rig::Track& t, const auto& from, auto* to) {
    if (from.empty()) return;
    for (uint32_t k = 0; k < t.count; ++k) to->push_back(from[t.value_index(k)]);
  };
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const rig::JointChannels& in = clip.joints[j];
    rig::JointChannels& out = c.joints[j];
    for (int ch = 0; ch < rig::kChannelCount; ++ch) {
      const rig::Track& t = in.track(static_cast<rig::Channel>(ch));
      rig::Track& o = ch == 0 ? out.translation : ch == 1 ? out.rotation : out.scale;
      o = t;
      o.constant = 0;
      o.times_first = static_cast<uint32_t>(c.key_times_s.size());
      c.key_times_s.insert(c.key_times_s.end(), clip.times_s(t), clip.times_s(t) + t.count);
      if (ch == 1) {
        o.values_first = static_cast<uint32_t>(c.rotation_values.size());
        copy(t, clip.rotation_values, &c.rotation_values);
        copy(t, clip.rotation_in_tangents, &c.rotation_in_tangents);
        copy(t, clip.rotation_out_tangents, &c.rotation_out_tangents);
      } else {
        const bool tr = ch == 0;
        o.values_first = static_cast<uint32_t>((tr ? c.translation_values : c.scale_values).size());
        copy(t, tr ? clip.translation_values : clip.scale_values, tr ? &c.translation_values : &c.scale_values);
        copy(t, tr ? clip.translation_in_tangents : clip.scale_in_tangents,
             tr ? &c.translation_in_tangents : &c.scale_in_tangents);
        copy(t, tr ? clip.translation_out_tangents : clip.scale_out_tangents,
             tr ? &c.translation_out_tangents : &c.scale_out_tangents);
      }
    }
  }
  return c;
}

}  // namespace fixture
