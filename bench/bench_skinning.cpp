// (c) CPU linear blend skinning of positions and normals, at 1 and 4 influences per vertex.

#include <benchmark/benchmark.h>

#include "bench_rigs.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning.h"

namespace {

void BM_SkinPositionsNormals(benchmark::State& state) {
  const int influences = static_cast<int>(state.range(0));
  const rig::Rig& r = bench::synthetic(50000, 65, influences);
  const rig::Mesh& m = r.meshes[0];
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.4f, true);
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

// The packed top-4 path (what the GPU does, on one core).
void BM_SkinPackedPositionsNormals(benchmark::State& state) {
  const int influences = static_cast<int>(state.range(0));
  const rig::Rig& r = bench::synthetic(50000, 65, influences);
  const rig::Mesh& m = r.meshes[0];
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  pose.evaluate(r.skeleton, r.clips[0], 0.4f, true);
  rig::PackedWeights packed;
  rig::pack_weights(m.authored, &packed);
  std::vector<glm::vec3> p(m.vertex_count()), n(m.vertex_count());
  for (auto _ : state) {
    rig::skin_packed(pose.skinning().data(), packed, m.positions.data(), m.normals.data(), m.vertex_count(), p.data(),
                     n.data());
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.vertex_count()));
}

BENCHMARK(BM_SkinPositionsNormals)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinPackedPositionsNormals)->Arg(1)->Arg(4)->Unit(benchmark::kMicrosecond);

}  // namespace
