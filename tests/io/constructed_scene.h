#pragma once
// A small aiScene built in memory for the conversion tests, which change it to make each case.

#include <assimp/scene.h>
#include <gtest/gtest.h>

// A constructed scene: root -> arm -> hand, one mesh of 3 vertices bound to "arm", "hand" and
// "ghost" (no node), and a clip with no ticks per second, unsorted keys and a channel for a
// node that does not exist.
struct ConstructedScene : ::testing::Test {
  aiScene* scene = new aiScene();
  ~ConstructedScene() override { delete scene; }

  static aiNode* node(const char* name, aiNode* parent, const aiVector3D& offset) {
    aiNode* n = new aiNode(name);
    n->mTransformation = aiMatrix4x4::Translation(offset, n->mTransformation);
    n->mParent = parent;
    return n;
  }
  static aiBone* bone(const char* name, unsigned vertex, float weight) {
    aiBone* b = new aiBone();
    b->mName = name;
    b->mNumWeights = 1;
    b->mWeights = new aiVertexWeight[1];
    b->mWeights[0] = aiVertexWeight(vertex, weight);
    return b;
  }

  void SetUp() override {
    aiNode* root = node("root", nullptr, aiVector3D(0, 0, 0));
    aiNode* arm = node("arm", root, aiVector3D(1, 0, 0));
    aiNode* hand = node("hand", arm, aiVector3D(1, 0, 0));
    root->addChildren(1, &arm);
    arm->addChildren(1, &hand);
    root->mNumMeshes = 1;
    root->mMeshes = new unsigned[1]{0};
    scene->mRootNode = root;

    aiMesh* mesh = new aiMesh();
    mesh->mName = "tri";
    mesh->mNumVertices = 3;
    mesh->mVertices = new aiVector3D[3]{aiVector3D(1, 0, 0), aiVector3D(2, 0, 0), aiVector3D(2, 1, 0)};
    mesh->mNumFaces = 1;
    mesh->mFaces = new aiFace[1];
    mesh->mFaces[0].mNumIndices = 3;
    mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    aiMatrix4x4 to_arm, to_hand, to_ghost;
    aiMatrix4x4::Translation(aiVector3D(-1, 0, 0), to_arm);
    aiMatrix4x4::Translation(aiVector3D(-2, 0, 0), to_hand);
    aiMatrix4x4::Translation(aiVector3D(-2, -1, 0), to_ghost);
    mesh->mNumBones = 3;
    mesh->mBones = new aiBone* [3] { bone("arm", 0, 1.0f), bone("hand", 1, 0.5f), bone("ghost", 2, 1.0f) };
    mesh->mBones[0]->mOffsetMatrix = to_arm;
    mesh->mBones[1]->mOffsetMatrix = to_hand;
    mesh->mBones[2]->mOffsetMatrix = to_ghost;
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh* [1] { mesh };

    aiAnimation* anim = new aiAnimation();
    anim->mName = "wave";
    anim->mTicksPerSecond = 0.0;
    anim->mDuration = 50.0;
    aiNodeAnim* ch = new aiNodeAnim();
    ch->mNodeName = "hand";
    ch->mNumPositionKeys = 2;
    ch->mPositionKeys =
        new aiVectorKey[2]{aiVectorKey(50.0, aiVector3D(3, 0, 0)), aiVectorKey(0.0, aiVector3D(1, 0, 0))};
    aiNodeAnim* stray = new aiNodeAnim();
    stray->mNodeName = "tail";
    stray->mNumRotationKeys = 1;
    stray->mRotationKeys = new aiQuatKey[1]{aiQuatKey(0.0, aiQuaternion())};
    anim->mNumChannels = 2;
    anim->mChannels = new aiNodeAnim* [2] { ch, stray };
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { anim };
  }
};
