#pragma once
// Draws a rig: GPU-skinned meshes coloured by the view mode, a ground grid, and bone gizmos
// (optionally through the mesh). One mesh program per row of the skinning-method table, all
// compiled at init. Owns every GL resource it draws with, sized at load; a frame allocates
// nothing. Needs a current GL 3.3 context.

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/bounds.h"
#include "render/flat_geometry.h"
#include "render/gl_program.h"
#include "render/gpu_buffers.h"
#include "render/gpu_mesh.h"
#include "render/gpu_texture.h"
#include "render/orbit_camera.h"
#include "rig/facing.h"
#include "rig/rig.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"

namespace render {

// Per-frame settings of SceneRenderer::draw.
struct DrawOptions {
  glm::mat4 view{1.0f}, projection{1.0f};
  glm::vec3 light_dir{0.0f, 0.0f, 1.0f};  // towards the light (a headlight: towards the eye)
  glm::vec3 background{0.16f, 0.17f, 0.19f};
  bool show_grid = true;
  bool show_bones = false;
  bool xray = false;       // every bone drawn over the mesh (the selection's chain always is)
  bool wireframe = false;  // triangle edges over the shaded mesh
  bool textured = false;   // each mesh's base-colour texture multiplies its colours (the shaded view)
  int selected_joint = -1;
  const uint8_t* deforming = nullptr;  // per joint of the drawn skeleton: non-zero when it weights a vertex
  bool deforming_only = false;         // bones: leave out the joints that weight no vertex
  // The meshes hold posed positions skinned on the CPU (set_posed): the shader skins nothing.
  bool cpu_skinned = false;
  // Lines drawn over everything, last (the rotation gizmo); null or empty: none.
  const std::vector<FlatVertex>* overlay_lines = nullptr;

  // Sets view, projection and a headlight from `camera` for a viewport of `aspect` (width / height).
  void look_through(const OrbitCamera& camera, float aspect) {
    view = camera.view();
    projection = camera.projection(aspect);
    light_dir = glm::normalize(camera.eye() - camera.target());
  }
};

class SceneRenderer {
 public:
  // Compiles the programs from `shader_dir`: skinned.vert with each skinning method's file, and
  // the flat one. Returns false with "FILE:LINE: message" lines.
  bool init(const std::string& shader_dir, std::string* error);
  // Creates the GPU meshes, textures and buffers for `rig` (its meshes' authored weights are
  // uploaded until set_weights replaces them). Allocates; call per load.
  void load(const rig::Rig& rig);
  // Replaces one mesh's positions and normals by posed ones (CPU skinning; draw with
  // DrawOptions::cpu_skinned). No GPU allocation.
  void set_posed(size_t mesh, const glm::vec3* positions, const glm::vec3* normals);
  // Replaces one mesh's packed weights or colours (one entry per vertex).
  void set_weights(size_t mesh, const rig::PackedWeights& weights);
  void set_colors(size_t mesh, const std::vector<glm::u8vec4>& colors);
  // Draws into the bound framebuffer (viewport set by the caller) with the program of the
  // palette's skinning method. `palette` is built from, and `model` holds one matrix per joint of
  // `skeleton` of, the same pose.
  void draw(const rig::Skeleton& skeleton, const rig::SkinningPalette& palette, const std::vector<glm::mat4>& model,
            const DrawOptions& options);

  // The bind-pose bounds of every mesh (or of the joints when there is no mesh).
  const Bounds& bounds() const { return bounds_; }

 private:
  // A skinning method's mesh program and its uniform locations.
  struct MeshProgram {
    Program program;
    int u_vp = -1, u_skinning = -1, u_skin = -1, u_light = -1, u_flat = -1, u_flat_color = -1;
    int u_textured = -1, u_base_color = -1;
  };
  std::array<MeshProgram, rig::kSkinningMethodCount> mesh_programs_;
  Program flat_program_;
  int u_flat_vp_ = -1;
  std::vector<GpuMesh> meshes_;
  // Per mesh, the side its triangles show (rig/facing.h): closed meshes are drawn with their back
  // faces culled (on llvmpipe 1-2 ms of a CesiumMan frame at 1600x1000), open ones two-sided.
  std::vector<rig::Facing> facings_;
  std::vector<GpuTexture> textures_;  // one per rig texture, GpuMesh::texture() indexes it
  JointTexture joints_;
  FlatBuffer grid_, bones_, overlay_;
  std::vector<FlatVertex> bone_vertices_;  // reused every frame
  Bounds bounds_;
  float joint_size_ = 0.01f;
};

}  // namespace render
