// Base-colour textures: which image a material names, where its bytes are (embedded in the
// scene, or a file beside the model), and the decoded texture, once per image.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/texture.h>

#include "io/assimp_util.h"
#include "io/convert_context.h"
#include "io/texture_decode.h"

namespace io::detail {

namespace {

namespace fs = std::filesystem;

// The image a material names for its base colour: glTF's base-colour texture, else the diffuse
// map of the older formats (Collada, FBX, OBJ ...). Empty when it names none.
std::string base_color_path(const aiMaterial& mat, unsigned* uv_channel) {
  for (const aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
    if (mat.GetTextureCount(type) == 0) continue;
    aiString path;
    unsigned channel = 0;
    if (mat.GetTexture(type, 0, &path, nullptr, &channel) != aiReturn_SUCCESS || path.length == 0) continue;
    *uv_channel = channel;
    return to_string(path);
  }
  return {};
}

// The file name after the last slash or backslash.
std::string short_name(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The embedded image `path` names: "*N" is the N-th of the scene's textures (glTF images in the
// file, data URIs included); another name is an embedded image whose own file name matches (FBX
// keeps the original file name of its embedded images). -1 for none. A null entry never matches.
int embedded_index(const aiScene& scene, const std::string& path, bool* asked_by_index) {
  *asked_by_index = !path.empty() && path[0] == '*';
  const unsigned count = scene.mTextures ? scene.mNumTextures : 0;
  if (*asked_by_index) {
    const std::string digits = path.substr(1);
    if (digits.empty() || digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return -1;
    const unsigned long index = std::stoul(digits);
    return index < count && scene.mTextures[index] ? static_cast<int>(index) : -1;
  }
  const std::string wanted = short_name(path);
  for (unsigned i = 0; i < count; ++i) {
    const aiTexture* t = scene.mTextures[i];
    if (t && t->mFilename.length > 0 && short_name(to_string(t->mFilename)) == wanted) return static_cast<int>(i);
  }
  return -1;
}

// "embedded image N", with the format Assimp reports for it ("jpg", "png") when there is one.
std::string embedded_name(const aiTexture& t, int index) {
  const std::string hint(t.achFormatHint, strnlen(t.achFormatHint, sizeof t.achFormatHint));
  const bool printable = std::all_of(hint.begin(), hint.end(), [](char c) { return c > ' ' && c < 127; });
  return "embedded image " + std::to_string(index) + (hint.empty() || !printable ? "" : " (" + hint + ")");
}

// Decodes an embedded image: compressed bytes (mHeight 0, mWidth bytes) through stb_image, or
// raw BGRA texels (mWidth x mHeight).
TextureProblem decode_embedded(const aiTexture& t, rig::Texture* out, std::string* why) {
  if (!t.pcData) {
    *why = "it holds no data";
    return TextureProblem::kUnreadable;
  }
  if (t.mHeight == 0) return decode_image(reinterpret_cast<const uint8_t*>(t.pcData), t.mWidth, out, why);
  if (t.mWidth > static_cast<unsigned>(rig::kMaxTextureSide) ||
      t.mHeight > static_cast<unsigned>(rig::kMaxTextureSide)) {
    *why = std::to_string(t.mWidth) + " x " + std::to_string(t.mHeight) + " pixels, over the limit of " +
           std::to_string(rig::kMaxTextureSide) + " a side";
    return TextureProblem::kTooLarge;
  }
  out->width = static_cast<int>(t.mWidth);
  out->height = static_cast<int>(t.mHeight);
  const size_t texels = static_cast<size_t>(t.mWidth) * t.mHeight;
  out->rgba.resize(texels * 4);
  for (size_t i = 0; i < texels; ++i) {
    const aiTexel& c = t.pcData[i];
    out->rgba[4 * i] = c.r;
    out->rgba[4 * i + 1] = c.g;
    out->rgba[4 * i + 2] = c.b;
    out->rgba[4 * i + 3] = c.a;
  }
  return TextureProblem::kNone;
}

// The file an external texture path names, looked for as written (relative to `folder` unless
// absolute), then by its file name alone in `folder` (files moved from another machine keep
// absolute paths, often with backslashes). Returns an empty path when neither is a file.
fs::path find_texture_file(const std::string& written, const fs::path& folder) {
  std::string path = written;
  std::replace(path.begin(), path.end(), '\\', '/');
  if (path.rfind("file://", 0) == 0) path = path.substr(7);
  std::vector<fs::path> candidates;
  const fs::path as_written(path);
  candidates.push_back(as_written.is_absolute() ? as_written : folder / as_written);
  candidates.push_back(folder / as_written.filename());
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (!candidate.filename().empty() && fs::exists(candidate, ec)) return candidate;
  }
  return {};
}

// Reads a texture file whole. Refuses what is not a regular file (a FIFO or a device would block
// or never end) and files larger than any image decode_image takes.
TextureProblem read_texture_file(const fs::path& file, std::vector<uint8_t>* bytes, std::string* why) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    *why = "it is not a regular file";
    return TextureProblem::kUnreadable;
  }
  const uintmax_t size = fs::file_size(file, ec);
  if (ec) {
    *why = ec.message();
    return TextureProblem::kUnreadable;
  }
  if (size > kMaxImageFileBytes) {
    *why = std::to_string(size) + " bytes, more than an image of " + std::to_string(rig::kMaxTextureSide) +
           " pixels a side takes";
    return TextureProblem::kTooLarge;
  }
  std::ifstream in(file, std::ios::binary);
  bytes->resize(static_cast<size_t>(size));
  if (!in || (size > 0 && !in.read(reinterpret_cast<char*>(bytes->data()), static_cast<std::streamsize>(size)))) {
    *why = "it cannot be read";
    return TextureProblem::kUnreadable;
  }
  return TextureProblem::kNone;
}

const char* problem_code(TextureProblem p) {
  return p == TextureProblem::kTooLarge ? "texture.too_large" : "texture.unreadable";
}

}  // namespace

