// (d) Loading each real model: rigscope's whole load against Assimp's ReadFile alone with the
// same settings, in process and isolated in a child process (what the CLI and editor do).

#include <filesystem>
#include <string>
#include <vector>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>
#include <assimp/Importer.hpp>

#include "io/import_settings.h"
#include "io/load.h"
#include "io/test_models.h"
#include "session/isolated_load.h"

namespace {

void assimp_alone(benchmark::State& state, std::string path) {
  for (auto _ : state) {
    Assimp::Importer importer;
    io::detail::apply_import_settings(&importer, false);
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

// The same load in a forked child with the rig handed back (session::load_isolated): what the
// isolation costs on top (fork, encoding, the pipe, decoding, validation).
void isolated_load(benchmark::State& state, std::string path) {
  for (auto _ : state) {
    io::LoadResult r = session::load_isolated(path, {}, {});
    if (!r.ok()) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r);
  }
}

// The models of the tests (tests/io/test_models.cpp), registered at start-up so that absent
// ones are left out instead of failing.
const bool registered = [] {
  for (const test_models::Model& m : test_models::skinned_models()) {
    if (!test_models::available(m)) continue;
    benchmark::RegisterBenchmark(("BM_LoadAssimp/" + m.label).c_str(), assimp_alone, m.path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_LoadRigscope/" + m.label).c_str(), rigscope_load, m.path)
        ->Unit(benchmark::kMillisecond);
    // Wall time: the child's work is not this process's CPU time.
    benchmark::RegisterBenchmark(("BM_LoadIsolated/" + m.label).c_str(), isolated_load, m.path)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return true;
}();

}  // namespace
