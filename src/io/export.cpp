#include "io/export.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <memory>
#include <new>
#include <vector>

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include "io/collada_repair.h"
#include "io/export_names.h"
#include "io/fbx_repair.h"
#include "io/memory_output_io.h"
#include "rig/linear_bake.h"

namespace io {

namespace {

// What each Assimp writer needs of the scene beyond what it is given (see export.h).
struct FormatNeeds {
  const char* id;
  IdRules rules;
  bool ticks_are_seconds;  // the writer puts key times into the file as they are, in seconds
  bool shared_key_times;   // translation, rotation and scale keyed together (rig::LinearBakeOptions)
  int min_channels;        // rig::LinearBakeOptions::min_channels
  int max_influences;      // per vertex; 0 for no limit
  bool fbx_repair;         // the written bytes need repair_assimp_fbx
  bool keeps_metadata;     // node metadata reaches the file and comes back from it
  bool collada_repair;     // the written text needs separate_collada_clip_ids
};

// Why each row is what it is: Collada's writer puts aiNodeAnim key times into its TIME inputs
// unconverted, drops a channel whose three key counts differ (still writing the sampler that
// names its sources) and names a channel's sources after the node alone; FBX's writer converts
// key times as if they were seconds, its reader interpolates Euler angles between the times of
// other tracks, and its binary output needs the repairs of io/fbx_repair.h (ASCII FBX, "fbxa",
// goes out as the writer makes it); glTF's writer holds four influences per vertex; assbin keeps
// node metadata both ways.
// clang-format off
const FormatNeeds kFormats[] = {
    // id       id rules           seconds shared min max  FBX    metadata Collada
    {"glb2",    IdRules::kGltf,    false,  false, 1,  4, false, false,   false},
    {"gltf2",   IdRules::kGltf,    false,  false, 1,  4, false, false,   false},
    {"collada", IdRules::kCollada, true,   true,  2,  0, false, false,   true},
    {"fbx",     IdRules::kPlain,   true,   true,  1,  0, true,  false,   false},
    {"fbxa",    IdRules::kPlain,   true,   true,  1,  0, false, false,   false},
    {"assbin",  IdRules::kPlain,   false,  false, 1,  0, false, true,    false},
};
// clang-format on
const FormatNeeds kOtherFormat = {"", IdRules::kPlain, false, false, 1, 0, false, false, false};

const FormatNeeds& needs_of(const std::string& format_id) {
  for (const FormatNeeds& f : kFormats)
    if (format_id == f.id) return f;
  return kOtherFormat;
}

aiMatrix4x4 to_ai(const glm::mat4& m) {
  return aiMatrix4x4(m[0][0], m[1][0], m[2][0], m[3][0], m[0][1], m[1][1], m[2][1], m[3][1], m[0][2], m[1][2], m[2][2],
                     m[3][2], m[0][3], m[1][3], m[2][3], m[3][3]);
}

// Fills one key array of a channel from a linear track: key times in the format's ticks, and
// one key at 0 holding `rest` when the track is empty (writers expect all three arrays).
template <class AiKey, class Value, class Convert>
void fill_keys(const rig::Clip& clip, const rig::Track& track, const std::vector<Value>& values, const Value& rest,
               double ticks_per_s, Convert convert, unsigned* count, AiKey** out) {
  *count = std::max(track.count, 1u);
  *out = new AiKey[*count];
  for (unsigned k = 0; k < *count; ++k) {
    const bool keyed = track.count > 0;
    (*out)[k].mTime = keyed ? static_cast<double>(clip.times_s(track)[k]) * ticks_per_s : 0.0;
    (*out)[k].mValue = convert(keyed ? values[track.value_index(k)] : rest);
  }
}

aiVector3D to_ai(const glm::vec3& v) {
  return aiVector3D(v.x, v.y, v.z);
}
aiQuaternion to_ai(const glm::quat& q) {
  return aiQuaternion(q.w, q.x, q.y, q.z);
}

aiAnimation* build_animation(const rig::Clip& clip, const rig::Skeleton& s, const FormatNeeds& f,
                             const ExportNames& names, size_t index) {
  const rig::Clip baked = rig::bake_linear_clip(clip, s, {f.shared_key_times, f.min_channels});
  auto* anim = new aiAnimation();
  anim->mName = names.clips[index];
  const double tps = f.ticks_are_seconds ? 1.0 : clip.ticks_per_second;
  anim->mTicksPerSecond = tps;
  anim->mDuration = f.ticks_are_seconds ? static_cast<double>(clip.duration_s) : clip.duration_ticks;
  std::vector<aiNodeAnim*> channels;
  for (int j = 0; j < s.joint_count(); ++j) {
    const rig::JointChannels& jc = baked.joints[static_cast<size_t>(j)];
    if (!jc.animated()) continue;
    auto* ch = new aiNodeAnim();
    ch->mNodeName = names.joints[static_cast<size_t>(j)];
    const rig::Transform& rest = s.rest_trs[j];
    auto vec = [](const glm::vec3& v) { return to_ai(v); };
    auto quat = [](const glm::quat& q) { return to_ai(q); };
    fill_keys(baked, jc.translation, baked.translation_values, rest.translation, tps, vec, &ch->mNumPositionKeys,
              &ch->mPositionKeys);
    fill_keys(baked, jc.rotation, baked.rotation_values, rest.rotation, tps, quat, &ch->mNumRotationKeys,
              &ch->mRotationKeys);
    fill_keys(baked, jc.scale, baked.scale_values, rest.scale, tps, vec, &ch->mNumScalingKeys, &ch->mScalingKeys);
    channels.push_back(ch);
  }
  anim->mNumChannels = static_cast<unsigned>(channels.size());
  anim->mChannels = channels.empty() ? nullptr : new aiNodeAnim*[channels.size()];
  std::copy(channels.begin(), channels.end(), anim->mChannels);
  return anim;
}

// One mesh with a bone per joint that weighs any of its vertices (a joint listed twice for one
// vertex weighs it once, with the sum); `unweighted_bones` (joints the file calls bones but no
// vertex of any mesh weighs) go out as bones without weights, so that they stay bones. Returns
// the number of vertices whose influences were cut to the format's limit.
size_t build_mesh(const rig::Mesh& src, const rig::Skeleton& s, const FormatNeeds& f, const ExportNames& names,
                  const std::vector<int>& unweighted_bones, aiMesh* mesh) {
  const int joints = s.joint_count();
  mesh->mName = src.name;
  mesh->mMaterialIndex = 0;  // set by the caller
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  const unsigned n = static_cast<unsigned>(src.vertex_count());
  mesh->mNumVertices = n;
  mesh->mVertices = new aiVector3D[n];
  mesh->mNormals = new aiVector3D[n];
  for (unsigned v = 0; v < n; ++v) {
    mesh->mVertices[v] = to_ai(src.positions[v]);
    mesh->mNormals[v] = to_ai(src.normals[v]);
  }
  mesh->mNumFaces = static_cast<unsigned>(src.triangle_count());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (unsigned t = 0; t < mesh->mNumFaces; ++t) {
    mesh->mFaces[t].mNumIndices = 3;
    mesh->mFaces[t].mIndices = new unsigned[3]{src.indices[3 * t], src.indices[3 * t + 1], src.indices[3 * t + 2]};
  }
  size_t cut = 0;
  rig::VertexWeights weights = rig::combine_repeated_joints(src.authored);
  if (f.max_influences > 0) weights = rig::keep_largest_influences(weights, f.max_influences, &cut);
  std::vector<std::vector<aiVertexWeight>> per_joint(static_cast<size_t>(joints));
  for (unsigned v = 0; v < n; ++v)
    for (const rig::Influence* i = weights.begin(v); i != weights.end(v); ++i)
      if (static_cast<int>(i->joint) < joints) per_joint[i->joint].emplace_back(v, i->weight);
  std::vector<aiBone*> bones;
  for (int j = 0; j < joints; ++j) {
    const bool empty_bone = std::find(unweighted_bones.begin(), unweighted_bones.end(), j) != unweighted_bones.end();
    if (per_joint[j].empty() && !empty_bone) continue;
    auto* bone = new aiBone();
    bone->mName = names.joints[static_cast<size_t>(j)];
    bone->mOffsetMatrix = to_ai(s.inverse_bind[j]);
    bone->mNumWeights = static_cast<unsigned>(per_joint[j].size());
    bone->mWeights = per_joint[j].empty() ? nullptr : new aiVertexWeight[bone->mNumWeights];
    std::copy(per_joint[j].begin(), per_joint[j].end(), bone->mWeights);
    bones.push_back(bone);
  }
  mesh->mNumBones = static_cast<unsigned>(bones.size());
  mesh->mBones = bones.empty() ? nullptr : new aiBone*[bones.size()];
  std::copy(bones.begin(), bones.end(), mesh->mBones);
  return cut;
}

// Builds the aiScene; Assimp's destructors free everything allocated here with new[].
std::unique_ptr<aiScene> build_scene(const rig::Rig& r, const FormatNeeds& f, const ExportNames& names,
                                     std::vector<std::string>* notes) {
  auto scene = std::make_unique<aiScene>();
  const rig::Skeleton& s = r.skeleton;
  const int joints = s.joint_count();
  aiNode* root = new aiNode(names.root);
  scene->mRootNode = root;
  std::vector<aiNode*> nodes(static_cast<size_t>(joints));
  std::vector<std::vector<aiNode*>> children(static_cast<size_t>(joints) + 1);  // last: the root's
  for (int j = 0; j < joints; ++j) {
    nodes[j] = new aiNode(names.joints[static_cast<size_t>(j)]);
    nodes[j]->mTransformation = to_ai(s.rest_local[j]);
    if (f.keeps_metadata && names.joint_renamed[static_cast<size_t>(j)]) {
      nodes[j]->mMetaData = aiMetadata::Alloc(1);
      nodes[j]->mMetaData->Set(0, kOriginalNameKey, aiString(s.names[j]));
    }
    children[s.parents[j] < 0 ? static_cast<size_t>(joints) : static_cast<size_t>(s.parents[j])].push_back(nodes[j]);
  }
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    aiNode* holder = new aiNode(names.mesh_nodes[m]);
    holder->mNumMeshes = 1;
    holder->mMeshes = new unsigned[1]{static_cast<unsigned>(m)};
    children[static_cast<size_t>(joints)].push_back(holder);
  }
  for (int j = 0; j <= joints; ++j) {
    aiNode* parent = j == joints ? root : nodes[static_cast<size_t>(j)];
    if (!children[j].empty()) parent->addChildren(static_cast<unsigned>(children[j].size()), children[j].data());
  }

