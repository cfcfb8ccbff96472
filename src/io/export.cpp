#include "io/export.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <memory>
#include <vector>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

namespace io {

namespace {

aiMatrix4x4 to_ai(const glm::mat4& m) {
  return aiMatrix4x4(m[0][0], m[1][0], m[2][0], m[3][0], m[0][1], m[1][1], m[2][1], m[3][1], m[0][2], m[1][2],
                     m[2][2], m[3][2], m[0][3], m[1][3], m[2][3], m[3][3]);
}

// Builds the aiScene; Assimp's destructors free everything allocated here with new[].
std::unique_ptr<aiScene> build_scene(const rig::Rig& r) {
  auto scene = std::make_unique<aiScene>();
  const rig::Skeleton& s = r.skeleton;
  const int joints = s.joint_count();
  aiNode* root = new aiNode("rigscope_root");
  scene->mRootNode = root;
  std::vector<aiNode*> nodes(static_cast<size_t>(joints));
  std::vector<std::vector<aiNode*>> children(static_cast<size_t>(joints) + 1);  // last: the root's
  for (int j = 0; j < joints; ++j) {
    nodes[j] = new aiNode(s.names[j]);
    nodes[j]->mTransformation = to_ai(s.rest_local[j]);
    children[s.parents[j] < 0 ? static_cast<size_t>(joints) : static_cast<size_t>(s.parents[j])].push_back(nodes[j]);
  }
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    aiNode* holder = new aiNode("mesh_" + std::to_string(m));
    holder->mNumMeshes = 1;
    holder->mMeshes = new unsigned[1]{static_cast<unsigned>(m)};
    children[static_cast<size_t>(joints)].push_back(holder);
  }
  for (int j = 0; j <= joints; ++j) {
    aiNode* parent = j == joints ? root : nodes[static_cast<size_t>(j)];
    if (!children[j].empty()) parent->addChildren(static_cast<unsigned>(children[j].size()), children[j].data());
  }

  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene->mNumMeshes = static_cast<unsigned>(r.meshes.size());
  scene->mMeshes = new aiMesh*[r.meshes.size()];
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& src = r.meshes[m];
    aiMesh* mesh = new aiMesh();
    scene->mMeshes[m] = mesh;
    mesh->mName = src.name;
    mesh->mMaterialIndex = 0;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    const unsigned n = static_cast<unsigned>(src.vertex_count());
    mesh->mNumVertices = n;
    mesh->mVertices = new aiVector3D[n];
    mesh->mNormals = new aiVector3D[n];
    for (unsigned v = 0; v < n; ++v) {
      mesh->mVertices[v] = aiVector3D(src.positions[v].x, src.positions[v].y, src.positions[v].z);
      mesh->mNormals[v] = aiVector3D(src.normals[v].x, src.normals[v].y, src.normals[v].z);
    }
    mesh->mNumFaces = static_cast<unsigned>(src.triangle_count());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      mesh->mFaces[f].mNumIndices = 3;
      mesh->mFaces[f].mIndices = new unsigned[3]{src.indices[3 * f], src.indices[3 * f + 1], src.indices[3 * f + 2]};
    }
    // One bone per joint that weighs any vertex of this mesh.
    std::vector<std::vector<aiVertexWeight>> per_joint(static_cast<size_t>(joints));
    for (unsigned v = 0; v < n; ++v)
      for (const rig::Influence* i = src.authored.begin(v); i != src.authored.end(v); ++i)
        if (static_cast<int>(i->joint) < joints) per_joint[i->joint].emplace_back(v, i->weight);
    std::vector<aiBone*> bones;
    for (int j = 0; j < joints; ++j) {
      if (per_joint[j].empty()) continue;
      aiBone* bone = new aiBone();
      bone->mName = s.names[j];
      bone->mOffsetMatrix = to_ai(s.inverse_bind[j]);
      bone->mNumWeights = static_cast<unsigned>(per_joint[j].size());
      bone->mWeights = new aiVertexWeight[bone->mNumWeights];
      std::copy(per_joint[j].begin(), per_joint[j].end(), bone->mWeights);
      bones.push_back(bone);
    }
    mesh->mNumBones = static_cast<unsigned>(bones.size());
    mesh->mBones = bones.empty() ? nullptr : new aiBone*[bones.size()];
    std::copy(bones.begin(), bones.end(), mesh->mBones);
  }

  scene->mNumAnimations = static_cast<unsigned>(r.clips.size());
  scene->mAnimations = r.clips.empty() ? nullptr : new aiAnimation*[r.clips.size()];
  for (size_t c = 0; c < r.clips.size(); ++c) {
    const rig::Clip& clip = r.clips[c];
    aiAnimation* anim = new aiAnimation();
    scene->mAnimations[c] = anim;
    anim->mName = clip.name;
    anim->mTicksPerSecond = clip.ticks_per_second;
    anim->mDuration = clip.duration_ticks;
    std::vector<aiNodeAnim*> channels;
    const double tps = clip.ticks_per_second;
    for (int j = 0; j < joints; ++j) {
      const rig::JointChannels& jc = clip.joints[static_cast<size_t>(j)];
      if (!jc.animated()) continue;
      aiNodeAnim* ch = new aiNodeAnim();
      ch->mNodeName = s.names[j];
      const rig::Transform& rest = s.rest_trs[j];
      // Every channel gets at least one key: exporters expect all three.
      const unsigned nt = std::max(jc.translation.count, 1u), nr = std::max(jc.rotation.count, 1u),
                     ns = std::max(jc.scale.count, 1u);
      ch->mNumPositionKeys = nt;
      ch->mPositionKeys = new aiVectorKey[nt];
      for (unsigned k = 0; k < nt; ++k) {
        const bool keyed = jc.translation.count > 0;
        const glm::vec3 p = keyed ? clip.translation_values[jc.translation.first + k] : rest.translation;
        ch->mPositionKeys[k] = aiVectorKey(keyed ? clip.translation_times_s[jc.translation.first + k] * tps : 0.0,
                                           aiVector3D(p.x, p.y, p.z));
      }
      ch->mNumRotationKeys = nr;
      ch->mRotationKeys = new aiQuatKey[nr];
      for (unsigned k = 0; k < nr; ++k) {
        const bool keyed = jc.rotation.count > 0;
        const glm::quat q = keyed ? clip.rotation_values[jc.rotation.first + k] : rest.rotation;
        ch->mRotationKeys[k] = aiQuatKey(keyed ? clip.rotation_times_s[jc.rotation.first + k] * tps : 0.0,
                                         aiQuaternion(q.w, q.x, q.y, q.z));
      }
      ch->mNumScalingKeys = ns;
      ch->mScalingKeys = new aiVectorKey[ns];
      for (unsigned k = 0; k < ns; ++k) {
        const bool keyed = jc.scale.count > 0;
        const glm::vec3 v = keyed ? clip.scale_values[jc.scale.first + k] : rest.scale;
        ch->mScalingKeys[k] = aiVectorKey(keyed ? clip.scale_times_s[jc.scale.first + k] * tps : 0.0,
                                          aiVector3D(v.x, v.y, v.z));
      }
      channels.push_back(ch);
    }
    anim->mNumChannels = static_cast<unsigned>(channels.size());
    anim->mChannels = channels.empty() ? nullptr : new aiNodeAnim*[channels.size()];
    std::copy(channels.begin(), channels.end(), anim->mChannels);
  }
  return scene;
}

}  // namespace

std::string export_format_for(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::pair<const char*, const char*> table[] = {
      {".glb", "glb2"}, {".gltf", "gltf2"}, {".dae", "collada"}, {".fbx", "fbx"}, {".assbin", "assbin"}};
  for (const auto& [ext, id] : table) {
    const std::string e = ext;
    if (lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) return id;
  }
  return {};
}

std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id) {
  try {
    const std::unique_ptr<aiScene> scene = build_scene(rig);
    Assimp::Exporter exporter;
    if (exporter.Export(scene.get(), format_id, path) != AI_SUCCESS) {
      const std::string reason = exporter.GetErrorString();
      return reason.empty() ? "Assimp could not export as '" + format_id + "'" : reason;
    }
    return {};
  } catch (const std::exception& e) {
    return std::string("export failed: ") + e.what();
  }
}

}  // namespace io
