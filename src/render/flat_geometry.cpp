#include "render/flat_geometry.h"

#include <algorithm>
#include <cmath>

namespace render {

void build_grid(const glm::vec3& center, float half_extent, float step, std::vector<FlatVertex>* lines) {
  lines->clear();
  if (!(step > 0.0f) || !(half_extent > 0.0f)) return;
  // Compared as a float first: a huge model over a tiny step gives a ratio no int holds.
  const float ratio = half_extent / step;
  const int n = ratio < 200.0f ? static_cast<int>(ratio) : 200;
  const float cx = std::round(center.x / step) * step, cz = std::round(center.z / step) * step;
  const float e = static_cast<float>(n) * step;
  for (int i = -n; i <= n; ++i) {
    const float o = static_cast<float>(i) * step;
    const bool axis_x = std::fabs(cz + o) < 0.5f * step, axis_z = std::fabs(cx + o) < 0.5f * step;
    const glm::u8vec4 cx_col = axis_x ? glm::u8vec4(150, 70, 70, 255) : glm::u8vec4(80, 80, 88, 255);
    const glm::u8vec4 cz_col = axis_z ? glm::u8vec4(70, 70, 150, 255) : glm::u8vec4(80, 80, 88, 255);
    lines->push_back({{cx - e, 0.0f, cz + o}, cx_col});
    lines->push_back({{cx + e, 0.0f, cz + o}, cx_col});
    lines->push_back({{cx + o, 0.0f, cz - e}, cz_col});
    lines->push_back({{cx + o, 0.0f, cz + e}, cz_col});
  }
}

JointRole joint_role(const rig::Skeleton& s, int joint, int selected) {
  const int n = s.joint_count();
  if (selected < 0 || selected >= n || joint < 0 || joint >= n) return JointRole::kOther;
  if (joint == selected) return JointRole::kSelected;
  if (s.parents[joint] == selected) return JointRole::kChild;
  // Parents precede children, so an ancestor has a smaller index: walk up from the selection.
  for (int a = s.parents[selected]; a >= 0 && a >= joint; a = s.parents[a])
    if (a == joint) return JointRole::kAncestor;
  return JointRole::kOther;
}

glm::u8vec4 role_color(JointRole role) {
  switch (role) {
    case JointRole::kSelected:
      return {250, 250, 250, 255};
    case JointRole::kAncestor:
    case JointRole::kChild:
      return {196, 184, 160, 255};
    case JointRole::kOther:
      break;
  }
  return {150, 156, 170, 255};
}

glm::u8vec4 non_deforming_color() {
  return {78, 80, 88, 255};
}

glm::u8vec4 outline_color() {
  return {16, 16, 20, 255};
}

namespace {

glm::u8vec4 shade(glm::u8vec4 c, const glm::vec3& normal) {
  static const glm::vec3 kLight = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));
  const float len = glm::length(normal);
  const float k = 0.55f + 0.45f * (len > 0.0f ? std::fabs(glm::dot(normal / len, kLight)) : 1.0f);
  return glm::u8vec4(static_cast<uint8_t>(c.r * k), static_cast<uint8_t>(c.g * k), static_cast<uint8_t>(c.b * k), c.a);
}

void triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, glm::u8vec4 color,
              std::vector<FlatVertex>* out) {
  const glm::u8vec4 s = shade(color, glm::cross(b - a, c - a));
  out->push_back({a, s});
  out->push_back({b, s});
  out->push_back({c, s});
}

// Octahedron between `head` and `tail` whose waist (at `waist` of the length) has half-width w.
void octahedron(const glm::vec3& head, const glm::vec3& tail, float waist, float w, glm::u8vec4 color,
                std::vector<FlatVertex>* out) {
  const glm::vec3 axis = tail - head;
  const glm::vec3 d = glm::normalize(axis);
  const glm::vec3 helper = std::fabs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(d, helper)) * w, v = glm::normalize(glm::cross(d, u)) * w;
  const glm::vec3 mid = head + axis * waist;
  const glm::vec3 ring[4] = {mid + u, mid + v, mid - u, mid - v};
  for (int k = 0; k < 4; ++k) {
    triangle(head, ring[(k + 1) % 4], ring[k], color, out);
    triangle(tail, ring[k], ring[(k + 1) % 4], color, out);
  }
}

}  // namespace

namespace {

// One joint's bone to child `j` (if `j` >= 0) or its marker, in the style of its role.
void emit(const glm::mat4* model, const BoneStyle& style, int head_joint, int j, JointRole role,
          std::vector<FlatVertex>* out) {
  const bool deforms = !style.deforming || style.deforming[head_joint] != 0 || role == JointRole::kSelected;
  const glm::u8vec4 color = deforms || role != JointRole::kOther ? role_color(role) : non_deforming_color();
  if (j >= 0) {
    const glm::vec3 head(model[head_joint][3]), tail(model[j][3]);
    const float length = glm::length(tail - head);
    if (!(length > 1e-6f * style.joint_size) || !std::isfinite(length)) return;
    const float w = std::min((deforms ? 0.1f : 0.035f) * length, 4.0f * style.joint_size);
    if (role == JointRole::kSelected) {
      const glm::vec3 d = (tail - head) / length * (0.04f * length);
      octahedron(head - d, tail + d, 0.1f, w * 1.45f + 0.3f * style.joint_size, outline_color(), out);
    }
    octahedron(head, tail, 0.1f, w, color, out);
    return;
  }
  const glm::vec3 c(model[head_joint][3]);
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return;
  const float size = deforms ? style.joint_size : 0.5f * style.joint_size;
  const glm::vec3 up(0.0f, size, 0.0f);
  if (role == JointRole::kSelected) octahedron(c - 1.5f * up, c + 1.5f * up, 0.5f, 1.5f * size, outline_color(), out);
  octahedron(c - up, c + up, 0.5f, size, color, out);
}

}  // namespace

void build_bones(const rig::Skeleton& s, const glm::mat4* model, const BoneStyle& style, std::vector<FlatVertex>* out,
                 size_t* in_front_first) {
  out->clear();
  const int n = s.joint_count();
  auto shown = [&](int j) { return !style.deforming_only || !style.deforming || style.deforming[j] != 0; };
  // Two passes: the rest (depth-tested), then the selection's chain (drawn in front).
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) *in_front_first = out->size();
    for (int j = 0; j < n; ++j) {
      const int p = s.parents[j];
      if (p < 0) continue;
      const JointRole role = joint_role(s, p, style.selected);
      if ((role != JointRole::kOther) != (pass == 1) || (!shown(p) && role == JointRole::kOther)) continue;
      emit(model, style, p, j, role, out);
    }
    for (int j = 0; j < n; ++j) {
      const JointRole role = joint_role(s, j, style.selected);
      if ((role != JointRole::kOther) != (pass == 1) || (!shown(j) && role == JointRole::kOther)) continue;
      emit(model, style, j, -1, role, out);
    }
  }
}

}  // namespace render
