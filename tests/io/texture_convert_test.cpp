// Base-colour textures through the converter: constructed scenes for each way an image is found,
// read or refused, and the real textured models (glTF embedded and external, Collada, FBX).

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include <assimp/material.h>
#include <assimp/texture.h>
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "io/assimp_reference.h"
#include "io/constructed_scene.h"
#include "io/load.h"
#include "io/scene_convert.h"
#include "io/test_images.h"
#include "io/test_models.h"

namespace {

namespace fs = std::filesystem;

// An embedded compressed image holding `bytes` (aiTexture frees pcData as aiTexel[]).
aiTexture* compressed_texture(const std::string& bytes, const char* hint) {
  aiTexture* t = new aiTexture();
  t->mWidth = static_cast<unsigned>(bytes.size());
  t->mHeight = 0;
  t->pcData = new aiTexel[(bytes.size() + sizeof(aiTexel) - 1) / sizeof(aiTexel)];
  std::memcpy(t->pcData, bytes.data(), bytes.size());
  std::strncpy(t->achFormatHint, hint, sizeof t->achFormatHint - 1);
  return t;
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// The constructed triangle, with texture coordinates in channel 0 and a material naming a
// diffuse texture; textures, materials and meshes are added per test.
class TextureScene : public ConstructedScene {
 protected:
  void SetUp() override {
    ConstructedScene::SetUp();
    aiMesh* mesh = scene->mMeshes[0];
    mesh->mTextureCoords[0] = new aiVector3D[3]{aiVector3D(0, 0, 0), aiVector3D(1, 0, 0), aiVector3D(1, 1, 0)};
    mesh->mNumUVComponents[0] = 2;
    set_materials({"*0"});
  }

  // One material per path (diffuse map), mesh m using material m (the last for the rest).
  void set_materials(const std::vector<std::string>& diffuse) {
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) delete scene->mMaterials[i];
    delete[] scene->mMaterials;
    scene->mNumMaterials = static_cast<unsigned>(diffuse.size());
    scene->mMaterials = new aiMaterial*[diffuse.size()];
    for (size_t i = 0; i < diffuse.size(); ++i) {
      scene->mMaterials[i] = new aiMaterial();
      const aiString path(diffuse[i]);
      scene->mMaterials[i]->AddProperty(&path, AI_MATKEY_TEXTURE(aiTextureType_DIFFUSE, 0));
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
      scene->mMeshes[m]->mMaterialIndex = std::min(m, scene->mNumMaterials - 1);
  }

  void set_textures(std::vector<aiTexture*> textures) {
    for (unsigned i = 0; i < scene->mNumTextures; ++i) delete scene->mTextures[i];
    delete[] scene->mTextures;
    scene->mNumTextures = static_cast<unsigned>(textures.size());
    scene->mTextures = new aiTexture*[textures.size()];
    std::copy(textures.begin(), textures.end(), scene->mTextures);
  }

  // A second copy of the triangle (no bones), held by the root node too.
  void add_mesh() {
    const aiMesh& first = *scene->mMeshes[0];
    aiMesh* copy = new aiMesh();
    copy->mName = "tri2";
    copy->mNumVertices = 3;
    copy->mVertices = new aiVector3D[3];
    std::copy(first.mVertices, first.mVertices + 3, copy->mVertices);
    copy->mTextureCoords[0] = new aiVector3D[3];
    std::copy(first.mTextureCoords[0], first.mTextureCoords[0] + 3, copy->mTextureCoords[0]);
    copy->mNumFaces = 1;
    copy->mFaces = new aiFace[1];
    copy->mFaces[0].mNumIndices = 3;
    copy->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    aiMesh** meshes = new aiMesh*[scene->mNumMeshes + 1];
    std::copy(scene->mMeshes, scene->mMeshes + scene->mNumMeshes, meshes);
    meshes[scene->mNumMeshes] = copy;
    delete[] scene->mMeshes;
    scene->mMeshes = meshes;
    aiNode* root = scene->mRootNode;
    unsigned* held = new unsigned[root->mNumMeshes + 1];
    std::copy(root->mMeshes, root->mMeshes + root->mNumMeshes, held);
    held[root->mNumMeshes] = scene->mNumMeshes++;
    delete[] root->mMeshes;
    root->mMeshes = held;
    ++root->mNumMeshes;
  }

  // Converts with external textures looked for in `folder`; fails the test when it does not load.
  rig::Rig convert(const std::string& folder = {}) {
    io::LoadResult r = io::convert_scene(*scene, "constructed", folder);
    EXPECT_TRUE(r.ok()) << r.error;
    return r.ok() ? std::move(*r.rig) : rig::Rig{};
  }

  std::string folder_ = testing::TempDir() + "/rigscope_textures_" + std::to_string(getpid());
};

const rig::Diagnostic* find_code(const rig::Rig& r, const std::string& code) {
  for (const rig::Diagnostic& d : r.warnings)
    if (d.code == code) return &d;
  return nullptr;
}

TEST_F(TextureScene, AnEmbeddedPngBecomesTheMeshTextureWithItsCoordinates) {
  const std::vector<uint8_t> pixels = test_images::gradient(3, 2);
  set_textures({compressed_texture(test_images::png(3, 2, pixels), "png")});
  const rig::Rig r = convert();
  ASSERT_EQ(r.textures.size(), 1u);
  EXPECT_EQ(r.textures[0].name, "embedded image 0 (png)");
  EXPECT_EQ(r.textures[0].width, 3);
  EXPECT_EQ(r.textures[0].height, 2);
  EXPECT_EQ(r.textures[0].rgba, pixels);
  ASSERT_EQ(r.meshes[0].texture, 0);
  const aiVector3D* uv = scene->mMeshes[0]->mTextureCoords[0];
  ASSERT_EQ(r.meshes[0].uvs.size(), 3u);
  for (size_t v = 0; v < 3; ++v) EXPECT_EQ(r.meshes[0].uvs[v], glm::vec2(uv[v].x, uv[v].y));
  EXPECT_EQ(rig::count_code(r.warnings, "texture.missing") + rig::count_code(r.warnings, "texture.unreadable"), 0);
  EXPECT_TRUE(r.source_files.empty());
}

TEST_F(TextureScene, RawEmbeddedTexelsAreReorderedFromBgraToRgba) {
  aiTexture* t = new aiTexture();
  t->mWidth = 2;
  t->mHeight = 1;
  t->pcData = new aiTexel[2];
  t->pcData[0] = aiTexel{1, 2, 3, 4};  // b, g, r, a
  t->pcData[1] = aiTexel{5, 6, 7, 8};
  set_textures({t});
  const rig::Rig r = convert();
  ASSERT_EQ(r.textures.size(), 1u);
  EXPECT_EQ(r.textures[0].rgba, (std::vector<uint8_t>{3, 2, 1, 4, 7, 6, 5, 8}));
}

TEST_F(TextureScene, TheBaseColourTextureWinsOverTheDiffuseMapAndItsCoordinateSetIsUsed) {
  set_textures({compressed_texture(test_images::png(1, 1, {10, 20, 30, 255}), "png"),
                compressed_texture(test_images::png(1, 1, {40, 50, 60, 255}), "png")});
  const aiString base("*1");
  scene->mMaterials[0]->AddProperty(&base, AI_MATKEY_TEXTURE(aiTextureType_BASE_COLOR, 0));
  const int channel = 1;
  scene->mMaterials[0]->AddProperty(&channel, 1, AI_MATKEY_UVWSRC(aiTextureType_BASE_COLOR, 0));
  aiMesh* mesh = scene->mMeshes[0];
  mesh->mTextureCoords[1] =
      new aiVector3D[3]{aiVector3D(0.25f, 0.5f, 0), aiVector3D(0.5f, 0.75f, 0), aiVector3D(0.75f, 1, 0)};
  mesh->mNumUVComponents[1] = 2;
  rig::Rig r = convert();
  ASSERT_EQ(r.textures.size(), 1u);
  EXPECT_EQ(r.textures[0].rgba, (std::vector<uint8_t>{40, 50, 60, 255}));
  ASSERT_EQ(r.meshes[0].uvs.size(), 3u);
  EXPECT_EQ(r.meshes[0].uvs[2], glm::vec2(0.75f, 1.0f));

  // The set the material names is absent: the mesh is drawn untextured and says why.
  delete[] mesh->mTextureCoords[1];
  mesh->mTextureCoords[1] = nullptr;
  r = convert();
  EXPECT_EQ(r.meshes[0].texture, -1);
  EXPECT_TRUE(r.meshes[0].uvs.empty());
  const rig::Diagnostic* d = find_code(r, "texture.no_uvs");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("'tri'"), std::string::npos) << d->message;
  EXPECT_EQ(rig::validate(r), "");
}

TEST_F(TextureScene, AnEmbeddedIndexPastTheImagesAndABrokenImageAreWarningsNotFailures) {
  set_textures({compressed_texture("not an image", "png")});
  set_materials({"*3"});
  rig::Rig r = convert();
  const rig::Diagnostic* missing = find_code(r, "texture.missing");
  ASSERT_NE(missing, nullptr);
  EXPECT_NE(missing->message.find("'*3'"), std::string::npos) << missing->message;
  EXPECT_EQ(r.meshes[0].texture, -1);

  set_materials({"*0"});
  r = convert();
  const rig::Diagnostic* unreadable = find_code(r, "texture.unreadable");
  ASSERT_NE(unreadable, nullptr);
  EXPECT_NE(unreadable->message.find("embedded image 0"), std::string::npos) << unreadable->message;
  EXPECT_TRUE(r.textures.empty());
  EXPECT_EQ(r.meshes[0].texture, -1);

  // Raw texels past the side limit.
  aiTexture* wide = new aiTexture();
  wide->mWidth = rig::kMaxTextureSide + 1;
  wide->mHeight = 1;
  wide->pcData = new aiTexel[wide->mWidth];
  set_textures({wide});
  r = convert();
  EXPECT_EQ(rig::count_code(r.warnings, "texture.too_large"), 1);
  EXPECT_TRUE(r.textures.empty());
}

TEST_F(TextureScene, ExternalFilesAreFoundBesideTheModelReadOnceAndRecorded) {
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  const std::vector<uint8_t> pixels = test_images::gradient(4, 4);
  write_file(fs::path(folder_) / "skin.png", test_images::png(4, 4, pixels));
  add_mesh();
  add_mesh();
  // The same file three ways: as written, relative with "./", and as an absolute Windows path
  // from the machine that made the file (found by its name in the model's folder).
  set_materials({"skin.png", "./skin.png", "C:\\art\\textures\\skin.png"});
  const rig::Rig r = convert(folder_);
  ASSERT_EQ(r.textures.size(), 1u);
  EXPECT_EQ(r.textures[0].rgba, pixels);
  for (const rig::Mesh& m : r.meshes) EXPECT_EQ(m.texture, 0) << m.name;
  const std::string absolute = fs::absolute(fs::path(folder_) / "skin.png").lexically_normal().string();
  EXPECT_EQ(r.source_files, std::vector<std::string>{absolute});
  for (const rig::Diagnostic& d : r.warnings) EXPECT_NE(d.code.rfind("texture.", 0), 0u) << d.message;
  fs::remove_all(folder_);
}

TEST_F(TextureScene, MissingUnreadableTooLargeAndSpecialFilesWarnWithTheirCodeAndName) {
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  write_file(fs::path(folder_) / "garbage.png", "no image here");
  write_file(fs::path(folder_) / "huge.png", test_images::png_header_only(rig::kMaxTextureSide * 2, 4));
  fs::create_directories(fs::path(folder_) / "folder.png");
  ASSERT_EQ(mkfifo((fs::path(folder_) / "pipe.png").c_str(), 0600), 0);
  const struct {
    const char* file;
    const char* code;
    const char* says;
  } cases[] = {
      {"absent.png", "texture.missing", "is not in the model's folder"},
      {"garbage.png", "texture.unreadable", "stb_image cannot read it"},
      {"huge.png", "texture.too_large", "16384 x 4 pixels"},
      {"folder.png", "texture.unreadable", "not a regular file"},
      {"pipe.png", "texture.unreadable", "not a regular file"},
  };
  for (const auto& c : cases) {
    set_materials({c.file});
    const rig::Rig r = convert(folder_);
    const rig::Diagnostic* d = find_code(r, c.code);
    ASSERT_NE(d, nullptr) << c.file;
    EXPECT_NE(d->message.find(std::string("'") + c.file + "'"), std::string::npos) << d->message;
    EXPECT_NE(d->message.find(c.says), std::string::npos) << d->message;
    EXPECT_NE(d->message.find("drawn untextured"), std::string::npos) << d->message;
    EXPECT_EQ(rig::count_code(r.warnings, "texture.missing") + rig::count_code(r.warnings, "texture.unreadable") +
                  rig::count_code(r.warnings, "texture.too_large"),
              1)
        << c.file;
    EXPECT_TRUE(r.textures.empty());
    EXPECT_EQ(r.meshes[0].texture, -1);
  }

  // Without a folder (a scene converted from memory) no file is read at all.
  set_materials({"garbage.png"});
  const rig::Rig r = convert();
  const rig::Diagnostic* d = find_code(r, "texture.missing");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("no folder"), std::string::npos) << d->message;
  EXPECT_TRUE(r.source_files.empty());
  fs::remove_all(folder_);
}

