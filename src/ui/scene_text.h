#pragma once
// The Scene panel's lines of counts, in words that agree with their numbers ("1 mesh, 736
// vertices, 1440 triangles"; "5 joints (5 bones), 1 clip"), formatted without ImGui so that the
// tests read them. Each writes into the caller's buffer of `size` bytes (cut to fit, always
// terminated when size > 0) and allocates nothing: the panel formats them every frame.

#include <cstddef>

#include "rig/rig.h"

namespace ui {

// "M meshes, V vertices, T triangles" over the whole rig.
void format_mesh_counts(const rig::Rig& rig, char* out, size_t size);

// "J joints (B bones), C clips": B counts the joints the file binds vertices to.
void format_joint_counts(const rig::Rig& rig, char* out, size_t size);

// "NAME: V vertices, T triangles" for one mesh.
void format_mesh_line(const rig::Mesh& mesh, char* out, size_t size);

// "NAME: 2.000 s, 60 ticks at 30/s (file: 30), 4 channels" for one clip; "(unnamed)" for a clip
// without a name.
void format_clip_line(const rig::Clip& clip, char* out, size_t size);

}  // namespace ui
