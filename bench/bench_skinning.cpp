// (c) CPU linear blend skinning of positions and normals, at 1 to 4 influences per vertex, on the
// synthetic 50k-vertex rig and on the real models.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_rigs.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"

namespace {

// A copy of a pose's skinning matrices `offset_bytes` past a 64-byte boundary. A 64-byte load of
// a matrix not on a boundary spans two cache lines; malloc (and so the Pose's vector) gives 16-byte
// alignment, so every kernel is timed on the same palette, 16 bytes off unless said otherwise.
struct Palette {
  std::vector<glm::vec4> storage;
  glm::mat4* matrices = nullptr;
  Palette(const std::vector<glm::mat4>& from, size_t offset_bytes) : storage(4 * from.size() + 8) {
    const uintptr_t base = reinterpret_cast<uintptr_t>(storage.data());
    const uintptr_t aligned = (base + 63) / 64 * 64 + offset_bytes;
    matrices = reinterpret_cast<glm::mat4*>(aligned);
    std::memcpy(static_cast<void*>(matrices), from.data(), from.size() * sizeof(glm::mat4));
  }
};

// The 50k x 65 rig with `influences` per vertex, posed at 0.4 s.
struct Posed {
  const rig::Rig& rig;
  rig::Pose pose;
  Palette palette;
  explicit Posed(int influences, size_t offset_bytes = 16)
      : rig(bench::synthetic(50000, 65, influences)), palette(evaluated(rig, &pose), offset_bytes) {}
  // Reset for this very clip, so it cannot be refused; skinning a rest pose would time the wrong
  // thing, so a refusal stops the run.
  static const std::vector<glm::mat4>& evaluated(const rig::Rig& r, rig::Pose* pose) {
    pose->reset(r.skeleton, &r.clips[0]);
    if (!pose->evaluate(r.skeleton, r.clips[0], 0.4f, true)) std::abort();
    return pose->skinning();
  }
};

void BM_SkinPositionsNormals(benchmark::State& state) {
  Posed posed(static_cast<int>(state.range(0)));
  const rig::Rig& r = posed.rig;
  const rig::Mesh& m = r.meshes[0];
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  for (auto _ : state) {
    rig::skin_linear_blend(posed.palette.matrices, r.skeleton.joint_count(), m.authored, m.positions.data(),
                           m.normals.data(), m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

// The packed top-4 path (what the GPU does, on one core) with every joint general (no
// classification); range(1) picks the kernel (rig::SkinKernel: 1 SSE, 2 AVX2 + FMA, 3 AVX-512),
// skipped where the machine lacks it. The AVX2 kernel is the in-run baseline: the product path
// before the per-count AVX-512 kernel.
void BM_SkinPackedPositionsNormals(benchmark::State& state) {
  const auto kernel = static_cast<rig::SkinKernel>(state.range(1));
  if (static_cast<int>(kernel) > static_cast<int>(rig::best_skin_kernel())) {
    state.SkipWithError("kernel not available on this CPU");
    return;
  }
  Posed posed(static_cast<int>(state.range(0)));
  const rig::Rig& r = posed.rig;
  const rig::Mesh& m = r.meshes[0];
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  for (auto _ : state) {
    rig::skin_packed_with(kernel, posed.palette.matrices, nullptr, packed, m.positions.data(), m.normals.data(),
                          m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

// Linear blend's per-frame work without the palette's aligned copy: classify_similarity on the
// pose's matrices, then skin_packed with the classification (the fastest kernel this machine
// has), reading the matrices where they lie; range(1) is their offset from a 64-byte boundary,
// which the palette's copy (BM_SkinMethod, what a frame runs) removes.
void BM_SkinProduct(benchmark::State& state) {
  Posed posed(static_cast<int>(state.range(0)), static_cast<size_t>(state.range(1)));
  const rig::Rig& r = posed.rig;
  const rig::Mesh& m = r.meshes[0];
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  std::vector<uint8_t> similar(static_cast<size_t>(r.skeleton.joint_count()));
  for (auto _ : state) {
    rig::classify_similarity(posed.palette.matrices, r.skeleton.joint_count(), similar.data());
    rig::skin_packed(posed.palette.matrices, similar.data(), packed, m.positions.data(), m.normals.data(),
                     m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

// What a frame runs, through the skinning-method table: SkinningPalette::build from the pose's
// matrices (a cache-line aligned copy and the classification for linear blend; the polar split
// for dual quaternions) and the row's CPU function. range(1) is the method (0 lbs, 1 dqs).
void BM_SkinMethod(benchmark::State& state) {
  Posed posed(static_cast<int>(state.range(0)));
  const rig::Rig& r = posed.rig;
  const rig::Mesh& m = r.meshes[0];
  const rig::SkinningMethodInfo& method = rig::skinning_methods()[static_cast<size_t>(state.range(1))];
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  rig::SkinningPalette palette;
  for (auto _ : state) {
    palette.build(method.id, posed.pose.skinning().data(), r.skeleton.joint_count());
    method.skin(palette, packed, m.positions.data(), m.normals.data(), m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(method.name);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

BENCHMARK(BM_SkinPositionsNormals)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinPackedPositionsNormals)
    ->ArgsProduct({{1, 2, 3, 4},
                   {static_cast<int>(rig::SkinKernel::kSse), static_cast<int>(rig::SkinKernel::kAvx2),
                    static_cast<int>(rig::SkinKernel::kAvx512)}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinProduct)->ArgsProduct({{1, 2, 3, 4}, {16, 0}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinMethod)->ArgsProduct({{1, 2, 3, 4}, {0, 1}})->Unit(benchmark::kMicrosecond);

// A real model posed a third into its first clip, every mesh skinned per iteration.
struct PosedModel {
  rig::Rig rig;
  rig::Pose pose;
  std::unique_ptr<Palette> palette;
  std::vector<rig::PackedWeights> packed;
  size_t vertices = 0;
};

// `kernel` kBest with `classify` is the product path; kAvx2 without is the baseline.
void skin_model(benchmark::State& state, std::shared_ptr<PosedModel> model, rig::SkinKernel kernel, bool classify) {
  if (kernel != rig::SkinKernel::kBest && static_cast<int>(kernel) > static_cast<int>(rig::best_skin_kernel())) {
    state.SkipWithError("kernel not available on this CPU");
    return;
  }
  const rig::Rig& r = model->rig;
  const glm::mat4* skinning = model->palette->matrices;
  std::vector<std::vector<glm::vec3>> p, n;
  for (const rig::Mesh& m : r.meshes) {
    p.emplace_back(m.vertex_count());
    n.emplace_back(m.vertex_count());
  }
  std::vector<uint8_t> similar(static_cast<size_t>(r.skeleton.joint_count()));
  for (auto _ : state) {
    if (classify) rig::classify_similarity(skinning, r.skeleton.joint_count(), similar.data());
    for (size_t i = 0; i < r.meshes.size(); ++i) {
      const rig::Mesh& m = r.meshes[i];
      rig::skin_packed_with(kernel, skinning, classify ? similar.data() : nullptr, model->packed[i], m.positions.data(),
                            m.normals.data(), m.vertex_count(), p[i].data(), n[i].data());
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(model->vertices));
}

// The real models of at least 2000 vertices with normals (tests/io/test_models.cpp), loaded at
// start-up; absent ones are left out.
const bool registered = [] {
  for (const test_models::Model& m : test_models::skinned_models()) {
    if (!test_models::available(m)) continue;
    io::LoadResult loaded = io::load_rig(m.path);
    if (!loaded.ok()) continue;
    auto model = std::make_shared<PosedModel>();
    model->rig = std::move(*loaded.rig);
    bool normals = true;
    for (const rig::Mesh& mesh : model->rig.meshes) {
      normals = normals && mesh.normals.size() == mesh.vertex_count();
      model->vertices += mesh.vertex_count();
      model->packed.emplace_back();
      rig::pack_weights(mesh.authored, &model->packed.back());
    }
    if (!normals || model->vertices < 2000) continue;
    const rig::Rig& r = model->rig;
    model->pose.reset(r.skeleton, r.clips.empty() ? nullptr : &r.clips[0]);
    if (r.clips.empty() || !model->pose.evaluate(r.skeleton, r.clips[0], r.clips[0].duration_s / 3.0f, true))
      model->pose.evaluate_rest(r.skeleton);
    model->palette = std::make_unique<Palette>(model->pose.skinning(), 16);
    benchmark::RegisterBenchmark(("BM_SkinModelBaseline/" + m.label).c_str(), skin_model, model, rig::SkinKernel::kAvx2,
                                 false)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_SkinModelProduct/" + m.label).c_str(), skin_model, model, rig::SkinKernel::kBest,
                                 true)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
