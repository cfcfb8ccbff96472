#include "rig/weight_compare.h"

#include <algorithm>
#include <cmath>

#include "rig/packed_weights.h"
#include "rig/point_bounds.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/skinning_palette.h"
#include "rig/weight_distance.h"
#include "rig/weld.h"

namespace rig {

namespace {

// The first vertex of each distinct bind position of `mesh`, in vertex order.
std::vector<uint32_t> mesh_positions(const Mesh& mesh) {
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

// Skins mesh `m` into `out` with `weights` (and their packed form) as `how` says.
void skin(const Rig& rig, const Mesh& m, const SkinningPalette& palette, const VertexWeights& weights,
          const PackedWeights& packed, Skinner how, std::vector<glm::vec3>* out) {
  out->resize(m.vertex_count());
  if (how == Skinner::kTopFour)
    skinning_method_info(palette.method())
        .skin(palette, packed, m.positions.data(), nullptr, m.vertex_count(), out->data(), nullptr);
  else
    skin_linear_blend(palette.matrices(), rig.skeleton.joint_count(), weights, m.positions.data(), nullptr,
                      m.vertex_count(), out->data(), nullptr);
}

}  // namespace

double model_height(const Rig& rig) {
  PointBounds box;
  for (const Mesh& m : rig.meshes)
    for (const glm::vec3& p : m.positions) box.add(p);
  const double side = box.longest_side();
  return side > 0.0 && std::isfinite(side) ? side : 1.0;
}

bool has_authored_weights(const Rig& rig) {
  for (int j = 0; j < rig.skeleton.joint_count(); ++j)
    if (rig.skeleton.is_bone(j)) return true;
  return false;
}

std::vector<std::vector<uint32_t>> distinct_positions(const Rig& rig) {
  std::vector<std::vector<uint32_t>> out;
  out.reserve(rig.meshes.size());
  for (const Mesh& m : rig.meshes) out.push_back(mesh_positions(m));
  return out;
}

WeightDifference compare_weights(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                 const std::vector<VertexWeights>& a, const std::vector<VertexWeights>& b) {
  WeightDifference out;
  std::vector<double> joint_l1(static_cast<size_t>(std::max(rig.skeleton.joint_count(), 0)), 0.0);
  double l1_total = 0.0;
  size_t agree = 0, above = 0;
  for (size_t m = 0; m < positions.size() && m < a.size() && m < b.size(); ++m) {
    for (uint32_t v : positions[m]) {
      if (v >= a[m].vertex_count() || v >= b[m].vertex_count()) continue;
      double l1 = 0.0;
      // The dominant joint of each: the largest share, the lower joint on ties; -1 for none.
      int64_t dominant_a = -1, dominant_b = -1;
      double best_a = 0.0, best_b = 0.0;
      visit_shares(a[m], v, b[m], v, [&](uint32_t joint, double x, double y) {
        const double d = std::fabs(x - y);
        l1 += d;
        if (joint >= joint_l1.size()) joint_l1.resize(joint + 1, 0.0);
        joint_l1[joint] += d;
        if (x > 0.0 && (dominant_a < 0 || x > best_a || (x == best_a && joint < dominant_a)))
          dominant_a = joint, best_a = x;
        if (y > 0.0 && (dominant_b < 0 || y > best_b || (y == best_b && joint < dominant_b)))
          dominant_b = joint, best_b = y;
      });
      l1_total += l1;
      above += l1 > 0.5 ? 1 : 0;
      agree += dominant_a == dominant_b ? 1 : 0;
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

namespace {

// The frames k / 30 of a clip up to its end, and the end itself when it falls between two.
struct ClipFrames {
  double duration;
  size_t count;
};

ClipFrames clip_frames(const Clip& clip) {
  const double duration = std::isfinite(clip.duration_s) && clip.duration_s > 0.0f ? clip.duration_s : 0.0;
  const size_t whole = static_cast<size_t>(std::floor(duration * 30.0 + 1e-6));
  const bool tail = duration - static_cast<double>(whole) / 30.0 > 1e-6;
  return {duration, whole + 1 + (tail ? 1 : 0)};
}

}  // namespace

size_t comparison_frames(const Rig& rig) {
  size_t frames = rig.clips.empty() ? 1 : 0;
  for (const Clip& clip : rig.clips) frames += clip_frames(clip).count;
  return frames;
}

namespace {

// compare_deformation for each of `methods` (`count` of them, results in out[i]): each pose is
// evaluated once and each side packed once for all of them; per_vertex follows methods[0].
void measure_deformation(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                         const std::vector<VertexWeights>& a, Skinner skin_a, const std::vector<VertexWeights>& b,
                         Skinner skin_b, std::vector<std::vector<float>>* per_vertex, const SkinningMethod* methods,
                         size_t count, DeformationDifference* out) {
  const double height = model_height(rig);
  const size_t meshes = std::min({rig.meshes.size(), positions.size(), a.size(), b.size()});
  std::vector<PackedWeights> packed_a(meshes), packed_b(meshes);
  for (size_t m = 0; m < meshes; ++m) {
    if (skin_a == Skinner::kTopFour) pack_weights(a[m], &packed_a[m]);
    if (skin_b == Skinner::kTopFour) pack_weights(b[m], &packed_b[m]);
  }
  if (per_vertex) {
    per_vertex->assign(meshes, {});
    for (size_t m = 0; m < meshes; ++m) (*per_vertex)[m].assign(rig.meshes[m].vertex_count(), 0.0f);
  }
  // Per method: its palette, the distances' sum, largest and count, and which positions moved.
  struct Measure {
    SkinningPalette palette;
    double sum = 0.0, max = 0.0;
    size_t counted = 0;
    std::vector<std::vector<uint8_t>> moved;
  };
  std::vector<Measure> measures(count);
  for (Measure& e : measures) {
    e.moved.resize(meshes);
    for (size_t m = 0; m < meshes; ++m) e.moved[m].assign(positions[m].size(), 0);
  }
  const double to_percent = 100.0 / height;
  const double one_percent = 0.01 * height;
  std::vector<glm::vec3> posed_a, posed_b;
  size_t frames = 0;
  auto measure = [&](const Pose& pose) {
    ++frames;
    for (size_t i = 0; i < count; ++i) {
      Measure& e = measures[i];
      e.palette.build(methods[i], pose.skinning().data(), rig.skeleton.joint_count());
      for (size_t m = 0; m < meshes; ++m) {
        const Mesh& mesh = rig.meshes[m];
        skin(rig, mesh, e.palette, a[m], packed_a[m], skin_a, &posed_a);
        skin(rig, mesh, e.palette, b[m], packed_b[m], skin_b, &posed_b);
        if (per_vertex && i == 0) {
          float* largest = (*per_vertex)[m].data();
          for (size_t v = 0; v < mesh.vertex_count(); ++v) {
            const double d = glm::length(glm::dvec3(posed_a[v]) - glm::dvec3(posed_b[v])) * to_percent;
            if (std::isfinite(d)) largest[v] = std::max(largest[v], static_cast<float>(d));
          }
        }
        for (size_t k = 0; k < positions[m].size(); ++k) {
          const uint32_t v = positions[m][k];
          const double d = glm::length(glm::dvec3(posed_a[v]) - glm::dvec3(posed_b[v]));
          if (!std::isfinite(d)) continue;
          e.sum += d;
          e.max = std::max(e.max, d);
          ++e.counted;
          if (d > one_percent) e.moved[m][k] = 1;
        }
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
    const ClipFrames clip_poses = clip_frames(clip);
    for (size_t k = 0; k < clip_poses.count; ++k) {
      const double t = std::min(static_cast<double>(k) / 30.0, clip_poses.duration);
      pose.evaluate(rig.skeleton, clip, static_cast<float>(t), false);
      measure(pose);
    }
  }
  for (size_t i = 0; i < count; ++i) {
    const Measure& e = measures[i];
    DeformationDifference& d = out[i];
    d = DeformationDifference{};
    d.frames = frames;
    d.height = height;
    d.mean_percent = e.counted ? 100.0 * e.sum / static_cast<double>(e.counted) / height : 0.0;
    d.max_percent = 100.0 * e.max / height;
    for (const std::vector<uint8_t>& flags : e.moved)
      for (uint8_t f : flags) d.moved_over_1_percent += f;
  }
}

}  // namespace

DeformationDifference compare_deformation(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                          const std::vector<VertexWeights>& a, Skinner skin_a,
                                          const std::vector<VertexWeights>& b, Skinner skin_b,
                                          std::vector<std::vector<float>>* per_vertex, SkinningMethod method) {
  DeformationDifference out;
  measure_deformation(rig, positions, a, skin_a, b, skin_b, per_vertex, &method, 1, &out);
  return out;
}

DeformationByMethod compare_deformation_by_method(const Rig& rig, const std::vector<std::vector<uint32_t>>& positions,
                                                  const std::vector<VertexWeights>& a,
                                                  const std::vector<VertexWeights>& b) {
  SkinningMethod methods[kSkinningMethodCount];
  for (size_t i = 0; i < kSkinningMethodCount; ++i) methods[i] = skinning_methods()[i].id;
  DeformationByMethod out;
  measure_deformation(rig, positions, a, Skinner::kTopFour, b, Skinner::kTopFour, nullptr, methods,
                      kSkinningMethodCount, out.data());
  return out;
}

std::vector<std::vector<float>> four_influence_motion(const Rig& rig) {
  std::vector<VertexWeights> file;
  bool over_four = false;
  for (const Mesh& m : rig.meshes) {
    file.push_back(m.authored);
    for (size_t v = 0; v < m.authored.vertex_count() && !over_four; ++v) over_four = m.authored.count(v) > 4;
  }
  std::vector<std::vector<float>> out;
  if (!over_four) {  // nothing is dropped: nothing moves
    for (const Mesh& m : rig.meshes) out.emplace_back(m.vertex_count(), 0.0f);
    return out;
  }
  compare_deformation(rig, distinct_positions(rig), file, Skinner::kEveryInfluence, file, Skinner::kTopFour, &out);
  return out;
}

}  // namespace rig
