#include "io/rig_compare.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "rig/pose.h"
#include "rig/skinning.h"

namespace rig_compare {

namespace {

std::string joint_label(const rig::Skeleton& s, int j) {
  return "joint " + std::to_string(j) + " '" + s.names[j] + "'";
}

// The nearest ancestor of `j` in `back` that is a match of some original joint, or -1.
int matched_ancestor(const rig::Skeleton& back, const std::vector<int>& original_of, int j) {
  for (int p = back.parents[j]; p >= 0; p = back.parents[p])
    if (original_of[p] >= 0) return p;
  return -1;
}

// Matches every original joint to a joint of `back` by expected name, parents first, choosing
// among joints of one name the one under the match of the original's parent.
std::string match_joints(const rig::Skeleton& a, const rig::Skeleton& b, const std::vector<std::string>& names,
                         std::vector<int>* match) {
  std::unordered_map<std::string, std::vector<int>> by_name;
  for (int j = 0; j < b.joint_count(); ++j) by_name[b.names[j]].push_back(j);
  match->assign(static_cast<size_t>(a.joint_count()), -1);
  std::vector<int> original_of(static_cast<size_t>(b.joint_count()), -1);
  for (int j = 0; j < a.joint_count(); ++j) {
    const auto found = by_name.find(names[j]);
    if (found == by_name.end())
      return joint_label(a, j) + " is not in the read-back rig (expected as '" + names[j] + "')";
    const int want_parent = a.parents[j] < 0 ? -1 : (*match)[a.parents[j]];
    int chosen = -1;
    for (int candidate : found->second) {
      if (original_of[candidate] >= 0) continue;
      if (matched_ancestor(b, original_of, candidate) == want_parent) {
        chosen = candidate;
        break;
      }
    }
    if (chosen < 0) return joint_label(a, j) + " is in the read-back rig, but not under the match of its parent";
    (*match)[j] = chosen;
    original_of[chosen] = j;
  }
  return {};
}

float diagonal(const rig::Rig& r) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const rig::Mesh& m : r.meshes)
    for (const glm::vec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  const float d = glm::length(hi - lo);
  return std::isfinite(d) && d > 0.0f ? d : 1.0f;
}

// Skins every mesh of `r` with the pose's skinning matrices into `out` (one array per mesh).
void skin_all(const rig::Rig& r, const std::vector<rig::VertexWeights>& weights, const rig::Pose& pose,
              std::vector<std::vector<glm::vec3>>* out) {
  out->resize(r.meshes.size());
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& mesh = r.meshes[m];
    (*out)[m].resize(mesh.vertex_count());
    rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), weights[m], mesh.positions.data(), nullptr,
                           mesh.vertex_count(), (*out)[m].data(), nullptr);
  }
}

// The largest distance between matched corners of the two rigs' meshes, and where it is.
float worst_corner(const rig::Rig& a, const std::vector<std::vector<glm::vec3>>& pa, const rig::Rig& b,
                   const std::vector<std::vector<glm::vec3>>& pb, std::string* where) {
  float worst = 0.0f;
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const std::vector<uint32_t>& ia = a.meshes[m].indices;
    const std::vector<uint32_t>& ib = b.meshes[m].indices;
    for (size_t k = 0; k < ia.size(); ++k) {
      const float d = glm::length(pa[m][ia[k]] - pb[m][ib[k]]);
      if (!(d <= worst)) {
        worst = std::isnan(d) ? INFINITY : d;
        *where = "mesh " + std::to_string(m) + " vertex " + std::to_string(ia[k]);
      }
    }
  }
  return worst;
}

}  // namespace