  // One material per mesh, with the mesh's colour when the file gave one (as diffuse and as
  // glTF's base colour, which its writer prefers); writers want one even without meshes.
  scene->mNumMaterials = static_cast<unsigned>(std::max<size_t>(r.meshes.size(), 1));
  scene->mMaterials = new aiMaterial*[scene->mNumMaterials];
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    scene->mMaterials[m] = new aiMaterial();
    if (m >= r.meshes.size() || !r.meshes[m].has_color) continue;
    const glm::vec4& c = r.meshes[m].color;
    const aiColor4D color(c.r, c.g, c.b, c.a);
    scene->mMaterials[m]->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
    scene->mMaterials[m]->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
  }
  std::vector<uint8_t> weighted(static_cast<size_t>(joints), 0);
  for (const rig::Mesh& m : r.meshes)
    for (const rig::Influence& i : m.authored.influences)
      if (static_cast<int>(i.joint) < joints) weighted[i.joint] = 1;
  std::vector<int> unweighted_bones;
  for (int j = 0; j < joints; ++j)
    if (s.is_bone(j) && !weighted[j]) unweighted_bones.push_back(j);
  scene->mNumMeshes = static_cast<unsigned>(r.meshes.size());
  scene->mMeshes = new aiMesh*[r.meshes.size()];
  size_t cut = 0;
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    scene->mMeshes[m] = new aiMesh();
    cut += build_mesh(r.meshes[m], s, f, names, m == 0 ? unweighted_bones : std::vector<int>{}, scene->mMeshes[m]);
    scene->mMeshes[m]->mMaterialIndex = static_cast<unsigned>(m);
  }
  if (cut > 0)
    notes->push_back(std::to_string(cut) + (cut == 1 ? " vertex has" : " vertices have") + " more than " +
                     std::to_string(f.max_influences) + " influences, the most '" + f.id + "' holds: each keeps its " +
                     std::to_string(f.max_influences) + " largest, scaled to the same sum");

  scene->mNumAnimations = static_cast<unsigned>(r.clips.size());
  scene->mAnimations = r.clips.empty() ? nullptr : new aiAnimation*[r.clips.size()];
  for (size_t c = 0; c < r.clips.size(); ++c) scene->mAnimations[c] = build_animation(r.clips[c], s, f, names, c);
  return scene;
}

