#include "baselines/tutorial_animator.h"

#include <glm/gtc/matrix_transform.hpp>

namespace baseline {

TutorialAnimator::TutorialAnimator(const rig::Rig& r) {
  const rig::Skeleton& s = r.skeleton;
  nodes_.resize(static_cast<size_t>(s.joint_count()));
  for (int j = 0; j < s.joint_count(); ++j) {
    nodes_[j] = {s.names[j], s.rest_local[j], {}};
    if (s.parents[j] >= 0) {
      nodes_[s.parents[j]].children.push_back(j);
    } else {
      roots_.push_back(j);
    }
    bones_[s.names[j]] = {j, s.inverse_bind[j]};
  }
  final_.assign(nodes_.size(), glm::mat4(1.0f));
  if (r.clips.empty()) return;
  const rig::Clip& c = r.clips[0];
  for (int j = 0; j < s.joint_count(); ++j) {
    const rig::JointChannels& jc = c.joints[static_cast<size_t>(j)];
    if (!jc.animated()) continue;
    Channel ch;
    ch.name = s.names[j];
    for (uint32_t k = 0; k < jc.translation.count; ++k)
      ch.positions.push_back({c.times_s(jc.translation)[k], c.translation_values[jc.translation.value_index(k)]});
    for (uint32_t k = 0; k < jc.rotation.count; ++k)
      ch.rotations.push_back({c.times_s(jc.rotation)[k], c.rotation_values[jc.rotation.value_index(k)]});
    for (uint32_t k = 0; k < jc.scale.count; ++k)
      ch.scales.push_back({c.times_s(jc.scale)[k], c.scale_values[jc.scale.value_index(k)]});
    channels_.push_back(std::move(ch));
  }
}

namespace {

template <class T, class Mix>
T interpolate(const std::vector<std::pair<float, T>>& keys, float t, Mix mix, const T& fallback) {
  if (keys.empty()) return fallback;
  if (keys.size() == 1) return keys[0].second;
  size_t i = 0;
  for (; i + 1 < keys.size(); ++i)  // linear scan from the first key, every frame
    if (t < keys[i + 1].first) break;
  if (i + 1 >= keys.size()) return keys.back().second;
  const float f = (t - keys[i].first) / (keys[i + 1].first - keys[i].first);
  return mix(keys[i].second, keys[i + 1].second, f);
}

}  // namespace

void TutorialAnimator::walk(int node, const glm::mat4& parent, float t) {
  const Node& n = nodes_[static_cast<size_t>(node)];
  glm::mat4 local = n.transform;
  for (const Channel& ch : channels_) {  // channel lookup by name
    if (ch.name != n.name) continue;
    const glm::vec3 p = interpolate(
        ch.positions, t, [](auto a, auto b, float f) { return glm::mix(a, b, f); }, glm::vec3(0.0f));
    const glm::quat q = interpolate(
        ch.rotations, t, [](auto a, auto b, float f) { return glm::slerp(a, b, f); }, glm::quat(1, 0, 0, 0));
    const glm::vec3 sc = interpolate(
        ch.scales, t, [](auto a, auto b, float f) { return glm::mix(a, b, f); }, glm::vec3(1.0f));
    local = glm::translate(glm::mat4(1.0f), p) * glm::mat4_cast(glm::normalize(q)) * glm::scale(glm::mat4(1.0f), sc);
    break;
  }
  const glm::mat4 global = parent * local;
  auto bone = bones_.find(n.name);  // bone lookup by name
  if (bone != bones_.end()) final_[static_cast<size_t>(bone->second.id)] = global * bone->second.offset;
  for (int child : n.children) walk(child, global, t);
}

void TutorialAnimator::update(float time_s) {
  for (int root : roots_) walk(root, glm::mat4(1.0f), time_s);
}

}  // namespace baseline