Result compare(const rig::Rig& original, const rig::Rig& back, const Expectations& expect) {
  Result result;
  const rig::Skeleton& a = original.skeleton;
  const rig::Skeleton& b = back.skeleton;
  if (expect.joint_names.size() != static_cast<size_t>(a.joint_count())) {
    result.problem = "the expectations name " + std::to_string(expect.joint_names.size()) + " joints, the rig has " +
                     std::to_string(a.joint_count());
    return result;
  }
  std::vector<int> match;
  if (std::string p = match_joints(a, b, expect.joint_names, &match); !p.empty()) {
    result.problem = p;
    return result;
  }

  if (back.clips.size() != original.clips.size()) {
    result.problem =
        std::to_string(back.clips.size()) + " clips read back, " + std::to_string(original.clips.size()) + " exported";
    return result;
  }
  for (size_t c = 0; c < original.clips.size(); ++c) {
    const float d = std::fabs(back.clips[c].duration_s - original.clips[c].duration_s);
    result.worst_duration_s = std::max(result.worst_duration_s, d);
    if (!(d <= expect.duration_tolerance_s)) {
      result.problem = "clip " + std::to_string(c) + " lasts " + std::to_string(back.clips[c].duration_s) +
                       " s read back, " + std::to_string(original.clips[c].duration_s) + " s exported";
      return result;
    }
  }

  if (back.meshes.size() != original.meshes.size()) {
    result.problem = std::to_string(back.meshes.size()) + " meshes read back, " +
                     std::to_string(original.meshes.size()) + " exported";
    return result;
  }
  const float diag = diagonal(original);
  const float tolerance = expect.vertex_tolerance * diag;
  std::vector<rig::VertexWeights> weights_a, weights_b;
  for (size_t m = 0; m < original.meshes.size(); ++m) {
    const rig::Mesh& ma = original.meshes[m];
    const rig::Mesh& mb = back.meshes[m];
    if (mb.triangle_count() != ma.triangle_count()) {
      result.problem = "mesh " + std::to_string(m) + " has " + std::to_string(mb.triangle_count()) +
                       " triangles read back, " + std::to_string(ma.triangle_count()) + " exported";
      return result;
    }
    for (size_t k = 0; k < ma.indices.size(); ++k) {
      const float d = glm::length(ma.positions[ma.indices[k]] - mb.positions[mb.indices[k]]);
      if (!(d <= tolerance)) {
        result.problem = "mesh " + std::to_string(m) + " corner " + std::to_string(k) + ": bind positions differ by " +
                         std::to_string(d);
        return result;
      }
    }
    if (ma.has_color) {
      const float d = glm::length(ma.color - mb.color);
      if (!mb.has_color || !(d <= 1e-5f)) {
        result.problem = "mesh " + std::to_string(m) + " has lost its colour (off by " + std::to_string(d) + ")";
        return result;
      }
    }
    weights_a.push_back(expect.max_influences > 0 ? rig::keep_largest_influences(ma.authored, expect.max_influences)
                                                  : ma.authored);
    weights_b.push_back(mb.authored);
  }

  rig::Pose pa, pb;
  std::vector<std::vector<glm::vec3>> sa, sb;
  auto check = [&](const std::string& when) {
    skin_all(original, weights_a, pa, &sa);
    skin_all(back, weights_b, pb, &sb);
    std::string where;
    const float worst = worst_corner(original, sa, back, sb, &where) / diag;
    result.worst_vertex = std::max(result.worst_vertex, worst);
    ++result.poses_compared;
    if (!(worst <= expect.vertex_tolerance) && result.problem.empty())
      result.problem = when + ": " + where + " is " + std::to_string(worst) + " of the diagonal away";
  };
  if (original.clips.empty()) {
    pa.reset(a, nullptr);
    pb.reset(b, nullptr);
    pa.evaluate_rest(a);
    pb.evaluate_rest(b);
    check("rest pose");
  }
  for (size_t c = 0; c < original.clips.size(); ++c) {
    pa.reset(a, &original.clips[c]);
    pb.reset(b, &back.clips[c]);
    for (int i = 0; i <= 4; ++i) {
      const float t = original.clips[c].duration_s * static_cast<float>(i) / 4.0f;
      pa.evaluate(a, original.clips[c], t, false);
      pb.evaluate(b, back.clips[c], t, false);
      check("clip " + std::to_string(c) + " at " + std::to_string(t) + " s");
    }
  }
  return result;
}

}  // namespace rig_compare