// --- Real models ---------------------------------------------------------------------------

std::string shared(const std::string& name) {
  return std::string(RIGSCOPE_SHARED_MODELS) + "/" + name;
}
std::string assimp(const std::string& name) {
  return std::string(RIGSCOPE_ASSIMP_MODELS) + "/" + name;
}

// stb_image's decoding of a file, straight from the disk.
std::vector<uint8_t> decode_file(const std::string& path, int* width, int* height) {
  int channels = 0;
  stbi_uc* p = stbi_load(path.c_str(), width, height, &channels, 4);
  if (!p) return {};
  std::vector<uint8_t> out(p, p + static_cast<size_t>(*width) * static_cast<size_t>(*height) * 4);
  stbi_image_free(p);
  return out;
}

TEST(TexturedModels, CesiumManGetsItsEmbeddedJpegAtItsSizeWithCoordinatesInTheImage) {
  const std::string path = shared("cesium_man.gltf");
  if (!test_models::available(path)) GTEST_SKIP() << path << " is not installed";
  reference::ModelPair pair;
  ASSERT_EQ(reference::open_pair(path, &pair), "");
  // The size the JPEG's own header gives, read from Assimp's copy of the embedded bytes.
  ASSERT_GE(pair.scene->mNumTextures, 1u);
  const aiTexture& jpeg = *pair.scene->mTextures[0];
  ASSERT_EQ(jpeg.mHeight, 0u) << "expected compressed bytes";
  int width = 0, height = 0, channels = 0;
  ASSERT_TRUE(stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(jpeg.pcData), static_cast<int>(jpeg.mWidth),
                                    &width, &height, &channels));

  const rig::Rig& r = *pair.loaded.rig;
  ASSERT_EQ(r.textures.size(), 1u);
  EXPECT_EQ(r.textures[0].width, width);
  EXPECT_EQ(r.textures[0].height, height);
  EXPECT_EQ(r.textures[0].rgba.size(), static_cast<size_t>(width) * height * 4);
  ASSERT_EQ(r.meshes.size(), 1u);
  const rig::Mesh& m = r.meshes[0];
  EXPECT_EQ(m.texture, 0);
  ASSERT_EQ(m.uvs.size(), m.vertex_count());
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const glm::vec2& uv : m.uvs) {
    lo = glm::min(lo, uv);
    hi = glm::max(hi, uv);
  }
  EXPECT_GE(lo.x, -0.01f);
  EXPECT_GE(lo.y, -0.01f);
  EXPECT_LE(hi.x, 1.01f);
  EXPECT_LE(hi.y, 1.01f);
  EXPECT_GT(hi.x - lo.x, 0.5f) << "the coordinates should spread over the atlas";
  EXPECT_GT(hi.y - lo.y, 0.5f);
  EXPECT_EQ(rig::count_code(r.warnings, "texture.missing") + rig::count_code(r.warnings, "texture.unreadable"), 0);
}

