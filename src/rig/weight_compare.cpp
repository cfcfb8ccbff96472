#include "rig/weight_compare.h"

#include <algorithm>
#include <cmath>

#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/weld.h"

namespace rig {

namespace {

// The first vertex of each distinct bind position of `mesh`, in vertex order.
std::vector<uint32_t> distinct_positions(const Mesh& mesh) {
  std::vector<uint32_t> ids;
  const uint32_t count = weld_positions(mesh.positions, &ids);
  std::vector<uint32_t> first(count, UINT32_MAX), out;
  out.reserve(count);
  for (uint32_t v = 0; v < ids.size(); ++v)
    if (first[ids[v]] == UINT32_MAX) {
      first[ids[v]] = v;
      out.push_back(v);
    }
  return out;
}

// Vertex v's weights as a distribution, ordered by joint (see WeightDifference).
void distribution(const VertexWeights& w, size_t v, std::vector<Influence>* out) {
  out->clear();
  if (v >= w.vertex_count()) return;
  for (const Influence* i = w.begin(v); i != w.end(v); ++i)
    if (i->weight > 0.0f && std::isfinite(i->weight)) out->push_back(*i);
  std::sort(out->begin(), out->end(), [](const Influence& x, const Influence& y) { return x.joint < y.joint; });
  size_t kept = 0;
  double sum = 0.0;
  for (size_t k = 0; k < out->size(); ++k) {
    if (kept > 0 && (*out)[kept - 1].joint == (*out)[k].joint) {
      (*out)[kept - 1].weight += (*out)[k].weight;
    } else {
      (*out)[kept++] = (*out)[k];
    }
    sum += (*out)[k].weight;
  }
  out->resize(kept);
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    out->clear();
    return;
  }
  for (Influence& i : *out) i.weight = static_cast<float>(i.weight / sum);
}

// The joint with the largest weight of a distribution (the lower joint on ties), or -1.
int64_t dominant(const std::vector<Influence>& d) {
  int64_t best = -1;
  float weight = 0.0f;
  for (const Influence& i : d)
    if (best < 0 || i.weight > weight) {
      best = i.joint;
      weight = i.weight;
    }
  return best;
}

double model_height(const Rig& rig) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const Mesh& m : rig.meshes)
    for (const glm::vec3& p : m.positions)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double side = lo.x <= hi.x ? std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) : 0.0f;
  return side > 0.0 && std::isfinite(side) ? side : 1.0;
}

// Skins mesh `m` into `out` with `weights` (and their packed form) as `how` says.
void skin(const Rig& rig, const Mesh& m, const glm::mat4* skinning, const VertexWeights& weights,
          const PackedWeights& packed, Skinner how, std::vector<glm::vec3>* out) {
  out->resize(m.vertex_count());
  if (how == Skinner::kTopFour)
    skin_packed(skinning, packed, m.positions.data(), nullptr, m.vertex_count(), out->data(), nullptr);
  else
    skin_linear_blend(skinning, rig.skeleton.joint_count(), weights, m.positions.data(), nullptr, m.vertex_count(),
                      out->data(), nullptr);
}

}  // namespace

WeightDifference compare_weights(const Rig& rig, const std::vector<VertexWeights>& a,
                                 const std::vector<VertexWeights>& b) {
  WeightDifference out;
  std::vector<double> joint_l1(static_cast<size_t>(std::max(rig.skeleton.joint_count(), 0)), 0.0);
  std::vector<Influence> da, db;
  double l1_total = 0.0;
  size_t agree = 0, above = 0;
  for (size_t m = 0; m < rig.meshes.size() && m < a.size() && m < b.size(); ++m) {
    for (uint32_t v : distinct_positions(rig.meshes[m])) {
      distribution(a[m], v, &da);
      distribution(b[m], v, &db);
      double l1 = 0.0;
      auto add = [&](uint32_t joint, double difference) {
        l1 += difference;
        if (joint >= joint_l1.size()) joint_l1.resize(joint + 1, 0.0);
        joint_l1[joint] += difference;
      };
      // Both ordered by joint: one merge.
      size_t i = 0, k = 0;
      while (i < da.size() || k < db.size()) {
        if (k == db.size() || (i < da.size() && da[i].joint < db[k].joint)) {
          add(da[i].joint, da[i].weight), ++i;
        } else if (i == da.size() || db[k].joint < da[i].joint) {
          add(db[k].joint, db[k].weight), ++k;
        } else {
          add(da[i].joint, std::fabs(static_cast<double>(da[i].weight) - db[k].weight)), ++i, ++k;
        }
      }
      l1_total += l1;
      above += l1 > 0.5 ? 1 : 0;
      agree += dominant(da) == dominant(db) ? 1 : 0;
      ++out.positions;
    }
  }
  const double n = static_cast<double>(out.positions);
  out.mean_l1 = out.positions ? l1_total / n : 0.0;
  out.dominant_agreement = out.positions ? static_cast<double>(agree) / n : 1.0;
  out.share_above_half = out.positions ? static_cast<double>(above) / n : 0.0;
  for (uint32_t j = 0; j < joint_l1.size(); ++j)
    if (joint_l1[j] > 0.0) out.joints.push_back({j, joint_l1[j]});
  std::stable_sort(out.joints.begin(), out.joints.end(),
                   [](const JointDifference& x, const JointDifference& y) { return x.l1 > y.l1; });
  return out;
}

