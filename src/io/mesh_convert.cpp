// Meshes: model-space bind geometry, triangles, material colour and texture, and every authored
// weight.

#include <cmath>

#include <assimp/material.h>
#include <assimp/scene.h>

#include "io/assimp_util.h"
#include "io/convert_context.h"
#include "rig/plural.h"
#include "rig/weight_stats.h"

namespace io::detail {

namespace {

glm::vec4 material_color(const aiScene& scene, unsigned index, bool* found) {
  *found = false;
  if (index >= scene.mNumMaterials || !scene.mMaterials[index]) return glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  const aiMaterial* mat = scene.mMaterials[index];
  aiColor4D c;
  if (aiGetMaterialColor(mat, AI_MATKEY_BASE_COLOR, &c) == aiReturn_SUCCESS ||
      aiGetMaterialColor(mat, AI_MATKEY_COLOR_DIFFUSE, &c) == aiReturn_SUCCESS) {
    if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) {
      *found = true;
      return glm::vec4(c.r, c.g, c.b, std::isfinite(c.a) ? c.a : 1.0f);
    }
  }
  return glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
}

// Every bone weight of `src` in compressed rows, built in two passes over Assimp's bones (count
// per vertex, then fill) so that no list of triples is held next to the scene: for a million
// vertices that list alone was 48 MB of the load's peak. Weights naming a vertex past the mesh
// are dropped and counted in `*dropped`; bone_weights[j] counts the positive weights of joint j.
rig::VertexWeights authored_weights(const aiMesh& src, const std::vector<int>& bone_joint,
                                    std::vector<size_t>* bone_weights, size_t* dropped) {
  const unsigned nv = src.mVertices ? src.mNumVertices : 0;
  rig::VertexWeights w;
  w.offsets.assign(static_cast<size_t>(nv) + 1, 0);
  for (unsigned b = 0; b < src.mNumBones; ++b) {
    const aiBone* bone = src.mBones[b];
    if (!bone || bone_joint[b] < 0 || !bone->mWeights) continue;
    for (unsigned k = 0; k < bone->mNumWeights; ++k) {
      const unsigned v = bone->mWeights[k].mVertexId;
      if (v < nv) {
        ++w.offsets[v + 1];
      } else {
        ++*dropped;
      }
    }
  }
  for (unsigned v = 0; v < nv; ++v) w.offsets[v + 1] += w.offsets[v];
  w.influences.resize(w.offsets[nv]);
  std::vector<uint32_t> cursor(w.offsets.begin(), w.offsets.end() - 1);
  for (unsigned b = 0; b < src.mNumBones; ++b) {
    const aiBone* bone = src.mBones[b];
    if (!bone || bone_joint[b] < 0 || !bone->mWeights) continue;
    const uint32_t joint = static_cast<uint32_t>(bone_joint[b]);
    for (unsigned k = 0; k < bone->mNumWeights; ++k) {
      const aiVertexWeight& vw = bone->mWeights[k];
      if (vw.mVertexId >= nv) continue;
      w.influences[cursor[vw.mVertexId]++] = {joint, vw.mWeight};
      if (vw.mWeight > 0.0f) ++(*bone_weights)[joint];
    }
  }
  rig::sort_influences(&w);
  return w;
}

}  // namespace

