#include "rig/rig_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "rig/nearest_joints.h"
#include "rig/point_bounds.h"

namespace rig {

namespace {

// Adds warning `code` when `count` > 0: the count and `one` when it is 1, `many` otherwise.
void add(Diagnostics* out, const char* code, size_t count, const std::string& one, const std::string& many) {
  if (count > 0) out->push_back({code, std::to_string(count) + " " + (count == 1 ? one : many)});
}

std::string quoted(const Skeleton& s, int j) {
  return "'" + s.names[static_cast<size_t>(j)] + "'";
}

float tolerance_of(const std::vector<glm::vec3>& joints_at, const std::vector<Mesh>& meshes) {
  PointBounds box;
  for (const glm::vec3& p : joints_at) box.add(p);
  for (const Mesh& m : meshes)
    for (const glm::vec3& p : m.positions) box.add(p);
  const float size = box.diagonal();
  return std::isfinite(size) && size > 0.0f ? size * 1e-5f : 1e-9f;
}

void check_skeleton_at(const Skeleton& s, const std::vector<glm::vec3>& at, float tolerance, Diagnostics* out) {
  const int n = s.joint_count();
  const float tol2 = tolerance * tolerance;
  auto close = [&](int a, int b) {
    const glm::vec3 d = at[static_cast<size_t>(a)] - at[static_cast<size_t>(b)];
    return glm::dot(d, d) <= tol2;
  };

  size_t zero_length = 0;
  int first_zero = -1;
  for (int j = 0; j < n; ++j) {
    const int p = s.parents[static_cast<size_t>(j)];
    if (p >= 0 && s.is_bone(j) && s.is_bone(p) && close(j, p)) {
      if (zero_length++ == 0) first_zero = j;
    }
  }
  const std::string zero = first_zero >= 0 ? quoted(s, first_zero) : std::string();
  add(out, "skeleton.zero_length_bone", zero_length,
      "joint sits at its parent's bind position (a zero-length bone), " + zero +
          ": it has no direction, and nearest-joint weighting cannot tell it from its parent",
      "joints sit at their parent's bind position (zero-length bones), first " + zero +
          ": they have no direction, and nearest-joint weighting cannot tell them apart");

  // Coincident pairs that are not parent and child: sort by x, compare within the tolerance.
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return at[static_cast<size_t>(a)].x < at[static_cast<size_t>(b)].x; });
  size_t coincident = 0;
  int first_a = -1, first_b = -1;
  for (size_t i = 0; i < order.size(); ++i) {
    for (size_t k = i + 1; k < order.size(); ++k) {
      const int a = order[i], b = order[k];
      if (!(at[static_cast<size_t>(b)].x - at[static_cast<size_t>(a)].x <= tolerance)) break;
      if (!s.is_bone(a) || !s.is_bone(b) || s.parents[static_cast<size_t>(a)] == b ||
          s.parents[static_cast<size_t>(b)] == a || !close(a, b))
        continue;
      if (coincident++ == 0) first_a = std::min(a, b), first_b = std::max(a, b);
    }
  }
  const std::string pair = first_a >= 0 ? quoted(s, first_a) + " and " + quoted(s, first_b) : std::string();
  add(out, "skeleton.coincident_joints", coincident,
      "pair of joints shares a bind position without being parent and child, " + pair +
          ": computed weights go to the lower-numbered one",
      "pairs of joints share a bind position without being parent and child, first " + pair +
          ": computed weights go to the lower-numbered one");

  if (n > kByteIndexJointLimit)
    out->push_back(
        {"skeleton.joint_limit", std::to_string(n) + " joints: more than the " + std::to_string(kByteIndexJointLimit) +
                                     " that 8-bit joint indices address (glTF UNSIGNED_BYTE joints, many engines' bone "
                                     "limit); rigscope draws them all"});
}

void check_meshes_at(const Skeleton& s, const std::vector<glm::vec3>& at, const std::vector<Mesh>& meshes,
                     float tolerance, Diagnostics* out) {
  if (s.joint_count() == 0) return;
  std::vector<NearestPair> nearest;
  size_t on_joint = 0;
  int first_joint = -1;
  for (const Mesh& m : meshes) {
    nearest.resize(m.positions.size());
    // On the loading thread: waking (or, at the first load, starting) the pool costs more than
    // the search on the small files most loads are.
    nearest_one_serial(m.positions.data(), m.positions.size(), at, nearest.data());
    for (const NearestPair& p : nearest) {
      if (p.d1 <= tolerance * tolerance) {
        if (on_joint++ == 0) first_joint = static_cast<int>(p.first);
      }
    }
  }
  const std::string joint = first_joint >= 0 ? quoted(s, first_joint) : std::string();
  add(out, "mesh.vertex_on_joint", on_joint,
      "vertex lies on a joint's bind position, on " + joint + ": distance weighting binds it to that joint alone",
      "vertices lie on a joint's bind position, first on " + joint + ": distance weighting binds them to it alone");
}

}  // namespace