// What Assimp's binary FBX needs put right (io/fbx_repair.h): each clip's length, and each
// bone's bind pose from its inverse bind (the mesh holder nodes are the identity).
detail::FbxRepairs fbx_repairs(const rig::Rig& r, const ExportNames& names) {
  detail::FbxRepairs repairs;
  for (const rig::Clip& c : r.clips) repairs.stack_durations_s.push_back(c.duration_s);
  for (int j = 0; j < r.skeleton.joint_count(); ++j)
    repairs.binds.push_back(
        {names.joints[static_cast<size_t>(j)], glm::inverse(r.skeleton.inverse_bind[j]), r.skeleton.inverse_bind[j]});
  return repairs;
}

// Notes for the names that changed: up to five of them, and how many in all.
void note_renames(const std::vector<std::string>& from, const std::vector<std::string>& to, const char* what,
                  std::vector<std::string>* notes) {
  std::string list;
  size_t changed = 0;
  for (size_t k = 0; k < from.size(); ++k) {
    if (from[k] == to[k]) continue;
    if (changed++ < 5) list += (changed > 1 ? ", '" : "'") + from[k] + "' -> '" + to[k] + "'";
  }
  if (changed > 0)
    notes->push_back(std::to_string(changed) + " " + what + (changed == 1 ? " name is" : " names are") +
                     " empty or taken and made unique (" + list + (changed > 5 ? ", ..." : "") + ")");
}

}  // namespace

