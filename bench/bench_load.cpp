// (d) Loading each real model: rigscope's whole load against Assimp's ReadFile alone with the
// same settings.

#include <filesystem>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include "io/load.h"

namespace {

struct Model {
  const char* label;
  std::string path;
};

std::vector<Model> models() {
  const std::string a = "/usr/share/assimp/models", s = RIGSCOPE_SHARED_MODELS;
  return {{"X_Testwuson", a + "/X/Testwuson.X"},
          {"X_BCN_Epileptic", a + "/X/BCN_Epileptic.X"},
          {"X_anim_test", a + "/X/anim_test.x"},
          {"FBX_animation_with_skeleton", a + "/FBX/animation_with_skeleton.fbx"},
          {"FBX_huesitos", a + "/FBX/huesitos.fbx"},
          {"glTF2_simple_skin", a + "/glTF2/simple_skin/simple_skin.gltf"},
          {"MD5_SimpleCube", a + "/MD5/SimpleCube.md5mesh"},
          {"SMD_WusonSMD", a + "/SMD/WusonSMD.smd"},
          {"cesium_man", s + "/cesium_man.gltf"},
          {"rigged_simple", s + "/rigged_simple.gltf"}};
}

void assimp_alone(benchmark::State& state, std::string path) {
  for (auto _ : state) {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (!scene) state.SkipWithError("Assimp refused the file");
    benchmark::DoNotOptimize(scene);
  }
}

void rigscope_load(benchmark::State& state, std::string path) {
  for (auto _ : state) {
    io::LoadResult r = io::load_rig(path);
    if (!r.ok()) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r);
  }
}

// Registered at start-up so that absent models are left out instead of failing.
const bool registered = [] {
  for (const Model& m : models()) {
    if (!std::filesystem::is_regular_file(m.path)) continue;
    benchmark::RegisterBenchmark((std::string("BM_LoadAssimp/") + m.label).c_str(), assimp_alone, m.path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("BM_LoadRigscope/") + m.label).c_str(), rigscope_load, m.path)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
