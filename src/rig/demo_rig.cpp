#include "rig/demo_rig.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace rig {

namespace {

constexpr float kKeyRate = 30.0f;  // keys per second in every demo clip

int add_joint(Skeleton* s, const std::string& name, int parent, const glm::vec3& offset) {
  Transform t;
  t.translation = offset;
  s->names.push_back(name);
  s->parents.push_back(parent);
  s->rest_trs.push_back(t);
  s->rest_local.push_back(to_matrix(t));
  s->inverse_bind.push_back(glm::mat4(1.0f));
  s->flags.push_back(kJointIsBone | kJointBindFromFile);
  return s->joint_count() - 1;
}

void finish_skeleton(Skeleton* s) {
  std::vector<glm::mat4> model;
  rest_model_matrices(*s, &model);
  for (size_t i = 0; i < model.size(); ++i) s->inverse_bind[i] = glm::inverse(model[i]);
}

// Any vector perpendicular to unit vector d.
glm::vec3 perpendicular(const glm::vec3& d) {
  const glm::vec3 a = std::fabs(d.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(d, a));
}

// Appends a capped-open tube from p0 to p1 to `mesh`. weight_of(s) gives the influences of a ring
// at parameter s in [0,1] along the tube.
template <class WeightFn>
void add_tube(Mesh* mesh, WeightsBuilder* weights, const glm::vec3& p0, const glm::vec3& p1, float radius, int rings,
              int segments, WeightFn weight_of) {
  const glm::vec3 axis = p1 - p0;
  const glm::vec3 d = glm::normalize(axis);
  const glm::vec3 u = perpendicular(d), w = glm::cross(d, u);
  const uint32_t base = static_cast<uint32_t>(mesh->positions.size());
  for (int r = 0; r <= rings; ++r) {
    const float s = static_cast<float>(r) / static_cast<float>(rings);
    const std::vector<Influence> inf = weight_of(s);
    for (int k = 0; k < segments; ++k) {
      const float a = glm::two_pi<float>() * static_cast<float>(k) / static_cast<float>(segments);
      const glm::vec3 n = u * std::cos(a) + w * std::sin(a);
      const uint32_t v = static_cast<uint32_t>(mesh->positions.size());
      mesh->positions.push_back(p0 + axis * s + n * radius);
      mesh->normals.push_back(n);
      for (const Influence& i : inf)
        if (i.weight > 0.0f) weights->add(v, i.joint, i.weight);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      const uint32_t a = base + static_cast<uint32_t>(r * segments + k);
      const uint32_t b = base + static_cast<uint32_t>(r * segments + (k + 1) % segments);
      const uint32_t c = a + static_cast<uint32_t>(segments), e = b + static_cast<uint32_t>(segments);
      mesh->indices.insert(mesh->indices.end(), {a, b, e, a, e, c});
    }
  }
}

// Keys one rotation track of `clip` for `joint` from angle_of(t) about `axis`, over `duration_s`.
template <class AngleFn>
void key_rotation(Clip* clip, int joint, const glm::vec3& axis, float duration_s, AngleFn angle_of) {
  const int n = static_cast<int>(std::lround(duration_s * kKeyRate));
  std::vector<float> times;
  std::vector<glm::quat> values;
  for (int k = 0; k <= n; ++k) {
    const float t = static_cast<float>(k) / kKeyRate;
    times.push_back(t);
    values.push_back(glm::angleAxis(angle_of(t), axis));
  }
  clip->joints[joint].rotation = clip->append_track(times.data(), values.data(), static_cast<uint32_t>(n + 1));
}

Clip make_clip(const std::string& name, float duration_s, int joints) {
  Clip c;
  c.name = name;
  c.ticks_per_second_raw = kKeyRate;
  c.ticks_per_second = kKeyRate;
  c.duration_ticks = duration_s * kKeyRate;
  c.duration_s = duration_s;
  c.joints.resize(static_cast<size_t>(joints));
  return c;
}

void make_arm(Rig* r) {
  Skeleton& s = r->skeleton;
  const char* names[] = {"shoulder", "elbow", "forearm", "wrist", "hand"};
  for (int j = 0; j < 5; ++j) add_joint(&s, names[j], j - 1, glm::vec3(j == 0 ? 0.0f : 1.0f, 0.0f, 0.0f));
  finish_skeleton(&s);

  Mesh mesh;
  mesh.name = "arm";
  mesh.color = glm::vec4(0.75f, 0.62f, 0.52f, 1.0f);
  mesh.has_color = true;
  // Authored weights blend over a short zone at each joint (what an artist would paint), unlike
  // nearest (a hard cut halfway between joints) and two-bone (a blend over the whole bone).
  auto weight_of = [](float along) {
    const float x = along * 4.5f;  // distance from the shoulder; joint j sits at x = j
    const int j = static_cast<int>(std::lround(x));
    const float from_joint = x - static_cast<float>(j);
    constexpr float kZone = 0.25f;
    if (j >= 1 && j <= 4 && std::fabs(from_joint) < kZone) {
      const float t = (from_joint + kZone) / (2.0f * kZone);
      const float blend = t * t * (3.0f - 2.0f * t);  // smoothstep
      return std::vector<Influence>{{static_cast<uint32_t>(j - 1), 1.0f - blend}, {static_cast<uint32_t>(j), blend}};
    }
    const int owner = std::min(static_cast<int>(std::floor(x)), 4);
    return std::vector<Influence>{{static_cast<uint32_t>(owner), 1.0f}};
  };
  WeightsBuilder weights;
  add_tube(&mesh, &weights, glm::vec3(0), glm::vec3(4.5f, 0, 0), 0.25f, 45, 16, weight_of);
  mesh.authored = weights.build(mesh.positions.size());
  r->meshes.push_back(std::move(mesh));

  Clip c = make_clip("bend_twist", 2.0f, s.joint_count());
  const float pi = glm::pi<float>();
  key_rotation(&c, 1, glm::vec3(0, 0, 1), 2.0f, [&](float t) { return 0.9f * std::sin(pi * t); });
  key_rotation(&c, 2, glm::vec3(0, 0, 1), 2.0f, [&](float t) { return 0.6f * std::sin(pi * t); });
  key_rotation(&c, 3, glm::vec3(1, 0, 0), 2.0f, [&](float t) { return 1.2f * std::sin(pi * t); });
  key_rotation(&c, 4, glm::vec3(0, 1, 0), 2.0f, [&](float t) { return 0.5f * std::sin(2.0f * pi * t); });
  share_keys(&c);
  r->clips.push_back(std::move(c));
}

void make_mannequin(Rig* r) {
  Skeleton& s = r->skeleton;
  const int hips = add_joint(&s, "hips", -1, glm::vec3(0, 0.95f, 0));
  const int spine = add_joint(&s, "spine", hips, glm::vec3(0, 0.2f, 0));
  const int chest = add_joint(&s, "chest", spine, glm::vec3(0, 0.25f, 0));
  const int head = add_joint(&s, "head", chest, glm::vec3(0, 0.25f, 0));
  int arm[2], fore[2], hand[2], thigh[2], shin[2], foot[2];
  const float side_x[2] = {1.0f, -1.0f};
  const std::string suffix[2] = {"_l", "_r"};
  // Both arms (under the chest) before both legs (under the hips): depth-first pre-order.
  for (int side = 0; side < 2; ++side) {
    arm[side] = add_joint(&s, "upper_arm" + suffix[side], chest, glm::vec3(0.2f * side_x[side], 0.15f, 0));
    fore[side] = add_joint(&s, "forearm" + suffix[side], arm[side], glm::vec3(0, -0.28f, 0));
    hand[side] = add_joint(&s, "hand" + suffix[side], fore[side], glm::vec3(0, -0.25f, 0));
  }
  for (int side = 0; side < 2; ++side) {
    thigh[side] = add_joint(&s, "thigh" + suffix[side], hips, glm::vec3(0.1f * side_x[side], -0.05f, 0));
    shin[side] = add_joint(&s, "shin" + suffix[side], thigh[side], glm::vec3(0, -0.43f, 0));
    foot[side] = add_joint(&s, "foot" + suffix[side], shin[side], glm::vec3(0, -0.42f, 0));
  }
  finish_skeleton(&s);
  std::vector<glm::mat4> model;
  rest_model_matrices(s, &model);
  auto at = [&](int j) { return glm::vec3(model[j][3]); };

  Mesh mesh;
  mesh.name = "mannequin";
  mesh.color = glm::vec4(0.55f, 0.62f, 0.75f, 1.0f);
  mesh.has_color = true;
  WeightsBuilder weights;
  // Each limb tube is owned by its upper joint and blends into the lower one over its last fifth.
  auto limb = [&](int a, int b, const glm::vec3& p0, const glm::vec3& p1, float radius) {
    add_tube(&mesh, &weights, p0, p1, radius, 12, 12, [=](float t) {
      const float blend = t < 0.8f ? 0.0f : (t - 0.8f) / 0.2f;
      return std::vector<Influence>{{static_cast<uint32_t>(a), 1.0f - 0.5f * blend},
                                    {static_cast<uint32_t>(b), 0.5f * blend}};
    });
  };
  limb(hips, spine, at(hips) - glm::vec3(0, 0.08f, 0), at(spine), 0.16f);
  limb(spine, chest, at(spine), at(chest), 0.15f);
  limb(chest, head, at(chest), at(head), 0.17f);
  limb(head, head, at(head), at(head) + glm::vec3(0, 0.25f, 0), 0.1f);
  for (int side = 0; side < 2; ++side) {
    limb(arm[side], fore[side], at(arm[side]), at(fore[side]), 0.055f);
    limb(fore[side], hand[side], at(fore[side]), at(hand[side]), 0.045f);
    limb(hand[side], hand[side], at(hand[side]), at(hand[side]) - glm::vec3(0, 0.12f, 0), 0.04f);
    limb(thigh[side], shin[side], at(thigh[side]), at(shin[side]), 0.075f);
    limb(shin[side], foot[side], at(shin[side]), at(foot[side]), 0.06f);
    limb(foot[side], foot[side], at(foot[side]), at(foot[side]) + glm::vec3(0, -0.03f, 0.16f), 0.045f);
  }
  mesh.authored = weights.build(mesh.positions.size());
  r->meshes.push_back(std::move(mesh));

  Clip c = make_clip("walk", 1.0f, s.joint_count());
  const float two_pi = glm::two_pi<float>();
  const glm::vec3 x_axis(1, 0, 0);
  for (int side = 0; side < 2; ++side) {
    const float phase = side == 0 ? 0.0f : glm::pi<float>();
    key_rotation(&c, thigh[side], x_axis, 1.0f, [=](float t) { return 0.5f * std::sin(two_pi * t + phase); });
    key_rotation(&c, shin[side], x_axis, 1.0f,
                 [=](float t) { return 0.35f * (1.0f - std::cos(two_pi * t + phase + 0.8f)); });
    key_rotation(&c, arm[side], x_axis, 1.0f, [=](float t) { return -0.4f * std::sin(two_pi * t + phase); });
    key_rotation(&c, fore[side], x_axis, 1.0f, [=](float t) { return -0.3f - 0.15f * std::sin(two_pi * t + phase); });
  }
  key_rotation(&c, spine, glm::vec3(0, 1, 0), 1.0f, [=](float t) { return 0.12f * std::sin(two_pi * t); });
  share_keys(&c);
  r->clips.push_back(std::move(c));
}

void make_tentacle(Rig* r) {
  // A long chain: more joints than any fixed-size uniform array of matrices would hold.
  constexpr int kJoints = 300;
  constexpr float kSpacing = 0.05f;
  Skeleton& s = r->skeleton;
  for (int j = 0; j < kJoints; ++j)
    add_joint(&s, "segment_" + std::to_string(j), j - 1, glm::vec3(j == 0 ? 0.0f : kSpacing, 0.0f, 0.0f));
  finish_skeleton(&s);
  Mesh mesh;
  mesh.name = "tentacle";
  mesh.color = glm::vec4(0.6f, 0.45f, 0.7f, 1.0f);
  mesh.has_color = true;
  WeightsBuilder weights;
  const float length = kSpacing * static_cast<float>(kJoints - 1);
  add_tube(&mesh, &weights, glm::vec3(0), glm::vec3(length, 0, 0), 0.2f, 2 * (kJoints - 1), 10, [=](float along) {
    const float x = along * static_cast<float>(kJoints - 1);
    const int j = std::min(static_cast<int>(std::floor(x)), kJoints - 2);
    const float f = x - static_cast<float>(j);
    return std::vector<Influence>{{static_cast<uint32_t>(j), 1.0f - f}, {static_cast<uint32_t>(j + 1), f}};
  });
  mesh.authored = weights.build(mesh.positions.size());
  r->meshes.push_back(std::move(mesh));
  Clip c = make_clip("curl", 2.0f, s.joint_count());
  const float pi = glm::pi<float>();
  for (int j = 1; j < kJoints; ++j)
    key_rotation(&c, j, glm::vec3(0, 0, 1), 2.0f, [=](float t) { return 0.018f * std::sin(pi * t * 0.5f); });
  share_keys(&c);
  r->clips.push_back(std::move(c));
}

}  // namespace

std::vector<std::string> demo_rig_names() {
  return {"arm", "mannequin", "tentacle"};
}

bool make_demo_rig(const std::string& name, Rig* out) {
  Rig r;
  r.source = "demo:" + name;
  if (name == "arm") {
    make_arm(&r);
  } else if (name == "mannequin") {
    make_mannequin(&r);
  } else if (name == "tentacle") {
    make_tentacle(&r);
  } else {
    return false;
  }
  *out = std::move(r);
  return true;
}

}  // namespace rig
