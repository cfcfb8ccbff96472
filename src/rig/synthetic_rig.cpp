#include "rig/synthetic_rig.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace rig {

namespace {

// A small deterministic generator (xorshift32): benchmarks must see the same rig every run.
struct Random {
  uint32_t state;
  uint32_t next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
  float uniform() { return static_cast<float>(next() >> 8) / 16777216.0f; }  // [0,1)
  float signed_unit() { return uniform() * 2.0f - 1.0f; }
};

}  // namespace

Rig make_synthetic_rig(const SyntheticRigSpec& spec) {
  Rig r;
  r.source = "synthetic:" + std::to_string(spec.vertices) + "x" + std::to_string(spec.joints);
  Random rng{spec.seed * 2654435761u + 1u};
  const int n = std::max(spec.joints, 2);
  Skeleton& s = r.skeleton;
  for (int j = 0; j < n; ++j) {
    // The previous joint or one of its three nearest ancestors: a new branch only ever starts on
    // the path to the joint before it, which keeps the skeleton in depth-first pre-order.
    int parent = j - 1;
    if (j > 0)
      for (uint32_t climb = rng.next() % 4; climb > 0 && s.parents[static_cast<size_t>(parent)] >= 0; --climb)
        parent = s.parents[static_cast<size_t>(parent)];
    Transform t;
    if (j > 0) t.translation = glm::normalize(glm::vec3(rng.signed_unit(), 0.6f + rng.uniform(), rng.signed_unit()));
    s.names.push_back("joint_" + std::to_string(j));
    s.parents.push_back(parent);
    s.rest_trs.push_back(t);
    s.rest_local.push_back(to_matrix(t));
    s.inverse_bind.push_back(glm::mat4(1.0f));
    s.flags.push_back(kJointIsBone | kJointBindFromFile);
  }
  std::vector<glm::mat4> model;
  rest_model_matrices(s, &model);
  for (int j = 0; j < n; ++j) s.inverse_bind[j] = glm::inverse(model[j]);

  // One tube per bone (joint j > 0 to its parent), rings of 8 vertices.
  constexpr int kSegments = 8;
  const size_t rings_total = std::max<size_t>(spec.vertices / kSegments, static_cast<size_t>(2 * (n - 1)));
  const int rings_per_bone = static_cast<int>(std::max<size_t>(rings_total / static_cast<size_t>(n - 1), 2));
  Mesh mesh;
  mesh.name = "synthetic";
  WeightsBuilder weights;
  const int influences = std::clamp(spec.influences, 1, 4);
  for (int j = 1; j < n; ++j) {
    const int p = s.parents[j];
    const glm::vec3 a(model[p][3]), b(model[j][3]);
    const glm::vec3 d = glm::normalize(b - a);
    const glm::vec3 u = glm::normalize(glm::cross(d, std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 w = glm::cross(d, u);
    const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
    // Influences along the bone: the parent and the joint, then the grandparent and a sibling
    // chain neighbour, with weights falling off along the tube.
    const uint32_t chain[4] = {static_cast<uint32_t>(p), static_cast<uint32_t>(j),
                               static_cast<uint32_t>(std::max(s.parents[p], 0)),
                               static_cast<uint32_t>(std::min(j + 1, n - 1))};
    for (int ring = 0; ring < rings_per_bone; ++ring) {
      const float along = static_cast<float>(ring) / static_cast<float>(rings_per_bone - 1);
      float share[4] = {1.0f - along, along, 0.15f * (1.0f - along), 0.15f * along};
      float total = 0.0f;
      for (int k = 0; k < influences; ++k) total += share[k];
      for (int seg = 0; seg < kSegments; ++seg) {
        const float angle = glm::two_pi<float>() * static_cast<float>(seg) / kSegments;
        const glm::vec3 normal = u * std::cos(angle) + w * std::sin(angle);
        const uint32_t v = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back(a + (b - a) * along + normal * 0.08f);
        mesh.normals.push_back(normal);
        for (int k = 0; k < influences; ++k) weights.add(v, chain[k], share[k] / total);
      }
    }
    for (int ring = 0; ring + 1 < rings_per_bone; ++ring) {
      for (int seg = 0; seg < kSegments; ++seg) {
        const uint32_t i0 = base + static_cast<uint32_t>(ring * kSegments + seg);
        const uint32_t i1 = base + static_cast<uint32_t>(ring * kSegments + (seg + 1) % kSegments);
        mesh.indices.insert(mesh.indices.end(), {i0, i1, i1 + kSegments, i0, i1 + kSegments, i0 + kSegments});
      }
    }
  }
  mesh.authored = weights.build(mesh.positions.size());
  r.meshes.push_back(std::move(mesh));

  Clip c;
  c.name = "synthetic";
  c.ticks_per_second_raw = c.ticks_per_second = spec.key_rate;
  c.duration_s = spec.clip_s;
  c.duration_ticks = static_cast<double>(spec.clip_s) * spec.key_rate;
  c.joints.resize(static_cast<size_t>(n));
  const int keys = static_cast<int>(std::lround(spec.clip_s * spec.key_rate)) + 1;
  for (int j = 0; j < n; ++j) {
    const glm::vec3 axis = glm::normalize(glm::vec3(rng.signed_unit(), rng.signed_unit(), rng.signed_unit() + 2.0f));
    const float amplitude = 0.2f + 0.6f * rng.uniform(), phase = glm::two_pi<float>() * rng.uniform();
    // The keys of this joint: every 1/key_rate from its range's start to its end.
    const float start_s = spec.late_start_s * static_cast<float>(j % 4) / 3.0f;
    const float end_s = spec.clip_s - spec.early_end_s * static_cast<float>((j + 2) % 4) / 3.0f;
    int k0 = 0, k1 = keys - 1;
    if (spec.late_start_s > 0.0f || spec.early_end_s > 0.0f) {
      k0 = std::clamp(static_cast<int>(std::ceil(start_s * spec.key_rate - 1e-3f)), 0, keys - 2);
      k1 = std::clamp(static_cast<int>(std::floor(end_s * spec.key_rate + 1e-3f)), k0 + 1, keys - 1);
    }
    const uint32_t count = static_cast<uint32_t>(k1 - k0 + 1);
    JointChannels& jc = c.joints[static_cast<size_t>(j)];
    std::vector<float> times;
    std::vector<glm::vec3> translations, scales;
    std::vector<glm::quat> rotations;
    for (int k = k0; k <= k1; ++k) {
      const float t = static_cast<float>(k) / spec.key_rate;
      const float wave = std::sin(glm::two_pi<float>() * t / spec.clip_s + phase);
      times.push_back(t);
      translations.push_back(s.rest_trs[j].translation * (1.0f + 0.05f * wave));
      rotations.push_back(glm::angleAxis(amplitude * wave, axis));
      scales.push_back(glm::vec3(1.0f + 0.02f * wave));
    }
    jc.translation = c.append_track(Channel::kTranslation, times.data(), translations.data(), count);
    jc.rotation = c.append_track(times.data(), rotations.data(), count);
    jc.scale = c.append_track(Channel::kScale, times.data(), scales.data(), count);
  }
  share_keys(&c);
  r.clips.push_back(std::move(c));
  return r;
}

}  // namespace rig
