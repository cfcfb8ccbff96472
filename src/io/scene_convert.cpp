#include "io/scene_convert.h"

#include "rig/rig_checks.h"

#include <exception>

#include <assimp/scene.h>

#include "io/convert_context.h"

namespace io {

LoadResult convert_scene(const aiScene& scene, const std::string& source, const std::string& texture_folder) {
  LoadResult result;
  if (!scene.mRootNode) {
    result.error = "the file has no node tree";
    return result;
  }
  try {
    detail::ConvertContext ctx;
    ctx.scene = &scene;
    ctx.rig.source = source;
    ctx.texture_folder = texture_folder;
    detail::collect_nodes(&ctx);
    detail::build_skeleton(&ctx);
    detail::convert_meshes(&ctx);
    detail::convert_clips(&ctx);
    const std::string problem = rig::validate(ctx.rig);
    if (!problem.empty()) {
      result.error = "inconsistent data after conversion: " + problem;
      return result;
    }
    for (rig::Clip& clip : ctx.rig.clips) rig::share_keys(&clip);
    rig::check_rig(ctx.rig, &ctx.rig.warnings);
    result.rig = std::move(ctx.rig);
  } catch (const std::bad_alloc&) {
    result.error = "out of memory while converting the scene";
  } catch (const std::exception& e) {
    result.error = std::string("conversion failed: ") + e.what();
  }
  return result;
}

}  // namespace io