int base_color_texture(ConvertContext* ctx, unsigned material, unsigned* uv_channel) {
  const aiScene& scene = *ctx->scene;
  *uv_channel = 0;
  if (material >= scene.mNumMaterials || !scene.mMaterials || !scene.mMaterials[material]) return -1;
  if (ctx->material_texture.size() != scene.mNumMaterials) {
    ctx->material_texture.assign(scene.mNumMaterials, {-2, 0});
  }
  MaterialTexture& cached = ctx->material_texture[material];
  if (cached.texture != -2) {
    *uv_channel = cached.uv_channel;
    return cached.texture;
  }
  cached.texture = -1;
  const std::string written = base_color_path(*scene.mMaterials[material], &cached.uv_channel);
  *uv_channel = cached.uv_channel;
  if (written.empty()) return -1;

  // One texture per image, however many materials name it; a failed one warns once.
  bool by_index = false;
  const int embedded = embedded_index(scene, written, &by_index);
  fs::path file;
  std::string key;
  if (embedded >= 0) {
    key = "*" + std::to_string(embedded);
  } else if (!by_index && !ctx->texture_folder.empty()) {
    file = find_texture_file(written, ctx->texture_folder);
    std::error_code ec;
    const fs::path absolute = file.empty() ? fs::path() : fs::absolute(file, ec);
    key = file.empty() || ec ? written : absolute.lexically_normal().string();
  } else {
    key = written;
  }
  if (const auto found = ctx->texture_by_key.find(key); found != ctx->texture_by_key.end())
    return cached.texture = found->second;
  ctx->texture_by_key[key] = -1;

  const std::string untextured = ": meshes using it are drawn untextured";
  if (embedded < 0 && (by_index || file.empty())) {
    if (by_index)
      ctx->warn("texture.missing",
                "texture '" + written + "' names an embedded image the file does not hold" + untextured);
    else if (ctx->texture_folder.empty())
      ctx->warn("texture.missing",
                "texture '" + written + "' is a separate file, and this scene has no folder" + untextured);
    else
      ctx->warn("texture.missing",
                "texture '" + written + "' is not in the model's folder (" + ctx->texture_folder + ")" + untextured);
    return -1;
  }

  rig::Texture texture;
  std::string why;
  TextureProblem problem;
  if (embedded >= 0) {
    const aiTexture& t = *scene.mTextures[embedded];
    texture.name = t.mFilename.length > 0 ? to_string(t.mFilename) : embedded_name(t, embedded);
    problem = decode_embedded(t, &texture, &why);
  } else {
    texture.name = written;
    std::vector<uint8_t> bytes;
    problem = read_texture_file(file, &bytes, &why);
    // Recorded even when it fails to decode: outputs must not land on a file the model names.
    ctx->rig.source_files.push_back(key);
    if (problem == TextureProblem::kNone) problem = decode_image(bytes.data(), bytes.size(), &texture, &why);
  }
  if (problem == TextureProblem::kNone && ctx->texture_bytes + texture.byte_count() > rig::kMaxTextureBytesPerRig) {
    problem = TextureProblem::kTooLarge;
    why = "with it the model's textures would take more than " + std::to_string(rig::kMaxTextureBytesPerRig >> 20) +
          " MiB";
  }
  if (problem != TextureProblem::kNone) {
    ctx->warn(problem_code(problem), "texture '" + texture.name + "': " + why + untextured);
    return -1;
  }
  ctx->texture_bytes += texture.byte_count();
  ctx->rig.textures.push_back(std::move(texture));
  const int index = static_cast<int>(ctx->rig.textures.size()) - 1;
  ctx->texture_by_key[key] = index;
  return cached.texture = index;
}

}  // namespace io::detail