std::string export_format_for(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::pair<const char*, const char*> table[] = {
      {".glb", "glb2"}, {".gltf", "gltf2"}, {".dae", "collada"}, {".fbx", "fbx"}, {".assbin", "assbin"}};
  for (const auto& [ext, id] : table) {
    const std::string e = ext;
    if (lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) return id;
  }
  return {};
}

std::string export_rig(const rig::Rig& rig, const std::string& path, const std::string& format_id,
                       std::vector<ExportedFile>* files, std::vector<std::string>* notes) {
  files->clear();
  std::vector<std::string> own_notes;
  if (!notes) notes = &own_notes;
  notes->clear();
  try {
    const FormatNeeds& needs = needs_of(format_id);
    const ExportNames names = export_names(rig, needs.rules);
    note_renames(rig.skeleton.names, names.joints, "joint", notes);
    std::vector<std::string> clip_names;
    for (const rig::Clip& c : rig.clips) clip_names.push_back(c.name);
    note_renames(clip_names, names.clips, "clip", notes);
    const std::unique_ptr<aiScene> scene = build_scene(rig, needs, names, notes);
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
    if (needs.collada_repair) files->front().bytes = detail::separate_collada_clip_ids(files->front().bytes);
    if (needs.fbx_repair) {
      if (const std::string e = detail::repair_assimp_fbx(&files->front().bytes, fbx_repairs(rig, names)); !e.empty()) {
        files->clear();
        return "Assimp's FBX could not be repaired: " + e;
      }
    }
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
