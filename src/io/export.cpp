#include "io/export.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "io/memory_output_io.h"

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
      // Every channel gets at least one key (the rest value at 0): exporters expect all three.
      auto keys = [tps](const rig::Track& track, const std::vector<float>& times, const auto& values,
                        const auto& fallback, auto make_key, unsigned* count, auto** out) {
        *count = std::max(track.count, 1u);
        using Key = std::remove_pointer_t<std::remove_reference_t<decltype(*out)>>;
        *out = new Key[*count];
        for (unsigned k = 0; k < *count; ++k) {
          const bool keyed = track.count > 0;
          (*out)[k] = make_key(keyed ? times[track.first + k] * tps : 0.0, keyed ? values[track.first + k] : fallback);
        }
      };
      auto vector_key = [](double t, const glm::vec3& v) { return aiVectorKey(t, aiVector3D(v.x, v.y, v.z)); };
      auto quat_key = [](double t, const glm::quat& q) { return aiQuatKey(t, aiQuaternion(q.w, q.x, q.y, q.z)); };
      keys(jc.translation, clip.translation_times_s, clip.translation_values, rest.translation, vector_key,
           &ch->mNumPositionKeys, &ch->mPositionKeys);
      keys(jc.rotation, clip.rotation_times_s, clip.rotation_values, rest.rotation, quat_key, &ch->mNumRotationKeys,
           &ch->mRotationKeys);
      keys(jc.scale, clip.scale_times_s, clip.scale_values, rest.scale, vector_key, &ch->mNumScalingKeys,
           &ch->mScalingKeys);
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

std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id,
                       std::vector<ExportedFile>* files) {
  files->clear();
  try {
    const std::unique_ptr<aiScene> scene = build_scene(rig);
    Assimp::Exporter exporter;
    auto* memory = new detail::MemoryOutputIOSystem();  // the exporter owns and deletes it
    exporter.SetIOHandler(memory);
    if (exporter.Export(scene.get(), format_id, path) != AI_SUCCESS) {
      const std::string reason = exporter.GetErrorString();
      return reason.empty() ? "Assimp could not export as '" + format_id + "'" : reason;
    }
    const auto& written = memory->files();
    const auto main = std::find_if(written.begin(), written.end(), [&](const auto& f) { return f->path == path; });
    if (main == written.end()) return "Assimp wrote no '" + path + "' when exporting as '" + format_id + "'";
    files->push_back({path, std::move((*main)->bytes)});
    for (const auto& f : written)
      if (f->path != path) files->push_back({f->path, std::move(f->bytes)});
    return {};
  } catch (const std::bad_alloc&) {
    files->clear();
    throw;  // the command reports it as "needs more memory than is available"
  } catch (const std::exception& e) {
    files->clear();
    return std::string("export failed: ") + e.what();
  }
}

}  // namespace io
