// Animations: per joint translation, rotation and scale keys, times in seconds.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>
#include <vector>

#include <assimp/anim.h>
#include <assimp/scene.h>

#include "io/assimp_util.h"
#include "io/convert_context.h"
#include "rig/plural.h"

namespace io::detail {

namespace {

rig::Extrapolation to_extrapolation(aiAnimBehaviour b) {
  switch (b) {
    case aiAnimBehaviour_CONSTANT:
      return rig::Extrapolation::kConstant;
    case aiAnimBehaviour_LINEAR:
      return rig::Extrapolation::kLinear;
    case aiAnimBehaviour_REPEAT:
      return rig::Extrapolation::kRepeat;
    default:
      return rig::Extrapolation::kDefault;
  }
}

struct KeyProblems {
  size_t unsorted_tracks = 0;
  size_t non_finite = 0;
  size_t bad_quaternions = 0;
};

glm::vec3 checked(const aiVector3D& v, KeyProblems* p) {
  glm::vec3 g = to_glm(v);
  if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.z)) {
    ++p->non_finite;
    return glm::vec3(std::nanf(""));
  }
  return g;
}

glm::quat checked(const aiQuaternion& q, KeyProblems* p) {
  glm::quat g = to_glm(q);
  const float len = glm::length(g);
  if (!std::isfinite(len) || len < 1e-8f) {
    ++p->bad_quaternions;
    return glm::quat(std::nanf(""), 0.0f, 0.0f, 0.0f);
  }
  return g / len;
}

bool is_valid(const glm::vec3& v) {
  return std::isfinite(v.x);
}
bool is_valid(const glm::quat& q) {
  return std::isfinite(q.w);
}

// Appends one Assimp key array as a track: drops keys with non-finite times or values, and
// sorts by time (stable, so equal times keep file order) when the file has them out of order.
template <class Value, class AiKey>
rig::Track append_track(const AiKey* keys, unsigned count, double ticks_per_second, rig::Channel channel,
                        rig::Clip* clip, KeyProblems* p) {
  if (!keys) return {};
  struct Key {
    float time_s;
    Value value;
  };
  std::vector<Key> tmp;
  tmp.reserve(count);
  for (unsigned k = 0; k < count; ++k) {
    const double t = keys[k].mTime / ticks_per_second;
    const Value v = checked(keys[k].mValue, p);
    if (!std::isfinite(t)) {
      ++p->non_finite;
      continue;
    }
    if (!is_valid(v)) continue;
    tmp.push_back({static_cast<float>(t), v});
  }
  const bool sorted =
      std::is_sorted(tmp.begin(), tmp.end(), [](const Key& a, const Key& b) { return a.time_s < b.time_s; });
  if (!sorted) {
    ++p->unsorted_tracks;
    std::stable_sort(tmp.begin(), tmp.end(), [](const Key& a, const Key& b) { return a.time_s < b.time_s; });
  }
  std::vector<float> times;
  std::vector<Value> values;
  for (const Key& k : tmp) {
    times.push_back(k.time_s);
    values.push_back(k.value);
  }
  const uint32_t n = static_cast<uint32_t>(tmp.size());
  if constexpr (std::is_same<Value, glm::quat>::value) {
    return clip->append_track(times.data(), values.data(), n);
  } else {
    return clip->append_track(channel, times.data(), values.data(), n);
  }
}

}  // namespace

void convert_clips(ConvertContext* ctx) {
  const aiScene& scene = *ctx->scene;
  rig::Rig& r = ctx->rig;
  const size_t joints = static_cast<size_t>(r.skeleton.joint_count());
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation* anim = scene.mAnimations[a];
    rig::Clip clip;
    clip.joints.resize(joints);
    if (!anim) {
      clip.name = "clip " + std::to_string(a);
      r.clips.push_back(std::move(clip));
      continue;
    }
    clip.name = to_string(anim->mName);
    const std::string label = "clip '" + (clip.name.empty() ? std::to_string(a) : clip.name) + "'";
    clip.ticks_per_second_raw = anim->mTicksPerSecond;
    clip.ticks_per_second = rig::effective_ticks_per_second(anim->mTicksPerSecond);
    if (clip.ticks_per_second != clip.ticks_per_second_raw)
      ctx->warn("clip.ticks_per_second", label + " gives no ticks per second: 25 assumed");
    clip.duration_ticks = anim->mDuration;
    if (!std::isfinite(clip.duration_ticks) || clip.duration_ticks < 0.0) {
      ctx->warn("clip.duration", label + " has a negative or non-finite duration: 0 used");
      clip.duration_ticks = 0.0;
    }
    clip.duration_s = static_cast<float>(clip.duration_ticks / clip.ticks_per_second);
    if (clip.duration_ticks == 0.0) ctx->warn("clip.zero_duration", label + " has zero duration: it shows one pose");

    KeyProblems problems;
    size_t unbound = 0, duplicate = 0;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      if (!ch) continue;
      auto it = ctx->joint_by_name.find(to_string(ch->mNodeName));
      if (it == ctx->joint_by_name.end()) {
        ++unbound;
        continue;
      }
      rig::JointChannels& jc = clip.joints[static_cast<size_t>(it->second)];
      if (jc.animated()) {
        ++duplicate;
        continue;
      }
      const double tps = clip.ticks_per_second;
      // Each track its own keys; io::convert_scene shares them (rig::share_keys) once the rig validates.
      jc.translation = append_track<glm::vec3>(ch->mPositionKeys, ch->mNumPositionKeys, tps, rig::Channel::kTranslation,
                                               &clip, &problems);
      jc.rotation = append_track<glm::quat>(ch->mRotationKeys, ch->mNumRotationKeys, tps, rig::Channel::kRotation,
                                            &clip, &problems);
      jc.scale =
          append_track<glm::vec3>(ch->mScalingKeys, ch->mNumScalingKeys, tps, rig::Channel::kScale, &clip, &problems);
      jc.pre = to_extrapolation(ch->mPreState);
      jc.post = to_extrapolation(ch->mPostState);
    }
    if (unbound > 0)
      ctx->warn("clip.unbound_channel",
                label + ": " +
                    rig::counted(unbound, "channel animates a node that is", "channels animate nodes that are") +
                    " not in the file");
    if (duplicate > 0)
      ctx->warn("clip.duplicate_channel",
                label + ": " + rig::counted(duplicate, "joint has", "joints have") + " a second channel, ignored");
    if (problems.unsorted_tracks > 0)
      ctx->warn("clip.unsorted_keys", label + ": " +
                                          rig::counted(problems.unsorted_tracks, "track has", "tracks have") +
                                          " keys out of time order: sorted");
    if (problems.non_finite > 0)
      ctx->warn("clip.non_finite_key", label + ": " + rig::counted(problems.non_finite, "key has", "keys have") +
                                           " a non-finite time or value: dropped");
    if (problems.bad_quaternions > 0)
      ctx->warn("clip.bad_rotation",
                label + ": " + rig::counted(problems.bad_quaternions, "rotation key is", "rotation keys are") +
                    " zero or not finite: dropped");
    r.clips.push_back(std::move(clip));
  }
}

}  // namespace io::detail