DeformationDifference compare_deformation(const Rig& rig, const std::vector<VertexWeights>& a, Skinner skin_a,
                                          const std::vector<VertexWeights>& b, Skinner skin_b) {
  DeformationDifference out;
  out.height = model_height(rig);
  const size_t meshes = std::min({rig.meshes.size(), a.size(), b.size()});
  std::vector<std::vector<uint32_t>> positions(meshes);
  std::vector<std::vector<uint8_t>> moved(meshes);
  std::vector<PackedWeights> packed_a(meshes), packed_b(meshes);
  for (size_t m = 0; m < meshes; ++m) {
    positions[m] = distinct_positions(rig.meshes[m]);
    moved[m].assign(positions[m].size(), 0);
    if (skin_a == Skinner::kTopFour) pack_weights(a[m], &packed_a[m]);
    if (skin_b == Skinner::kTopFour) pack_weights(b[m], &packed_b[m]);
  }
  std::vector<glm::vec3> posed_a, posed_b;
  double sum = 0.0, max = 0.0;
  size_t counted = 0;
  const double one_percent = 0.01 * out.height;
  auto measure = [&](const Pose& pose) {
    ++out.frames;
    for (size_t m = 0; m < meshes; ++m) {
      const Mesh& mesh = rig.meshes[m];
      skin(rig, mesh, pose.skinning().data(), a[m], packed_a[m], skin_a, &posed_a);
      skin(rig, mesh, pose.skinning().data(), b[m], packed_b[m], skin_b, &posed_b);
      for (size_t k = 0; k < positions[m].size(); ++k) {
        const uint32_t v = positions[m][k];
        const double d = glm::length(glm::dvec3(posed_a[v]) - glm::dvec3(posed_b[v]));
        if (!std::isfinite(d)) continue;
        sum += d;
        max = std::max(max, d);
        ++counted;
        if (d > one_percent) moved[m][k] = 1;
      }
    }
  };
  Pose pose;
  if (rig.clips.empty()) {
    pose.reset(rig.skeleton, nullptr);
    pose.evaluate_rest(rig.skeleton);
    measure(pose);
  }
  for (const Clip& clip : rig.clips) {
    pose.reset(rig.skeleton, &clip);
    const double duration = std::isfinite(clip.duration_s) && clip.duration_s > 0.0f ? clip.duration_s : 0.0;
    // Frames k / 30 up to the end, and the end itself when it falls between two.
    const size_t whole = static_cast<size_t>(std::floor(duration * 30.0 + 1e-6));
    const bool tail = duration - static_cast<double>(whole) / 30.0 > 1e-6;
    for (size_t k = 0; k <= whole + (tail ? 1 : 0); ++k) {
      const double t = std::min(static_cast<double>(k) / 30.0, duration);
      pose.evaluate(rig.skeleton, clip, static_cast<float>(t), false);
      measure(pose);
    }
  }
  out.mean_percent = counted ? 100.0 * sum / static_cast<double>(counted) / out.height : 0.0;
  out.max_percent = 100.0 * max / out.height;
  for (const std::vector<uint8_t>& flags : moved)
    for (uint8_t f : flags) out.moved_over_1_percent += f;
  return out;
}

}  // namespace rig