TEST(TexturedModels, InterpolationTestLoadsWithAWarningForItsMissingTexture) {
  const std::string path = shared("interpolation_test.gltf");
  if (!test_models::available(path)) GTEST_SKIP() << path << " is not installed";
  const io::LoadResult loaded = io::load_rig(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error;
  const rig::Rig& r = *loaded.rig;
  const rig::Diagnostic* d = find_code(r, "texture.missing");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("l.jpg"), std::string::npos) << d->message;
  EXPECT_EQ(rig::count_code(r.warnings, "texture.missing"), 1);
  EXPECT_TRUE(r.textures.empty());
  EXPECT_FALSE(r.meshes.empty());
  for (const rig::Mesh& m : r.meshes) EXPECT_EQ(m.texture, -1);
}

TEST(TexturedModels, TheGltfBoxGetsThePixelsOfItsPngFromAFileFromBase64AndFromABinaryChunk) {
  const std::string png2 = assimp("glTF2/BoxTextured-glTF/CesiumLogoFlat.png");
  if (!test_models::available(png2)) GTEST_SKIP() << png2 << " is not installed";
  const struct {
    std::string model, png;
    bool external;
  } cases[] = {
      {assimp("glTF2/BoxTextured-glTF/BoxTextured.gltf"), png2, true},
      {assimp("glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"), png2, false},
      {assimp("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"), png2, false},
      // glTF 1.0, with its own copy of the logo (another file).
      {assimp("glTF/BoxTextured-glTF/BoxTextured.gltf"), assimp("glTF/BoxTextured-glTF/CesiumLogoFlat.png"), true},
  };
  for (const auto& c : cases) {
    if (!test_models::available(c.model)) continue;
    int width = 0, height = 0;
    const std::vector<uint8_t> expected = decode_file(c.png, &width, &height);
    ASSERT_FALSE(expected.empty()) << c.png;
    const io::LoadResult loaded = io::load_rig(c.model);
    ASSERT_TRUE(loaded.ok()) << c.model << ": " << loaded.error;
    const rig::Rig& r = *loaded.rig;
    ASSERT_EQ(r.textures.size(), 1u) << c.model;
    EXPECT_EQ(r.textures[0].width, width) << c.model;
    EXPECT_EQ(r.textures[0].height, height) << c.model;
    EXPECT_TRUE(r.textures[0].rgba == expected) << c.model;
    ASSERT_EQ(r.meshes.size(), 1u);
    EXPECT_EQ(r.meshes[0].texture, 0) << c.model;
    EXPECT_EQ(r.meshes[0].uvs.size(), r.meshes[0].vertex_count()) << c.model;
    // The external image is an input of the load: no output may overwrite it.
    const std::string image = fs::absolute(fs::path(c.model).parent_path() / "CesiumLogoFlat.png").lexically_normal();
    const bool listed = std::find(r.source_files.begin(), r.source_files.end(), image) != r.source_files.end();
    EXPECT_EQ(listed, c.external) << c.model;
  }
}

