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

inline void key_translation(rig::Clip* c, int joint, const std::vector<float>& times,
                            const std::vector<glm::vec3>& values,
                            rig::Interpolation mode = rig::Interpolation::kLinear) {
  rig::Track& t = c->joints[joint].translation;
  t.first = static_cast<uint32_t>(c->translation_times_s.size());
  t.count = static_cast<uint32_t>(times.size());
  t.interpolation = mode;
  c->translation_times_s.insert(c->translation_times_s.end(), times.begin(), times.end());
  c->translation_values.insert(c->translation_values.end(), values.begin(), values.end());
}

inline void key_rotation(rig::Clip* c, int joint, const std::vector<float>& times,
                         const std::vector<glm::quat>& values) {
  rig::Track& t = c->joints[joint].rotation;
  t.first = static_cast<uint32_t>(c->rotation_times_s.size());
  t.count = static_cast<uint32_t>(times.size());
  c->rotation_times_s.insert(c->rotation_times_s.end(), times.begin(), times.end());
  c->rotation_values.insert(c->rotation_values.end(), values.begin(), values.end());
}

inline void key_scale(rig::Clip* c, int joint, const std::vector<float>& times, const std::vector<glm::vec3>& values) {
  rig::Track& t = c->joints[joint].scale;
  t.first = static_cast<uint32_t>(c->scale_times_s.size());
  t.count = static_cast<uint32_t>(times.size());
  c->scale_times_s.insert(c->scale_times_s.end(), times.begin(), times.end());
  c->scale_values.insert(c->scale_values.end(), values.begin(), values.end());
}

}  // namespace fixture
