#include "io/load.h"

#include <exception>
#include <filesystem>
#include <system_error>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "io/caching_io.h"
#include "io/gltf_interpolation.h"
#include "io/import_settings.h"
#include "io/scene_convert.h"

namespace io {

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '.')) s.pop_back();
  return s;
}

}  // namespace

LoadResult load_rig(const std::string& path, const LoadOptions& options) {
  LoadResult result;
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    result.error = "no such file";
    return result;
  }
  if (std::filesystem::is_directory(st)) {
    result.error = "it is a folder, not a file";
    return result;
  }
  try {
    Assimp::Importer importer;
    // glTF files are looked at twice (Assimp, then the interpolation check): keep their bytes.
    // Other formats read through Assimp's own file streams, which was faster for the .X and SMD
    // readers (measured: 2x slower through a memory stream). Every file opened is recorded. The
    // importer owns and deletes the IO system.
    const bool gltf = detail::looks_like_gltf(path);
    auto* files = new detail::CachingIOSystem(path, gltf);
    importer.SetIOHandler(files);
    detail::apply_import_settings(&importer, options.preserve_fbx_pivots);
    // No post-processing: no aiProcess_LimitBoneWeights (rigscope reports truncation itself) and
    // no triangulation or vertex joining, so vertex indices match the file's weights.
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene) {
      const std::string reason = trim(importer.GetErrorString());
      result.error = reason.empty() ? "Assimp could not read it" : reason;
      return result;
    }
    // External textures are looked for beside the model, however the path to it was given.
    std::error_code folder_error;
    const std::string folder = std::filesystem::absolute(path, folder_error).lexically_normal().parent_path().string();
    result = convert_scene(*scene, path, folder_error ? std::string() : folder);
    if (result.ok()) {
      files->record(path.c_str());  // the model itself, however the importer opened it
      // Then what Assimp opened, then the texture files the conversion read.
      for (const std::string& texture : result.rig->source_files) files->record(texture.c_str());
      result.rig->source_files = files->opened();
    }
    if (result.ok() && gltf) {
      const bool tangents = detail::restore_gltf_interpolation(path, files->main_bytes(), &*result.rig);
      const std::string problem = rig::validate(*result.rig);
      if (!problem.empty()) {
        result = LoadResult{};
        result.error = "inconsistent data after restoring glTF interpolation: " + problem;
      } else if (tangents) {
        for (rig::Clip& clip : result.rig->clips) rig::share_keys(&clip);  // tracks restored as cubic
      }
    }
  } catch (const std::bad_alloc&) {
    result = LoadResult{};
    result.error = "out of memory while importing";
  } catch (const std::exception& e) {
    result = LoadResult{};
    result.error = std::string("import failed: ") + e.what();
  }
  return result;
}

}  // namespace io