TEST(TexturedModels, ColladaAndFbxDiffuseMapsLoadFromFilesAndEmbeddedImages) {
  const std::string tga = assimp("Collada/duckCM.tga");
  if (!test_models::available(tga)) GTEST_SKIP() << tga << " is not installed";
  int width = 0, height = 0;
  const std::vector<uint8_t> duck = decode_file(tga, &width, &height);
  ASSERT_FALSE(duck.empty());
  const io::LoadResult dae = io::load_rig(assimp("Collada/duck.dae"));
  ASSERT_TRUE(dae.ok()) << dae.error;
  ASSERT_EQ(dae.rig->textures.size(), 1u);
  EXPECT_TRUE(dae.rig->textures[0].rgba == duck);
  EXPECT_EQ(dae.rig->meshes.at(0).texture, 0);

  // The zipped duck carries its own (PNG) image inside the archive.
  const io::LoadResult zae = io::load_rig(assimp("Collada/duck.zae"));
  ASSERT_TRUE(zae.ok()) << zae.error;
  ASSERT_EQ(zae.rig->textures.size(), 1u);
  EXPECT_EQ(zae.rig->textures[0].width, width);
  EXPECT_EQ(zae.rig->meshes.at(0).texture, 0);

  // An FBX with its image embedded under a relative Windows path.
  const io::LoadResult fbx = io::load_rig(assimp("FBX/box_orphant_embedded_texture.fbx"));
  ASSERT_TRUE(fbx.ok()) << fbx.error;
  ASSERT_EQ(fbx.rig->textures.size(), 1u);
  EXPECT_NE(fbx.rig->textures[0].name.find("GridGrey.tga"), std::string::npos) << fbx.rig->textures[0].name;
  EXPECT_EQ(fbx.rig->meshes.at(0).texture, 0);

  // An FBX naming images on the machine that made it: each missing image is one warning, however
  // many materials name it, and the spider still loads.
  reference::ModelPair spider_pair;
  ASSERT_EQ(reference::open_pair(assimp("FBX/spider.fbx"), &spider_pair), "");
  std::set<std::string> named;
  for (unsigned i = 0; i < spider_pair.scene->mNumMaterials; ++i) {
    aiString p;
    if (spider_pair.scene->mMaterials[i]->GetTexture(aiTextureType_DIFFUSE, 0, &p) == aiReturn_SUCCESS)
      named.insert(p.C_Str());
  }
  ASSERT_FALSE(named.empty());
  const io::LoadResult& spider = spider_pair.loaded;
  EXPECT_EQ(rig::count_code(spider.rig->warnings, "texture.missing"), static_cast<int>(named.size()));
  const rig::Diagnostic* d = find_code(*spider.rig, "texture.missing");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find(".jpg'"), std::string::npos) << d->message;
}

}  // namespace