void convert_meshes(ConvertContext* ctx) {
  const aiScene& scene = *ctx->scene;
  rig::Rig& r = ctx->rig;
  const int joints = r.skeleton.joint_count();
  size_t skipped_faces = 0, bad_indices = 0, bad_weight_vertices = 0, null_bones = 0, rigid_meshes = 0;
  size_t no_uv_meshes = 0;
  std::string rigid_names, no_uv_names;
  std::vector<size_t> bone_weight_count(static_cast<size_t>(joints), 0);
  std::vector<uint8_t> bone_listed(static_cast<size_t>(joints), 0);

  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* src = scene.mMeshes[m];
    rig::Mesh mesh;
    if (!src) {
      mesh.name = "mesh " + std::to_string(m);
      r.meshes.push_back(std::move(mesh));
      ctx->warn("mesh.null", "mesh " + std::to_string(m) + " is missing from the file");
      continue;
    }
    mesh.name = src->mName.length > 0 ? to_string(src->mName) : "mesh " + std::to_string(m);
    const int node = ctx->mesh_node[m];
    mesh.node_to_model = node >= 0 ? ctx->nodes[node].global : glm::mat4(1.0f);
    if (node < 0) ctx->warn("mesh.no_node", "mesh '" + mesh.name + "' is held by no node: shown at the origin");
    mesh.color = material_color(scene, src->mMaterialIndex, &mesh.has_color);
    const unsigned nv = src->mVertices ? src->mNumVertices : 0;
    unsigned uv_channel = 0;
    const int texture = base_color_texture(ctx, src->mMaterialIndex, &uv_channel);
    if (texture >= 0 && nv > 0) {
      const aiVector3D* uv = uv_channel < AI_MAX_NUMBER_OF_TEXTURECOORDS ? src->mTextureCoords[uv_channel] : nullptr;
      if (uv) {
        mesh.texture = texture;
        mesh.uvs.resize(nv);
        for (unsigned v = 0; v < nv; ++v)
          mesh.uvs[v] =
              std::isfinite(uv[v].x) && std::isfinite(uv[v].y) ? glm::vec2(uv[v].x, uv[v].y) : glm::vec2(0.0f);
      } else if (no_uv_meshes++ < 3) {
        no_uv_names += (no_uv_meshes > 1 ? ", '" : "'") + mesh.name + "'";
      }
    }

    const glm::mat4& M = mesh.node_to_model;
    const glm::mat3 basis(M);
    const glm::mat3 normal_matrix(glm::cross(basis[1], basis[2]), glm::cross(basis[2], basis[0]),
                                  glm::cross(basis[0], basis[1]));
    const float det = glm::dot(basis[0], normal_matrix[0]);
    mesh.positions.resize(nv);
    for (unsigned v = 0; v < nv; ++v) mesh.positions[v] = glm::vec3(M * glm::vec4(to_glm(src->mVertices[v]), 1.0f));

    for (unsigned f = 0; f < (src->mFaces ? src->mNumFaces : 0); ++f) {
      const aiFace& face = src->mFaces[f];
      if (face.mNumIndices < 3 || !face.mIndices) {
        ++skipped_faces;
        continue;
      }
      bool in_range = true;
      for (unsigned k = 0; k < face.mNumIndices; ++k) in_range = in_range && face.mIndices[k] < nv;
      if (!in_range) {
        ++bad_indices;
        continue;
      }
      // Polygons become triangle fans: the file is read without Assimp's triangulation so that
      // its vertices and weights stay exactly as written.
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
        mesh.indices.push_back(face.mIndices[0]);
        mesh.indices.push_back(face.mIndices[k]);
        mesh.indices.push_back(face.mIndices[k + 1]);
      }
    }

    if (src->mNormals) {
      mesh.normals.resize(nv);
      for (unsigned v = 0; v < nv; ++v) {
        glm::vec3 n = normal_matrix * to_glm(src->mNormals[v]);
        if (det < 0.0f) n = -n;
        const float len = glm::length(n);
        mesh.normals[v] = (std::isfinite(len) && len > 0.0f) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
      }
    } else {
      mesh.normals = rig::compute_normals(mesh.positions, mesh.indices);
    }

    if (src->mNumBones > 0 && src->mBones) {
      std::vector<int> bone_joint(src->mNumBones, -1);
      for (unsigned b = 0; b < src->mNumBones; ++b) {
        const aiBone* bone = src->mBones[b];
        if (!bone) {
          ++null_bones;
          continue;
        }
        bone_joint[b] = ctx->joint_by_name.at(to_string(bone->mName));
        bone_listed[bone_joint[b]] = 1;
      }
      mesh.authored = authored_weights(*src, bone_joint, &bone_weight_count, &bad_weight_vertices);
    } else if (node >= 0 && ctx->nodes[node].joint >= 0 && nv > 0) {
      // A mesh without bones moves rigidly with its node: bind every vertex to that joint.
      const uint32_t j = static_cast<uint32_t>(ctx->nodes[node].joint);
      mesh.authored.offsets.resize(nv + 1);
      mesh.authored.influences.resize(nv);
      for (unsigned v = 0; v <= nv; ++v) mesh.authored.offsets[v] = v;
      for (unsigned v = 0; v < nv; ++v) mesh.authored.influences[v] = {j, 1.0f};
      if (rigid_meshes++ < 3) rigid_names += (rigid_meshes > 1 ? ", '" : "'") + mesh.name + "'";
    } else {
      mesh.authored.offsets.assign(nv + 1, 0);
    }
    r.meshes.push_back(std::move(mesh));
  }

  if (rigid_meshes > 0)
    ctx->warn("mesh.rigid", rig::counted(rigid_meshes, "mesh has", "meshes have") + " no bones (" + rigid_names +
                                (rigid_meshes > 3 ? ", ..." : "") + "): " + (rigid_meshes == 1 ? "it" : "each") +
                                " is bound rigidly to the node that holds it");
  if (no_uv_meshes > 0)
    ctx->warn("texture.no_uvs", rig::counted(no_uv_meshes, "mesh has", "meshes have") +
                                    " a base-colour texture but not the texture coordinates it is mapped with (" +
                                    no_uv_names + (no_uv_meshes > 3 ? ", ..." : "") +
                                    "): " + (no_uv_meshes == 1 ? "it is" : "they are") + " drawn untextured");
  if (skipped_faces > 0)
    ctx->warn("mesh.non_triangle",
              rig::counted(skipped_faces, "point or line primitive is", "point or line primitives are") + " not drawn");
  if (bad_indices > 0)
    ctx->warn("mesh.bad_index", rig::counted(bad_indices, "face indexes past its mesh's vertices and was dropped",
                                             "faces index past their mesh's vertices and were dropped"));
  if (bad_weight_vertices > 0)
    ctx->warn("weights.bad_vertex",
              rig::counted(bad_weight_vertices, "bone weight names a vertex past its mesh's vertices and was dropped",
                           "bone weights name a vertex past their mesh's vertices and were dropped"));
  if (null_bones > 0)
    ctx->warn("bones.null", rig::counted(null_bones, "bone is", "bones are") + " missing from the file");

  int empty_bones = 0;
  std::string names;
  for (int j = 0; j < joints; ++j) {
    if (bone_listed[j] && bone_weight_count[j] == 0) {
      if (empty_bones < 5) names += (empty_bones ? ", '" : "'") + r.skeleton.names[j] + "'";
      ++empty_bones;
    }
  }
  if (empty_bones > 0)
    ctx->warn("bones.no_weight", rig::counted(empty_bones, "bone carries", "bones carry") + " no weight (" + names +
                                     (empty_bones > 5 ? ", ..." : "") + ")");

  rig::WeightStats stats;
  for (const rig::Mesh& mesh : r.meshes) accumulate(mesh.authored, joints, &stats);
  report(stats, "authored", &r.warnings);
}

}  // namespace io::detail
