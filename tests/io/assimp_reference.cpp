#include "io/assimp_reference.h"
#include "io/import_settings.h"

#include <algorithm>
#include <cmath>

#include <assimp/config.h>

namespace reference {

const aiScene* import(Assimp::Importer* importer, const std::string& path, bool preserve_fbx_pivots) {
  io::detail::apply_import_settings(importer, preserve_fbx_pivots);  // as io::load_rig
  return importer->ReadFile(path, 0);
}

namespace {

template <class Key>
unsigned key_before(const Key* keys, unsigned n, double ticks) {
  unsigned i = 0;
  while (i + 1 < n && keys[i + 1].mTime <= ticks) ++i;
  return i;
}

aiVector3D lerp_keys(const aiVectorKey* keys, unsigned n, double ticks) {
  if (ticks <= keys[0].mTime || n == 1) return keys[0].mValue;
  if (ticks >= keys[n - 1].mTime) return keys[n - 1].mValue;
  const unsigned i = key_before(keys, n, ticks);
  const double f = (ticks - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
  return keys[i].mValue + (keys[i + 1].mValue - keys[i].mValue) * static_cast<float>(f);
}

aiQuaternion slerp_keys(const aiQuatKey* keys, unsigned n, double ticks) {
  aiQuaternion q;
  if (ticks <= keys[0].mTime || n == 1) {
    q = keys[0].mValue;
  } else if (ticks >= keys[n - 1].mTime) {
    q = keys[n - 1].mValue;
  } else {
    const unsigned i = key_before(keys, n, ticks);
    const double f = (ticks - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
    aiQuaternion::Interpolate(q, keys[i].mValue, keys[i + 1].mValue, static_cast<float>(f));
  }
  return q.Normalize();
}

void walk(const aiNode* node, const aiMatrix4x4& parent, const aiAnimation* anim, double ticks,
          std::map<std::string, aiMatrix4x4>* out) {
  aiMatrix4x4 local = node->mTransformation;
  if (anim) {
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      if (ch->mNodeName != node->mName) continue;
      aiVector3D scale, position;
      aiQuaternion rotation;
      node->mTransformation.Decompose(scale, rotation, position);
      if (ch->mNumPositionKeys > 0) position = lerp_keys(ch->mPositionKeys, ch->mNumPositionKeys, ticks);
      if (ch->mNumRotationKeys > 0) rotation = slerp_keys(ch->mRotationKeys, ch->mNumRotationKeys, ticks);
      if (ch->mNumScalingKeys > 0) scale = lerp_keys(ch->mScalingKeys, ch->mNumScalingKeys, ticks);
      local = aiMatrix4x4(scale, rotation, position);
      break;
    }
  }
  const aiMatrix4x4 global = parent * local;
  out->emplace(std::string(node->mName.C_Str()), global);  // keeps the first of a name
  for (unsigned i = 0; i < node->mNumChildren; ++i) walk(node->mChildren[i], global, anim, ticks, out);
}

bool find_mesh_node(const aiNode* node, const aiMatrix4x4& parent, unsigned mesh, aiMatrix4x4* out) {
  const aiMatrix4x4 global = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    if (node->mMeshes[k] == mesh) {
      *out = global;
      return true;
    }
  }
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (find_mesh_node(node->mChildren[i], global, mesh, out)) return true;
  return false;
}

}  // namespace

std::map<std::string, aiMatrix4x4> globals_at(const aiScene& scene, const aiAnimation* anim, double time_s) {
  std::map<std::string, aiMatrix4x4> out;
  double tps = anim ? anim->mTicksPerSecond : 25.0;
  if (!(tps > 0.0)) tps = 25.0;
  walk(scene.mRootNode, aiMatrix4x4(), anim, time_s * tps, &out);
  return out;
}

aiMatrix4x4 mesh_node_global(const aiScene& scene, unsigned mesh) {
  aiMatrix4x4 m;
  find_mesh_node(scene.mRootNode, aiMatrix4x4(), mesh, &m);
  return m;
}

float model_size(const aiScene& scene) {
  aiVector3D lo(1e30f), hi(-1e30f);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMatrix4x4 g = mesh_node_global(scene, m);
    const aiMesh* mesh = scene.mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = g * mesh->mVertices[v];
      lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y), lo.z = std::min(lo.z, p.z);
      hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y), hi.z = std::max(hi.z, p.z);
    }
  }
  return hi.x >= lo.x ? (hi - lo).Length() : 1.0f;
}

std::string open_pair(const std::string& path, ModelPair* pair) {
  pair->scene = import(&pair->importer, path);
  if (!pair->scene) return std::string("Assimp refuses it: ") + pair->importer.GetErrorString();
  pair->loaded = io::load_rig(path);
  if (!pair->loaded.ok()) return "rigscope refuses it: " + pair->loaded.error;
  pair->size = model_size(*pair->scene);
  return {};
}

}  // namespace reference
