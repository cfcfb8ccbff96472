#include "ui/scene_text.h"

#include <cstdio>

#include "rig/plural.h"

namespace ui {

void format_mesh_counts(const rig::Rig& r, char* out, size_t size) {
  std::snprintf(out, size, "%zu %s, %zu %s, %zu %s", r.meshes.size(), rig::plural(r.meshes.size(), "mesh", "meshes"),
                r.vertex_count(), rig::plural(r.vertex_count(), "vertex", "vertices"), r.triangle_count(),
                rig::plural(r.triangle_count(), "triangle", "triangles"));
}

void format_joint_counts(const rig::Rig& r, char* out, size_t size) {
  size_t bones = 0;
  for (int j = 0; j < r.skeleton.joint_count(); ++j) bones += r.skeleton.is_bone(j) ? 1 : 0;
  const size_t joints = static_cast<size_t>(r.skeleton.joint_count());
  std::snprintf(out, size, "%zu %s (%zu %s), %zu %s", joints, rig::plural(joints, "joint", "joints"), bones,
                rig::plural(bones, "bone", "bones"), r.clips.size(), rig::plural(r.clips.size(), "clip", "clips"));
}

void format_mesh_line(const rig::Mesh& m, char* out, size_t size) {
  std::snprintf(out, size, "%s: %zu %s, %zu %s", m.name.c_str(), m.vertex_count(),
                rig::plural(m.vertex_count(), "vertex", "vertices"), m.triangle_count(),
                rig::plural(m.triangle_count(), "triangle", "triangles"));
}

void format_clip_line(const rig::Clip& c, char* out, size_t size) {
  const size_t channels = static_cast<size_t>(c.channel_count());
  std::snprintf(out, size, "%s: %.3f s, %.6g ticks at %.6g/s (file: %.6g), %zu %s",
                c.name.empty() ? "(unnamed)" : c.name.c_str(), c.duration_s, c.duration_ticks, c.ticks_per_second,
                c.ticks_per_second_raw, channels, rig::plural(channels, "channel", "channels"));
}

}  // namespace ui
