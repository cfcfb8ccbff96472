// (a) Computing a weighting scheme for a whole mesh, against the seed project's |offset * v|^2 loop.

#include <benchmark/benchmark.h>

#include "baselines/seed_weights.h"
#include "bench_rigs.h"
#include "rig/nearest_joints.h"
#include "rig/schemes.h"

namespace {

void args(benchmark::internal::Benchmark* b) {
  for (long v : {10000L, 50000L, 200000L, 1000000L})
    for (long j : {16L, 65L, 256L}) b->Args({v, j});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

// A live switch: the editor recomputes into the weights and scratch it already holds.
void run_scheme(benchmark::State& state, rig::Scheme scheme) {
  const rig::Rig& r = bench::synthetic(static_cast<size_t>(state.range(0)), static_cast<int>(state.range(1)));
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  rig::SchemeScratch scratch;
  rig::VertexWeights weights;
  for (auto _ : state) {
    rig::compute_weights(scheme, r.meshes[0], candidates, &scratch, &weights);
    benchmark::DoNotOptimize(weights.influences.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.meshes[0].vertex_count()));
}

void run_seed(benchmark::State& state, bool two_bone) {
  const rig::Rig& r = bench::synthetic(static_cast<size_t>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(baseline::seed_weights(r.meshes[0].positions, r.skeleton.inverse_bind, two_bone));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(r.meshes[0].vertex_count()));
}

// The search alone (two nearest candidates per vertex), without building the weights.
void BM_SearchTwo(benchmark::State& state) {
  const rig::Rig& r = bench::synthetic(static_cast<size_t>(state.range(0)), static_cast<int>(state.range(1)));
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, rig::Candidates::kBones);
  std::vector<rig::NearestPair> pairs(r.meshes[0].vertex_count());
  for (auto _ : state) {
    rig::nearest_two(r.meshes[0].positions.data(), pairs.size(), candidates.positions, pairs.data());
    benchmark::DoNotOptimize(pairs.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pairs.size()));
}

void BM_Nearest(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kNearest);
}
void BM_TwoBone(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kTwoBone);
}
// Issue 13: the segment schemes, measured against BM_Nearest and BM_TwoBone in the same run.
void BM_NearestSegment(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kSegment);
}
void BM_TwoSegment(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kTwoSegment);
}
// Issue 13 point 8: the solving schemes on the 10k-vertex, 65-joint synthetic rig the issue names
// (target 0.5 s on two cores) and on 50k, against BM_Nearest/10000/65 and /50000/65 in the same run.
void BM_Heat(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kHeat);
}
void solve_args(benchmark::internal::Benchmark* b) {
  b->Args({10000, 65})->Args({50000, 65})->Unit(benchmark::kMillisecond)->UseRealTime();
}
void BM_Voxel(benchmark::State& s) {
  run_scheme(s, rig::Scheme::kVoxel);
}
void BM_SeedNearest(benchmark::State& s) {
  run_seed(s, false);
}
void BM_SeedTwoBone(benchmark::State& s) {
  run_seed(s, true);
}

BENCHMARK(BM_SearchTwo)->Apply(args);
BENCHMARK(BM_Nearest)->Apply(args);
BENCHMARK(BM_TwoBone)->Apply(args);
BENCHMARK(BM_NearestSegment)->Apply(args);
BENCHMARK(BM_TwoSegment)->Apply(args);
BENCHMARK(BM_Heat)->Apply(solve_args);
BENCHMARK(BM_Voxel)->Apply(solve_args);
BENCHMARK(BM_SeedNearest)->Apply(args);
BENCHMARK(BM_SeedTwoBone)->Apply(args);

}  // namespace
