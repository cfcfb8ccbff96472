#pragma once
// Checks for rig::share_keys shared by the rig and io tests: a clip with shared key storage
// samples the same bits as its unshared layout (clip_fixture.h's fixture::unshared).

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "rig/clip_fixture.h"
#include "rig/pose.h"
#include "rig/sampler.h"

namespace fixture {

// The bytes `clip`'s keys take: its JointChannels, key times, values and tangents (the vectors'
// sizes, not their capacity; the name and the clip's scalars are not counted). What
// docs/PERFORMANCE.md's clip-memory figures count.
inline size_t key_bytes(const rig::Clip& c) {
  auto size = [](const auto& v) { return v.size() * sizeof(v[0]); };
  return size(c.joints) + size(c.key_times_s) + size(c.translation_values) + size(c.rotation_values) +
         size(c.scale_values) + size(c.translation_in_tangents) + size(c.translation_out_tangents) +
         size(c.rotation_in_tangents) + size(c.rotation_out_tangents) + size(c.scale_in_tangents) +
         size(c.scale_out_tangents);
}

// True when the two probes' results, methods, keys and factors are equal bit for bit.
inline bool same_probe(const rig::ChannelProbe& a, const rig::ChannelProbe& b) {
  return a.method == b.method && a.key_before == b.key_before && a.key_after == b.key_after &&
         std::memcmp(&a.result, &b.result, sizeof a.result) == 0 &&
         std::memcmp(&a.value_before, &b.value_before, sizeof a.value_before) == 0 &&
         std::memcmp(&a.value_after, &b.value_after, sizeof a.value_after) == 0 &&
         std::memcmp(&a.factor, &b.factor, sizeof a.factor) == 0;
}

// Samples `shared` and `plain` (the same clip in two layouts) through rig::Pose (the lanes and
// the general sampler) and rig::probe_joint (the general sampler) at 60 fps from before the
// clip's start to after its end, looped and not, at every key time and just after it, and at
// random times, and expects the same local matrices and probes bit for bit.
inline void expect_same_sampling(const rig::Skeleton& s, const rig::Clip& shared, const rig::Clip& plain,
                                 const std::string& what) {
  rig::Pose a, b;
  a.reset(s, &shared);
  b.reset(s, &plain);
  const size_t bytes = static_cast<size_t>(s.joint_count()) * sizeof(glm::mat4);
  int mismatches = 0, probes = 0;
  auto at = [&](float t, bool loop, bool probe) {
    a.evaluate(s, shared, t, loop);
    b.evaluate(s, plain, t, loop);
    if (std::memcmp(a.local().data(), b.local().data(), bytes) != 0 && mismatches++ < 5)
      ADD_FAILURE() << what << ": local matrices differ at " << t << " s" << (loop ? " (looped)" : "");
    if (!probe) return;
    for (int j = 0; j < s.joint_count(); ++j) {
      const rig::JointProbe pa = rig::probe_joint(shared, s, j, t), pb = rig::probe_joint(plain, s, j, t);
      ++probes;
      if (!(same_probe(pa.translation, pb.translation) && same_probe(pa.rotation, pb.rotation) &&
            same_probe(pa.scale, pb.scale)) &&
          mismatches++ < 5)
        ADD_FAILURE() << what << ": joint " << j << " probes differently at " << t << " s";
    }
  };
  const float d = shared.duration_s;
  int frame = 0;
  for (float t = -0.3f; t <= d + 0.3f; t += 1.0f / 60.0f, ++frame) {
    at(t, false, frame % 7 == 0);
    at(t, true, false);
  }
  for (float t : plain.key_times_s) {
    at(t, false, false);
    at(std::nextafter(t, INFINITY), false, false);
  }
  uint32_t state = 2463534242u;
  for (int i = 0; i < 300; ++i) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    const float t = (static_cast<float>(state % 100000) / 100000.0f) * (d + 1.0f) - 0.5f;
    at(t, false, i % 10 == 0);
  }
  EXPECT_GT(probes, 0) << what;
}

}  // namespace fixture
