// rig::share_keys on the real models: every clip keeps Assimp's key times and values key for key
// (read independently from Assimp's aiNodeAnim), samples the same bits as its unshared layout,
// and takes fewer bytes. Prints, per model and for the synthetic rigs, the bytes per key of
// Assimp's keys, of the clip before key sharing and after (docs/PERFORMANCE.md (i)).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include "io/assimp_reference.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/key_sharing.h"
#include "rig/synthetic_rig.h"

namespace {

// The bytes of a clip's keys in the layout before key sharing (main at d393f90): a float time
// and the value per key of every track, tangents as stored, 40 bytes per JointChannels.
size_t unshared_layout_bytes(const rig::Clip& c) {
  size_t keys_vec3 = 0, keys_quat = 0;
  for (const rig::JointChannels& j : c.joints) {
    keys_vec3 += j.translation.count + j.scale.count;
    keys_quat += j.rotation.count;
  }
  const size_t tangents = (c.translation_in_tangents.size() + c.translation_out_tangents.size() +
                           c.scale_in_tangents.size() + c.scale_out_tangents.size()) *
                              sizeof(glm::vec3) +
                          (c.rotation_in_tangents.size() + c.rotation_out_tangents.size()) * sizeof(glm::quat);
  return keys_vec3 * (4 + sizeof(glm::vec3)) + keys_quat * (4 + sizeof(glm::quat)) + tangents + c.joints.size() * 40;
}

size_t key_count(const rig::Clip& c) {
  size_t n = 0;
  for (const rig::JointChannels& j : c.joints) n += j.translation.count + j.rotation.count + j.scale.count;
  return n;
}

struct Bytes {
  size_t keys = 0, assimp = 0, before = 0, after = 0, constant_tracks = 0, tracks = 0;
  void add(const rig::Clip& c) {
    keys += key_count(c);
    before += unshared_layout_bytes(c);
    after += fixture::key_bytes(c);
    for (const rig::JointChannels& j : c.joints)
      for (const rig::Track* t : {&j.translation, &j.rotation, &j.scale}) {
        tracks += t->count > 0 ? 1 : 0;
        constant_tracks += t->constant ? 1 : 0;
      }
  }
  void print(const std::string& what) const {
    if (keys == 0) return;
    const double k = static_cast<double>(keys);
    std::printf(
        "[ bytes ] %-44s %7zu keys, %3zu of %3zu tracks constant: Assimp %6.1f B/key (%zu B), before %5.1f "
        "(%zu B), after %5.1f (%zu B), %.0f%% saved\n",
        what.c_str(), keys, constant_tracks, tracks, assimp > 0 ? assimp / k : 0.0, assimp, before / k, before,
        after / k, after, 100.0 * (1.0 - static_cast<double>(after) / static_cast<double>(before)));
  }
};

// Assimp's own bytes for an animation: its aiNodeAnims and their keys (24 bytes each).
size_t assimp_bytes(const aiAnimation& a) {
  size_t n = 0;
  for (unsigned c = 0; c < a.mNumChannels; ++c) {
    const aiNodeAnim* ch = a.mChannels[c];
    n += sizeof(aiNodeAnim) + sizeof(aiNodeAnim*) + (ch->mNumPositionKeys + ch->mNumScalingKeys) * sizeof(aiVectorKey) +
         ch->mNumRotationKeys * sizeof(aiQuatKey);
  }
  return n;
}

std::vector<test_models::Model> models() {
  std::vector<test_models::Model> m = test_models::named_models();
  m.push_back({"Collada_anims_with_full_rotations_between_keys",
               std::string(RIGSCOPE_ASSIMP_MODELS) + "/Collada/anims_with_full_rotations_between_keys.DAE"});
  return m;
}

// Assimp's keys of one channel against the track's, read through its accessors; tracks whose
// keys the loader dropped or sorted are skipped (load_test covers those).
template <class AiKey, class Value, class Convert>
void expect_file_keys(const rig::Clip& clip, const rig::Track& t, const AiKey* keys, unsigned count,
                      const std::vector<Value>& values, Convert convert, const std::string& what, int* compared) {
  if (t.count != count) return;
  for (unsigned k = 1; k < count; ++k)
    if (keys[k].mTime < keys[k - 1].mTime) return;
  for (unsigned k = 0; k < count; ++k) {
    ASSERT_EQ(clip.times_s(t)[k], static_cast<float>(keys[k].mTime / clip.ticks_per_second)) << what << " key " << k;
    const Value v = convert(keys[k].mValue), ours = values[t.value_index(k)];
    for (int i = 0; i < Value::length(); ++i)
      ASSERT_NEAR(ours[i], v[i], 1e-6f * (1.0f + std::fabs(v[i]))) << what << " key " << k;
  }
  ++*compared;
}

TEST(KeySharingModels, EveryModelKeepsItsKeysSamplesAsUnsharedAndShrinks) {
  Bytes all;
  int files = 0;
  for (const test_models::Model& m : models()) {
    if (!test_models::available(m)) {
      std::printf("[ skip  ] %s is not installed\n", m.path.c_str());
      continue;
    }
    const io::LoadResult loaded = io::load_rig(m.path);
    ASSERT_TRUE(loaded.ok()) << m.path << ": " << loaded.error;
    Assimp::Importer importer;
    const aiScene* scene = reference::import(&importer, m.path);
    ASSERT_NE(scene, nullptr) << m.path;
    const rig::Rig& r = *loaded.rig;
    ++files;
    Bytes b;
    int compared = 0;
    for (size_t c = 0; c < r.clips.size(); ++c) {
      const rig::Clip& clip = r.clips[c];
      b.add(clip);
      if (c < scene->mNumAnimations) {
        const aiAnimation& a = *scene->mAnimations[c];
        b.assimp += assimp_bytes(a);
        for (unsigned i = 0; i < a.mNumChannels; ++i) {
          const aiNodeAnim* ch = a.mChannels[i];
          const int j = rig::find_joint(r.skeleton, ch->mNodeName.C_Str());
          if (j < 0) continue;
          const rig::JointChannels& jc = clip.joints[static_cast<size_t>(j)];
          const std::string what = m.label + " clip " + std::to_string(c) + " " + ch->mNodeName.C_Str();
          auto vec = [](const aiVector3D& v) { return glm::vec3(v.x, v.y, v.z); };
          auto quat = [](const aiQuaternion& q) { return glm::normalize(glm::vec4(q.x, q.y, q.z, q.w)); };
          std::vector<glm::vec4> rotations;  // x, y, z, w, as `quat` gives them
          for (const glm::quat& q : clip.rotation_values) rotations.emplace_back(q.x, q.y, q.z, q.w);
          expect_file_keys(clip, jc.translation, ch->mPositionKeys, ch->mNumPositionKeys, clip.translation_values, vec,
                           what + " translation", &compared);
          expect_file_keys(clip, jc.rotation, ch->mRotationKeys, ch->mNumRotationKeys, rotations, quat,
                           what + " rotation", &compared);
          expect_file_keys(clip, jc.scale, ch->mScalingKeys, ch->mNumScalingKeys, clip.scale_values, vec,
                           what + " scale", &compared);
        }
      }
      const rig::Clip plain = fixture::unshared(clip);
      EXPECT_LE(fixture::key_bytes(clip), fixture::key_bytes(plain)) << m.label;
      fixture::expect_same_sampling(r.skeleton, clip, plain, m.label + " clip " + std::to_string(c));
    }
    if (!r.clips.empty()) {
      EXPECT_GT(compared, 0) << m.label;
    }
    b.print(m.label);
    all.keys += b.keys, all.assimp += b.assimp, all.before += b.before, all.after += b.after;
    all.tracks += b.tracks, all.constant_tracks += b.constant_tracks;
  }
  all.print("all models");
  if (files == 0) GTEST_SKIP() << "no test model is installed";
}

TEST(KeySharingModels, SyntheticRigsPrintTheirBytes) {
  for (int joints : {20, 65, 256, 1024}) {
    for (float late : {0.0f, 0.5f}) {
      rig::SyntheticRigSpec spec;
      spec.vertices = 200;
      spec.joints = joints;
      spec.late_start_s = spec.early_end_s = late;
      const rig::Rig r = rig::make_synthetic_rig(spec);
      Bytes b;
      b.add(r.clips[0]);
      // What Assimp would hold for the same keys: an aiNodeAnim per joint, 24 bytes per key.
      b.assimp = static_cast<size_t>(joints) * (sizeof(aiNodeAnim) + sizeof(aiNodeAnim*)) + b.keys * 24;
      b.print("synthetic " + std::to_string(joints) + " joints" + (late > 0.0f ? ", partial keys" : ""));
      EXPECT_LT(b.after, b.before);
    }
  }
}

}  // namespace
