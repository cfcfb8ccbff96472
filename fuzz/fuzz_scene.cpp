// Structured fuzz target: the input decides an aiScene built in memory (a node hierarchy, meshes
// with bones and weights, animations with keys), NaN, huge and zero values and counts included,
// which goes through rigscope's conversion and then everything the editor does with a rig.

#include <assimp/scene.h>

#include <cstdint>
#include <string>

#include "byte_source.h"
#include "exercise.h"
#include "io/scene_convert.h"

namespace {

constexpr unsigned kMaxNodes = 24, kMaxMeshes = 3, kMaxVertices = 48, kMaxBones = 8, kMaxWeights = 24,
                   kMaxAnimations = 2, kMaxChannels = 8, kMaxKeys = 8;

aiVector3D vector(fuzz::ByteSource& in) {
  return aiVector3D(in.number(), in.number(), in.number());
}

// A node name: usually one of the nodes' own ("n0".."n23"), sometimes one that names nothing.
std::string name(fuzz::ByteSource& in, unsigned nodes) {
  const unsigned k = in.count(nodes + 1);
  return k < nodes ? "n" + std::to_string(k) : (k == nodes ? "ghost" : "");
}

aiMatrix4x4 matrix(fuzz::ByteSource& in) {
  aiMatrix4x4 m;
  switch (in.count(3)) {
    case 0:
      break;  // identity
    case 1:
      aiMatrix4x4::Translation(vector(in), m);
      break;
    case 2:
      m = aiMatrix4x4(vector(in), aiQuaternion(in.number(), in.number(), in.number(), in.number()), vector(in));
      break;
    default:
      for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) m[r][c] = in.number();
  }
  return m;
}

aiScene* build(fuzz::ByteSource& in) {
  aiScene* scene = new aiScene();
  const unsigned nodes = 1 + in.count(kMaxNodes - 1);
  std::vector<aiNode*> all;
  for (unsigned i = 0; i < nodes; ++i) {
    aiNode* n = new aiNode("n" + std::to_string(i));
    n->mTransformation = matrix(in);
    if (i > 0) {
      aiNode* parent = all[in.count(i - 1)];  // parents come first: always a tree
      parent->addChildren(1, &n);
    }
    all.push_back(n);
  }
  scene->mRootNode = all[0];

  scene->mNumMeshes = in.count(kMaxMeshes);
  scene->mMeshes = scene->mNumMeshes ? new aiMesh*[scene->mNumMeshes] : nullptr;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    aiMesh* mesh = new aiMesh();
    mesh->mName = "m" + std::to_string(m);
    mesh->mNumVertices = in.count(kMaxVertices);
    mesh->mVertices = mesh->mNumVertices ? new aiVector3D[mesh->mNumVertices] : nullptr;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) mesh->mVertices[v] = vector(in);
    if (in.count(1)) {
      mesh->mNormals = new aiVector3D[mesh->mNumVertices ? mesh->mNumVertices : 1];
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) mesh->mNormals[v] = vector(in);
    }
    mesh->mNumFaces = in.count(kMaxVertices);
    mesh->mFaces = mesh->mNumFaces ? new aiFace[mesh->mNumFaces] : nullptr;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      aiFace& face = mesh->mFaces[f];
      face.mNumIndices = 1 + in.count(3);  // points, lines, triangles and quads
      face.mIndices = new unsigned[face.mNumIndices];
      for (unsigned i = 0; i < face.mNumIndices; ++i)
        face.mIndices[i] = in.count(kMaxVertices + 2);  // some out of range
    }
    mesh->mNumBones = in.count(kMaxBones);
    mesh->mBones = mesh->mNumBones ? new aiBone*[mesh->mNumBones] : nullptr;
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      aiBone* bone = new aiBone();
      bone->mName = name(in, nodes);
      bone->mOffsetMatrix = matrix(in);
      bone->mNumWeights = in.count(kMaxWeights);
      bone->mWeights = bone->mNumWeights ? new aiVertexWeight[bone->mNumWeights] : nullptr;
      for (unsigned w = 0; w < bone->mNumWeights; ++w)
        bone->mWeights[w] = aiVertexWeight(in.count(kMaxVertices + 2), in.number());
      mesh->mBones[b] = bone;
    }
    scene->mMeshes[m] = mesh;
    // Attach the mesh to a node (or to none).
    const unsigned holder = in.count(nodes);
    if (holder < nodes) {
      aiNode* n = all[holder];
      unsigned* grown = new unsigned[n->mNumMeshes + 1];
      for (unsigned i = 0; i < n->mNumMeshes; ++i) grown[i] = n->mMeshes[i];
      grown[n->mNumMeshes++] = m;
      delete[] n->mMeshes;
      n->mMeshes = grown;
    }
  }

  scene->mNumAnimations = in.count(kMaxAnimations);
  scene->mAnimations = scene->mNumAnimations ? new aiAnimation*[scene->mNumAnimations] : nullptr;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    aiAnimation* anim = new aiAnimation();
    anim->mName = "a" + std::to_string(a);
    anim->mDuration = in.number();
    anim->mTicksPerSecond = in.number();
    anim->mNumChannels = in.count(kMaxChannels);
    anim->mChannels = anim->mNumChannels ? new aiNodeAnim*[anim->mNumChannels] : nullptr;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      aiNodeAnim* ch = new aiNodeAnim();
      ch->mNodeName = name(in, nodes);
      ch->mPreState = static_cast<aiAnimBehaviour>(in.count(3));
      ch->mPostState = static_cast<aiAnimBehaviour>(in.count(3));
      ch->mNumPositionKeys = in.count(kMaxKeys);
      ch->mPositionKeys = ch->mNumPositionKeys ? new aiVectorKey[ch->mNumPositionKeys] : nullptr;
      for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) ch->mPositionKeys[k] = aiVectorKey(in.number(), vector(in));
      ch->mNumRotationKeys = in.count(kMaxKeys);
      ch->mRotationKeys = ch->mNumRotationKeys ? new aiQuatKey[ch->mNumRotationKeys] : nullptr;
      for (unsigned k = 0; k < ch->mNumRotationKeys; ++k)
        ch->mRotationKeys[k] = aiQuatKey(in.number(), aiQuaternion(in.number(), in.number(), in.number(), in.number()));
      ch->mNumScalingKeys = in.count(kMaxKeys);
      ch->mScalingKeys = ch->mNumScalingKeys ? new aiVectorKey[ch->mNumScalingKeys] : nullptr;
      for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) ch->mScalingKeys[k] = aiVectorKey(in.number(), vector(in));
      anim->mChannels[c] = ch;
    }
    scene->mAnimations[a] = anim;
  }
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::ByteSource in(data, size);
  aiScene* scene = build(in);
  const io::LoadResult r = io::convert_scene(*scene, "fuzz");
  if (r.ok()) fuzz::exercise(*r.rig);
  delete scene;
  return 0;
}