float degenerate_tolerance(const Skeleton& skeleton, const std::vector<Mesh>& meshes) {
  return tolerance_of(bind_joint_positions(skeleton), meshes);
}

void check_skeleton(const Skeleton& skeleton, float tolerance, Diagnostics* out) {
  check_skeleton_at(skeleton, bind_joint_positions(skeleton), tolerance, out);
}

void check_meshes(const Skeleton& skeleton, const std::vector<Mesh>& meshes, float tolerance, Diagnostics* out) {
  check_meshes_at(skeleton, bind_joint_positions(skeleton), meshes, tolerance, out);
}

void check_clip(const Clip& c, const Skeleton& s, Diagnostics* out) {
  size_t zero_scale = 0, single = 0, duplicate = 0, negative = 0;
  int first_zero = -1, first_single = -1, first_duplicate = -1, first_negative = -1;
  auto note = [](size_t* count, int* first, int joint) {
    if ((*count)++ == 0) *first = joint;
  };
  auto times_of = [&](const Track& t, int joint) {
    const float* times = c.times_s(t);
    if (t.count == 1) note(&single, &first_single, joint);
    bool dup = false, neg = false;
    for (uint32_t k = 0; k < t.count; ++k) {
      const float time = times[k];
      if (time < 0.0f) neg = true;
      if (k > 0 && time == times[k - 1]) dup = true;
    }
    if (dup) note(&duplicate, &first_duplicate, joint);
    if (neg) note(&negative, &first_negative, joint);
  };
  const int n = std::min(static_cast<int>(c.joints.size()), s.joint_count());
  for (int j = 0; j < n; ++j) {
    const JointChannels& ch = c.joints[static_cast<size_t>(j)];
    times_of(ch.translation, j);
    times_of(ch.rotation, j);
    times_of(ch.scale, j);
    for (uint32_t k = 0; k < ch.scale.count; ++k) {
      const glm::vec3& v = c.scale_values[ch.scale.value_index(k)];
      if (std::fabs(v.x) < 1e-12f || std::fabs(v.y) < 1e-12f || std::fabs(v.z) < 1e-12f) {
        note(&zero_scale, &first_zero, j);
        break;
      }
    }
  }
  const std::string in = " in clip '" + c.name + "'";
  // The joint named after the count: the only one, or the first of several.
  auto only = [&](int j) { return j >= 0 ? " (" + quoted(s, j) + ")" : std::string(); };
  auto first = [&](int j) { return j >= 0 ? ", first " + quoted(s, j) : std::string(); };
  const std::string collapse =
      ": the joint and everything below it collapse (normals there fall back to the bind normals)";
  add(out, "clip.zero_scale", zero_scale,
      "joint has a scale key with a zero component" + in + only(first_zero) + collapse,
      "joints have a scale key with a zero component" + in + first(first_zero) + collapse);
  add(out, "clip.single_key", single,
      "channel has a single key" + in + only(first_single) + ": it holds that value for the whole clip",
      "channels have a single key" + in + first(first_single) + ": they hold that value for the whole clip");
  const std::string jumps = ": the value jumps there, the later key wins";
  add(out, "clip.duplicate_key_times", duplicate,
      "channel has two keys at the same time" + in + only(first_duplicate) + jumps,
      "channels have two keys at the same time" + in + first(first_duplicate) + jumps);
  const std::string unseen = ": playback starts at 0 s and never shows them";
  add(out, "clip.negative_key_times", negative,
      "channel has keys before the clip's start" + in + only(first_negative) + unseen,
      "channels have keys before the clip's start" + in + first(first_negative) + unseen);
}

void check_rig(const Rig& rig, Diagnostics* out) {
  const std::vector<glm::vec3> at = bind_joint_positions(rig.skeleton);  // once for every check
  const float tol = tolerance_of(at, rig.meshes);
  check_skeleton_at(rig.skeleton, at, tol, out);
  check_meshes_at(rig.skeleton, at, rig.meshes, tol, out);
  for (const Clip& c : rig.clips) check_clip(c, rig.skeleton, out);
}

}  // namespace rig
