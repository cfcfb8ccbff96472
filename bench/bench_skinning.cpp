// (c) CPU linear blend skinning of positions and normals, at 1 and 4 influences per vertex.

#include <cstdlib>

#include <benchmark/benchmark.h>

#include "bench_rigs.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning.h"

namespace {

// The 50k x 65 rig with `influences` per vertex, posed at 0.4 s.
struct Posed {
  const rig::Rig& rig;
  rig::Pose pose;
  explicit Posed(int influences) : rig(bench::synthetic(50000, 65, influences)) {
    pose.reset(rig.skeleton, &rig.clips[0]);
    // Reset for this very clip, so it cannot be refused; skinning a rest pose would time the
    // wrong thing, so a refusal stops the run.
    if (!pose.evaluate(rig.skeleton, rig.clips[0], 0.4f, true)) std::abort();
  }
};

void BM_SkinPositionsNormals(benchmark::State& state) {
  Posed posed(static_cast<int>(state.range(0)));
  const rig::Rig& r = posed.rig;
  const rig::Pose& pose = posed.pose;
  const rig::Mesh& m = r.meshes[0];
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  for (auto _ : state) {
    rig::skin_linear_blend(pose.skinning().data(), r.skeleton.joint_count(), m.authored, m.positions.data(),
                           m.normals.data(), m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

// The packed top-4 path (what the GPU does, on one core); range(1) picks the kernel
// (rig::SkinKernel: 1 SSE, 2 AVX2 + FMA), skipped where the machine lacks it.
void BM_SkinPackedPositionsNormals(benchmark::State& state) {
  const auto kernel = static_cast<rig::SkinKernel>(state.range(1));
  if (static_cast<int>(kernel) > static_cast<int>(rig::best_skin_kernel())) {
    state.SkipWithError("kernel not available on this CPU");
    return;
  }
  Posed posed(static_cast<int>(state.range(0)));
  const rig::Rig& r = posed.rig;
  const rig::Pose& pose = posed.pose;
  const rig::Mesh& m = r.meshes[0];
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  for (auto _ : state) {
    rig::skin_packed_with(kernel, pose.skinning().data(), packed, m.positions.data(), m.normals.data(),
                          m.vertex_count(), p.data(), n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

BENCHMARK(BM_SkinPositionsNormals)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinPackedPositionsNormals)
    ->ArgsProduct({{1, 4}, {static_cast<int>(rig::SkinKernel::kSse), static_cast<int>(rig::SkinKernel::kAvx2)}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
