#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include <glad/gl.h>

#include "rig/packed_weights.h"

namespace render {

bool SceneRenderer::init(const std::string& shader_dir, std::string* error) {
  for (const rig::SkinningMethodInfo& row : rig::skinning_methods()) {
    MeshProgram& p = mesh_programs_[static_cast<size_t>(row.id)];
    const std::vector<std::string> vertex_files = {"skinned.vert", row.shader_file};
    if (!p.program.load(shader_dir, vertex_files, "skinned.frag", error)) return false;
    p.u_vp = p.program.uniform("u_view_projection");
    p.u_skinning = p.program.uniform("u_skinning");
    p.u_skin = p.program.uniform("u_skin");
    p.u_light = p.program.uniform("u_light_dir");
    p.u_flat = p.program.uniform("u_flat");
    p.u_flat_color = p.program.uniform("u_flat_color");
    p.u_textured = p.program.uniform("u_textured");
    p.u_base_color = p.program.uniform("u_base_color");
  }
  if (!flat_program_.load(shader_dir, "flat.vert", "flat.frag", error)) return false;
  u_flat_vp_ = flat_program_.uniform("u_view_projection");
  return true;
}

void SceneRenderer::load(const rig::Rig& rig) {
  meshes_.clear();
  meshes_.resize(rig.meshes.size());
  facings_.resize(rig.meshes.size());
  bounds_ = mesh_bounds(rig);
  textures_.clear();
  textures_.resize(rig.textures.size());
  for (size_t t = 0; t < rig.textures.size(); ++t) textures_[t].create(rig.textures[t]);
  rig::PackedWeights packed;
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    meshes_[m].create(rig.meshes[m]);
    facings_[m] = rig::mesh_facing(rig.meshes[m]);
    rig::pack_weights(rig.meshes[m].authored, &packed);
    meshes_[m].set_weights(packed);
  }
  joints_.create(rig.skeleton.joint_count());
  joint_size_ = 0.012f * bounds_.radius();
  // The grid lies on y = 0 around the model's x/z centre, a line every half of the largest power of
  // ten at or below the model's radius.
  const float r = bounds_.radius();
  const float step = std::pow(10.0f, std::floor(std::log10(r)));
  std::vector<FlatVertex> grid;
  build_grid(bounds_.empty() ? glm::vec3(0.0f) : bounds_.center(), 2.0f * r, step * 0.5f, &grid);
  grid_.upload(grid);
  bone_vertices_.reserve(static_cast<size_t>(rig.skeleton.joint_count()) * 48);
}

void SceneRenderer::set_weights(size_t mesh, const rig::PackedWeights& weights) {
  if (mesh < meshes_.size()) meshes_[mesh].set_weights(weights);
}

void SceneRenderer::set_posed(size_t mesh, const glm::vec3* positions, const glm::vec3* normals) {
  if (mesh < meshes_.size()) meshes_[mesh].set_posed(positions, normals);
}

void SceneRenderer::set_colors(size_t mesh, const std::vector<glm::u8vec4>& colors) {
  if (mesh < meshes_.size()) meshes_[mesh].set_colors(colors);
}

void SceneRenderer::draw(const rig::Skeleton& skeleton, const rig::SkinningPalette& palette,
                         const std::vector<glm::mat4>& model, const DrawOptions& o) {
  const glm::mat4 vp = o.projection * o.view;
  glClearColor(o.background.r, o.background.g, o.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);

  if (o.show_grid) {
    glUseProgram(flat_program_.id());
    glUniformMatrix4fv(u_flat_vp_, 1, GL_FALSE, &vp[0][0]);
    grid_.draw(GL_LINES);
  }

  const rig::SkinningMethodInfo& method = rig::skinning_method_info(palette.method());
  const MeshProgram& p = mesh_programs_[static_cast<size_t>(method.id)];
  switch (method.palette) {
    case rig::JointPalette::kSkinningMatrices:
      joints_.upload(palette.matrices(), palette.joint_count());
      break;
    case rig::JointPalette::kDualQuaternions:
      joints_.upload(palette.dual_quaternions(), palette.joint_count());
      break;
  }
  glUseProgram(p.program.id());
  glUniformMatrix4fv(p.u_vp, 1, GL_FALSE, &vp[0][0]);
  joints_.bind(0);
  glUniform1i(p.u_skinning, 0);
  glUniform1i(p.u_skin, palette.joint_count() == 0 || o.cpu_skinned ? 0 : 1);
  glUniform3fv(p.u_light, 1, &o.light_dir[0]);
  glUniform1i(p.u_flat, 0);
  glUniform1i(p.u_base_color, 1);  // texture unit 1; the skinning matrices take unit 0
  // A joint that mirrors (negative scale) turns its triangles' winding over: then no side is culled.
  const bool mirrored = palette.mirrored();
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const GpuMesh& m = meshes_[i];
    const bool textured = o.textured && m.texture() >= 0 && static_cast<size_t>(m.texture()) < textures_.size();
    if (textured) textures_[static_cast<size_t>(m.texture())].bind(1);
    glUniform1i(p.u_textured, textured ? 1 : 0);
    const rig::Facing facing = mirrored ? rig::Facing::kTwoSided : facings_[i];
    if (facing == rig::Facing::kTwoSided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(facing == rig::Facing::kCounterClockwise ? GL_CCW : GL_CW);
    }
    m.draw();
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glUniform1i(p.u_textured, 0);
  glActiveTexture(GL_TEXTURE0);
  if (o.wireframe) {
    glUniform1i(p.u_flat, 1);
    glUniform4f(p.u_flat_color, 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    for (const GpuMesh& m : meshes_) m.draw();
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  if (o.show_bones && skeleton.joint_count() > 0 && model.size() >= static_cast<size_t>(skeleton.joint_count())) {
    BoneStyle style;
    style.selected = o.selected_joint;
    style.joint_size = joint_size_;
    style.deforming = o.deforming;
    style.deforming_only = o.deforming_only;
    size_t in_front = 0;
    build_bones(skeleton, model.data(), style, &bone_vertices_, &in_front);
    bones_.upload(bone_vertices_);
    glUseProgram(flat_program_.id());
    glUniformMatrix4fv(u_flat_vp_, 1, GL_FALSE, &vp[0][0]);
    if (o.xray) glDisable(GL_DEPTH_TEST);
    bones_.draw(GL_TRIANGLES, 0, in_front);
    // The selection's chain over everything (Blender's "In Front"), in the order built: the
    // selected bone's dark outline first, then the bone itself over it.
    glDisable(GL_DEPTH_TEST);
    bones_.draw(GL_TRIANGLES, in_front, bone_vertices_.size() - in_front);
    glEnable(GL_DEPTH_TEST);
  }
  if (o.overlay_lines && !o.overlay_lines->empty()) {
    overlay_.upload(*o.overlay_lines);
    glUseProgram(flat_program_.id());
    glUniformMatrix4fv(u_flat_vp_, 1, GL_FALSE, &vp[0][0]);
    glDisable(GL_DEPTH_TEST);
    overlay_.draw(GL_LINES);
    glEnable(GL_DEPTH_TEST);
  }
  glUseProgram(0);
}

}  // namespace render
