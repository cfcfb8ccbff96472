// (a) Computing a weighting scheme for a whole mesh, against the seed project's |offset * v|^2 loop.

#include <benchmark/benchmark.h>

#include "baselines/seed_weights.h"
#include "bench_rigs.h"
#include "rig/schemes.h"

namespace {

void args(benchmark::internal::Benchmark* b) {
  for (long v : {10000L, 50000L, 200000L, 1000000L})
    for (long j : {16L, 65L, 256L}) b->Args({v, j});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void run_scheme(benchmark::State& state, rig::Scheme scheme) {
  const rig::Rig& r = bench::synthetic(static_cast<size_t>(state.range(0)), static_cast<int>(state.range(1)));
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  for (auto _ : state) benchmark::DoNotOptimize(rig::compute_weights(scheme, r.meshes[0], candidates));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.meshes[0].vertex_count()));
}

void run_seed(benchmark::State& state, bool two_bone) {
  const rig::Rig& r = bench::synthetic(static_cast<size_t>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(baseline::seed_weights(r.meshes[0].positions, r.skeleton.inverse_bind, two_bone));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.meshes[0].vertex_count()));
}

void BM_Nearest(benchmark::State& s) { run_scheme(s, rig::Scheme::kNearest); }
void BM_TwoBone(benchmark::State& s) { run_scheme(s, rig::Scheme::kTwoBone); }
void BM_SeedNearest(benchmark::State& s) { run_seed(s, false); }
void BM_SeedTwoBone(benchmark::State& s) { run_seed(s, true); }

BENCHMARK(BM_Nearest)->Apply(args);
BENCHMARK(BM_TwoBone)->Apply(args);
BENCHMARK(BM_SeedNearest)->Apply(args);
BENCHMARK(BM_SeedTwoBone)->Apply(args);

}  // namespace
